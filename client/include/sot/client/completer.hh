// Completion of what is typed at the coshell prompt: builtins, entity names, and the signals and
// commands of an entity (`sot.pu` → `sot.push`), asked from the server as it is typed.
#pragma once

#include <sot/client/coshell_client.hh>

#include <string>
#include <string_view>
#include <vector>

namespace sot::client {

// Parsers of the server's answers to `pool.list`, `E.signals` and `E.help`.
std::vector<std::string> entityNamesOf(std::string_view poolList);
struct SignalEntry {
  std::string name;
  bool input = false;
  std::string type;  // as the script language names it: "vector", "matrix", "double", ...
};
std::vector<SignalEntry> signalEntriesOf(std::string_view signalsText);
std::vector<std::string> signalNamesOf(std::string_view signalsText);
std::vector<std::string> commandNamesOf(std::string_view helpText);

class Completer {
 public:
  explicit Completer(CoshellClient& client) : client_(client) {}
  // Candidates for `word`, the last word of the line; `firstWord` when nothing precedes it.
  // A server that does not answer gives no candidates rather than an error.
  std::vector<std::string> complete(std::string_view word, bool firstWord);

 private:
  CoshellClient& client_;
};

}  // namespace sot::client
