// sot-shell: the local interpreter of the script language (no CORBA).
//
//   sot-shell [FILE...] [-c LINE]...   run them in the order given, stopping at the first failure
//   sot-shell                          interactive on a terminal, else the script read from stdin
#include "interactive_session.hh"
#include "script_runner.hh"

#include <boost/program_options.hpp>

#include <iostream>

#include <unistd.h>

namespace po = boost::program_options;

namespace {

constexpr int kFailure = 1;
constexpr int kUsageError = 2;

}  // namespace

int main(int argc, char** argv) {
  po::options_description visible(
      "Usage: sot-shell [OPTIONS] [FILE...]\n"
      "Runs Stack of Tasks scripts on a local engine: the FILEs and -c lines in the order given "
      "(FILE '-' is standard input), stopping at the first failing line. With neither, reads the "
      "script from standard input, or prompts when it is a terminal. The exit status is 0 only "
      "when every script and line succeeded.\n\nOptions");
  visible.add_options()("help,h", "print this help and exit")(
      "command,c", po::value<std::vector<std::string>>()->composing(), "run LINE (repeatable)")(
      "interactive,i", "prompt for more lines after the FILEs and -c lines");
  po::options_description all;
  all.add(visible).add_options()("file", po::value<std::vector<std::string>>()->composing());
  po::positional_options_description positional;
  positional.add("file", -1);

  po::parsed_options parsed(&all);
  po::variables_map options;
  try {
    parsed = po::command_line_parser(argc, argv).options(all).positional(positional).run();
    po::store(parsed, options);
    po::notify(options);
  } catch (const po::error& e) {
    std::cerr << "sot-shell: " << e.what() << "\n" << visible << "\n";
    return kUsageError;
  }
  if (options.count("help")) {
    std::cout << visible << "\n";
    return 0;
  }

  sot::graph::Engine engine;
  sot::script::Interpreter interpreter(engine);
  sot::shell::ScriptRunner runner(interpreter);
  bool ranSomething = false;
  int commandNumber = 0;
  for (const po::option& option : parsed.options) {
    for (const std::string& value : option.value) {
      ranSomething = true;
      bool succeeded = true;
      if (option.string_key == "command") {
        succeeded = runner.runLine(value, "-c", ++commandNumber);
      } else if (option.string_key == "file") {
        succeeded = value == "-" ? runner.runStream(std::cin, "<stdin>") : runner.runFile(value);
      }
      if (!succeeded) return kFailure;
    }
  }
  if (ranSomething && !options.count("interactive")) return 0;
  const bool succeeded = isatty(STDIN_FILENO) ? sot::shell::runInteractiveSession(interpreter, runner)
                                              : runner.runStream(std::cin, "<stdin>");
  return succeeded ? 0 : kFailure;
}
