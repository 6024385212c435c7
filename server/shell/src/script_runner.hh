// Runs scripts, lines and streams through an interpreter, printing their output to stdout and
// their errors to stderr. Each call says whether everything it ran succeeded.
#pragma once

#include <sot/script/interpreter.hh>

#include <functional>
#include <istream>
#include <string>

namespace sot::shell {

class ScriptRunner {
 public:
  explicit ScriptRunner(script::Interpreter& interpreter) : interpreter_(interpreter) {}

  bool runFile(const std::string& path);
  // One `-c` line (or an interactive one), shown in errors as `source:line`.
  bool runLine(const std::string& line, const std::string& source, int lineNumber);
  // Line after line as they arrive (a pipe), stopping at the first failing line.
  bool runStream(std::istream& in, const std::string& source);

 private:
  bool report(const std::function<std::string()>& run);
  script::Interpreter& interpreter_;
};

}  // namespace sot::shell
