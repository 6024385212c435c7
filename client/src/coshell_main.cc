// coshell: the command-line client of a Stack of Tasks server (SOT_Server_Command).
#include <sot/client/completer.hh>
#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb_arguments.hh>

#include <boost/program_options.hpp>
#include <readline/history.h>
#include <readline/readline.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <thread>
#include <unistd.h>

namespace po = boost::program_options;
using sot::client::CommandError;
using sot::client::ConnectionError;
using sot::client::CoshellClient;

namespace {

enum ExitStatus { kOk = 0, kCommandFailed = 1, kUsage = 2, kUnreachable = 3 };

constexpr const char* kUsageText = R"(Usage: coshell [OPTIONS] [SCRIPT...]

Sends Stack of Tasks commands to a server (sot-server, the robot controller) and prints what they
print. The -c lines run first, then the scripts in order ('-' is standard input), one command per
line, stopping at the first that fails. With neither, commands come from standard input: an
interactive prompt with history and completion of entity and signal names when it is a terminal.
With --watch, after the commands, it samples vector signals through readVector (answered from the
copy the server takes each tick, so watching does not disturb the control loop) and prints them as
CSV: a header "time,SIGNAL_0,...", then a row every --every seconds (time in seconds since the
first sample), until --count rows or Ctrl-C.

Exit status: 0 when every command (and every read) succeeded, 1 when one failed, 2 on a bad
command line, 3 when the server cannot be reached.

Options:
)";

bool isBlankOrComment(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

void print(const std::string& output) {
  std::cout << output;
  if (!output.empty() && output.back() != '\n') std::cout << '\n';
  std::cout.flush();
}

// Runs one command per line of `in`, stopping at the first failure.
int runLines(CoshellClient& client, std::istream& in, const std::string& source) {
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    if (isBlankOrComment(line)) continue;
    try {
      print(client.runAndRead(line));
    } catch (const CommandError& error) {
      std::cerr << source << ":" << lineNumber << ": " << error.what() << std::endl;
      return kCommandFailed;
    }
  }
  return kOk;
}

sot::client::Completer* activeCompleter = nullptr;
std::vector<std::string> matches;

char* nextMatch(const char*, int state) {
  static std::size_t index = 0;
  if (state == 0) index = 0;
  return index < matches.size() ? strdup(matches[index++].c_str()) : nullptr;
}

char** completeWord(const char* text, int start, int) {
  rl_attempted_completion_over = 1;
  const bool firstWord = std::string_view(rl_line_buffer, static_cast<std::size_t>(start)).find_first_not_of(" \t") ==
                         std::string_view::npos;
  matches = activeCompleter->complete(text, firstWord);
  return rl_completion_matches(text, nextMatch);
}

std::string historyPath() {
  if (const char* path = std::getenv("COSHELL_HISTORY")) return path;
  if (const char* home = std::getenv("HOME")) return std::string(home) + "/.coshell_history";
  return {};
}

int interactive(CoshellClient& client) {
  sot::client::Completer completer(client);
  activeCompleter = &completer;
  static char wordBreaks[] = " \t";
  rl_completer_word_break_characters = wordBreaks;
  rl_attempted_completion_function = completeWord;
  const std::string history = historyPath();
  if (!history.empty()) read_history(history.c_str());
  while (char* raw = readline("sot> ")) {
    const std::string line(raw);
    std::free(raw);
    if (isBlankOrComment(line)) continue;
    add_history(line.c_str());
    try {
      print(client.runAndRead(line));
    } catch (const CommandError& error) {
      std::cerr << "error: " << error.what() << std::endl;
    } catch (const ConnectionError& error) {
      std::cerr << "coshell: " << error.what() << std::endl;
    }
  }
  std::cout << std::endl;
  if (!history.empty()) {
    write_history(history.c_str());
    history_truncate_file(history.c_str(), 1000);
  }
  return kOk;
}

int runAll(CoshellClient& client, const std::vector<std::string>& commands, const std::vector<std::string>& scripts) {
  for (const std::string& command : commands) {
    try {
      print(client.runAndRead(command));
    } catch (const CommandError& error) {
      std::cerr << "coshell: " << error.what() << std::endl;
      return kCommandFailed;
    }
  }
  for (const std::string& script : scripts) {
    if (script == "-") {
      if (const int status = runLines(client, std::cin, "<stdin>")) return status;
      continue;
    }
    std::ifstream file(script);
    if (!file) {
      std::cerr << "coshell: cannot read '" << script << "'" << std::endl;
      return kCommandFailed;
    }
    if (const int status = runLines(client, file, script)) return status;
  }
  return kOk;
}

volatile std::sig_atomic_t interrupted = 0;

void onInterrupt(int) { interrupted = 1; }

