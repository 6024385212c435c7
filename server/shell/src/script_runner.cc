#include "script_runner.hh"

#include <iostream>

namespace sot::shell {

bool ScriptRunner::report(const std::function<std::string()>& run) {
  try {
    std::cout << run() << std::flush;
    return true;
  } catch (const script::ScriptError& e) {
    std::cout << e.printed() << std::flush;
    std::cerr << e.what() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << e.what() << std::endl;
  }
  return false;
}

bool ScriptRunner::runFile(const std::string& path) {
  return report([&] { return interpreter_.runFile(path); });
}

bool ScriptRunner::runLine(const std::string& line, const std::string& source, int lineNumber) {
  return report([&] { return interpreter_.runText(line, source, lineNumber); });
}

bool ScriptRunner::runStream(std::istream& in, const std::string& source) {
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!runLine(line, source, number)) return false;
  }
  return true;
}

}  // namespace sot::shell
