// The builtins of the script language (docs/script-language.md) and the executor of one line.
#pragma once

#include "line_lexer.hh"

#include <sot/graph/engine.hh>

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace sot::script {

struct BuiltinInfo {
  std::string_view name;
  std::string_view usage;
  std::string_view help;
  std::size_t minArgs;
  std::size_t maxArgs;
};

const std::vector<BuiltinInfo>& builtinTable();
const BuiltinInfo* findBuiltin(std::string_view name);

// Runs one line on the graph. Every argument is checked before anything changes, so a line that
// throws leaves the graph as it found it.
class LineExecutor {
 public:
  // Runs the script at `path` (already resolved), shown in messages as `shownName`.
  using RunFile =
      std::function<void(const std::filesystem::path& path, const std::string& shownName, std::string& out)>;

  LineExecutor(graph::Engine& engine, RunFile runFile);
  // `folder` resolves a relative `run FILE`; what the line prints is appended to `out`.
  void execute(const LexedLine& line, const std::filesystem::path& folder, std::string& out);

 private:
  void runBuiltin(const BuiltinInfo& builtin, const LexedLine& line, const std::filesystem::path& folder,
                  std::string& out);
  void runEntityCommand(const LexedLine& line, std::string& out);
  std::string help(const std::vector<Word>& words) const;
  graph::Entity& entityNamed(const std::string& word) const;
  graph::SignalBase& signalNamed(const std::string& word) const;

  graph::Engine& engine_;
  RunFile runFile_;
};

}  // namespace sot::script