// Samples `signals` every `period` seconds, `count` rows (0: until interrupted), as CSV.
int watch(CoshellClient& client, const std::vector<std::string>& signals, double period, long count) {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::vector<std::size_t> sizes;
  for (long row = 0; (count == 0 || row < count) && !interrupted; ++row) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(period * static_cast<double>(row))));
    if (interrupted) break;
    const double time = std::chrono::duration<double>(Clock::now() - start).count();
    std::vector<std::vector<double>> values;
    for (const std::string& signal : signals) {
      try {
        values.push_back(client.readVector(signal));
      } catch (const CommandError& error) {
        std::cerr << "coshell: --watch " << signal << ": " << error.what() << std::endl;
        return kCommandFailed;
      }
    }
    if (sizes.empty()) {
      std::string header = "time";
      for (std::size_t i = 0; i < signals.size(); ++i) {
        sizes.push_back(values[i].size());
        for (std::size_t k = 0; k < values[i].size(); ++k) header += "," + signals[i] + "_" + std::to_string(k);
      }
      std::cout << header << '\n';
    }
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%.3f", time);
    std::string line = stamp;
    for (std::size_t i = 0; i < signals.size(); ++i) {
      if (values[i].size() != sizes[i]) {
        std::cerr << "coshell: --watch " << signals[i] << " changed size (" << sizes[i] << " -> " << values[i].size()
                  << "); stopping" << std::endl;
        return kCommandFailed;
      }
      for (double v : values[i]) {
        char number[32];
        std::snprintf(number, sizeof number, ",%.10g", v);
        line += number;
      }
    }
    std::cout << line << std::endl;
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  sot::coshell::OrbArguments args;
  po::options_description options;
  std::string name;
  std::string ior;
  double wait = 2;
  std::vector<std::string> commands;
  std::vector<std::string> scripts;
  std::vector<std::string> watched;
  double every = 0.1;
  long count = 0;
  options.add_options()("help,h", "print this help")("command,c", po::value(&commands)->composing(),
                                                     "run LINE (repeatable)")(
      "name", po::value(&name)->default_value("sot/coshell"),
      "the server's name in the naming service (CONTEXT/.../OBJECT)")(
      "ior", po::value(&ior), "reach the server by this IOR instead of the naming service")(
      "wait", po::value(&wait)->default_value(2), "seconds to keep trying a server that is away (restarting)")(
      "naming", po::value<std::string>(),
      "HOST:PORT of the naming service (-ORBInitRef NameService=corbaname::HOST:PORT)")(
      "watch", po::value(&watched)->composing(), "print vector signal E.SIG as CSV rows (repeatable)")(
      "every", po::value(&every)->default_value(0.1), "seconds between two --watch rows")(
      "count", po::value(&count)->default_value(0), "--watch rows to print (0: until Ctrl-C)");
  po::options_description hidden;
  hidden.add_options()("script", po::value(&scripts));
  po::positional_options_description positional;
  positional.add("script", -1);
  po::options_description all;
  all.add(options).add(hidden);
  po::variables_map vm;
  try {
    args = sot::coshell::splitOrbArguments(argc, argv, sot::coshell::OrbRole::Client);
    po::store(po::command_line_parser(std::vector<std::string>(args.program.begin() + 1, args.program.end()))
                  .options(all)
                  .positional(positional)
                  .run(),
              vm);
    po::notify(vm);
  } catch (const std::exception& error) {
    std::cerr << "coshell: " << error.what() << "\n(coshell --help for usage)" << std::endl;
    return kUsage;
  }
  if (vm.count("help")) {
    std::cout << kUsageText << options << sot::coshell::orbOptionsHelp(sot::coshell::OrbRole::Client);
    return kOk;
  }
  if (!(wait >= 0)) {
    std::cerr << "coshell: --wait must be a number of seconds >= 0" << std::endl;
    return kUsage;
  }
  if (!(every >= 0.001 && every <= 3600) || count < 0) {
    std::cerr << "coshell: --every must be 0.001 to 3600 seconds and --count >= 0" << std::endl;
    return kUsage;
  }
  try {
    CoshellClient client({.orbArguments = args.orb,
                          .namingService = args.namingService,
                          .namePath = sot::coshell::parseNamePath(name),
                          .ior = ior,
                          .reconnectTimeout = std::chrono::milliseconds(static_cast<long>(wait * 1000))});
    client.connect();
    if (commands.empty() && scripts.empty() && watched.empty()) {
      if (isatty(STDIN_FILENO)) return interactive(client);
      scripts.push_back("-");
    }
    if (const int status = runAll(client, commands, scripts)) return status;
    return watched.empty() ? kOk : watch(client, watched, every, count);
  } catch (const ConnectionError& error) {
    std::cerr << "coshell: " << error.what() << std::endl;
    return kUnreachable;
  } catch (const std::invalid_argument& error) {
    std::cerr << "coshell: " << error.what() << std::endl;
    return kUsage;
  } catch (const std::exception& error) {
    std::cerr << "coshell: " << error.what() << std::endl;
    return kUnreachable;
  }
}
