#include <sot/script/interpreter.hh>

namespace sot::script {
namespace {

std::string where(const SourceLocation& at) { return at.line > 0 ? at.file + ":" + std::to_string(at.line) : at.file; }

std::string describe(const std::string& message, const std::vector<SourceLocation>& chain) {
  if (chain.empty()) return message;
  std::string text;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) text += "in " + where(chain[i]) + " (run)\n";
  return text + where(chain.back()) + ": " + message;
}

}  // namespace

ScriptError::ScriptError(std::string message, std::vector<SourceLocation> chain)
    : ScriptError(std::move(message), std::move(chain), std::string()) {}

ScriptError::ScriptError(std::string message, std::vector<SourceLocation> chain, std::string printed)
    : graph::GraphError(describe(message, chain)),
      message_(std::move(message)),
      chain_(std::move(chain)),
      printed_(std::move(printed)) {}

}  // namespace sot::script
