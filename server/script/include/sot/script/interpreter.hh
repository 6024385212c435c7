// The script language of the Stack of Tasks (docs/script-language.md): line oriented, `#` comments.
//
//   loadPlugin NAME | unloadPlugin NAME | new CLASS NAME | destroy NAME
//   plug A.out B.in | unplug B.in | set E.sig VALUE | get E.sig | compute E.sig [T]
//   run FILE | help [CMD] | E.cmd ARGS...
//
// Words are separated by blanks; "double quotes" keep blanks (and '#') in a word, with the
// escapes \" \\ \n \t \r. The VALUE of `set` is the rest of the line, in the literal syntax of
// sot/graph/value_text.hh, which is also what `get` prints.
//
// An Interpreter works on one engine's graph and must be used from the thread that owns the
// graph at that moment: inside a job given to Engine::post, or directly when no loop ticks.
#pragma once

#include <sot/graph/engine.hh>

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace sot::script {

struct SourceLocation {
  std::string file;  // "<command>" (or the name given) for text that is not a file
  int line = 0;
};

// A failing line. what() is "file:line: message", preceded by the include chain
// ("in walk.sot:3 (run)\n") when the line was reached through `run`.
class ScriptError : public graph::GraphError {
 public:
  ScriptError(std::string message, std::vector<SourceLocation> chain);
  // With what the lines before the failing one printed.
  ScriptError(std::string message, std::vector<SourceLocation> chain, std::string printed);
  const std::string& message() const { return message_; }
  // Outermost first; the last entry is the failing line.
  const std::vector<SourceLocation>& chain() const { return chain_; }
  // The output of the lines that succeeded before the failing one.
  const std::string& printed() const { return printed_; }

 private:
  std::string message_;
  std::vector<SourceLocation> chain_;
  std::string printed_;
};

class Interpreter {
 public:
  explicit Interpreter(graph::Engine& engine);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  // Runs the lines of `text` in order and returns what they printed. The first failing line
  // throws ScriptError; the graph is then exactly as it was before that line.
  std::string runText(std::string_view text, const std::string& sourceName = "<command>");
  // The same, numbering the lines from `firstLine` (an interactive session, line after line).
  std::string runText(std::string_view text, const std::string& sourceName, int firstLine);
  // Runs a script file (relative `run FILE` inside it resolve against its folder).
  std::string runFile(const std::string& path);

  // How long one call may compute while it holds a running control loop (3 ms of the thread's CPU
  // time by default: time the machine gave to other work does not count): past it, the call stops
  // at the next line with a ScriptError asking to split it.
  void setLoopHoldLimit(std::chrono::microseconds limit);

  // What running `text` may do, by its least harmless line (blank lines and comments aside):
  // Describes when every line is `help` or an entity command tagged so (until a command changes
  // the graph, Engine::structureChanges, it prints what it printed); Reads when every line changes
  // nothing (those, `get`, the entity commands an observer may run); Changes otherwise, a line
  // that would fail included. Graph thread, as runText.
  graph::Effect effectOf(std::string_view text) const;

  // Completions of the last word of `line` (builtins, entity names, ENTITY.signal, ENTITY.command).
  std::vector<std::string> complete(std::string_view line) const;
  // Builtin names, for help and completion.
  static std::vector<std::string> builtins();

  graph::Engine& engine() { return engine_; }

 private:
  struct Impl;
  graph::Engine& engine_;
  Impl* impl_;
};

}  // namespace sot::script
