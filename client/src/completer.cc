#include <sot/client/completer.hh>

#include <algorithm>
#include <sstream>

namespace sot::client {
namespace {

const std::vector<std::string>& builtins() {
  static const std::vector<std::string> names{"loadPlugin", "unloadPlugin", "new",     "destroy", "plug", "unplug",
                                              "set",        "get",          "compute", "run",     "help"};
  return names;
}

std::vector<std::string> lines(std::string_view text) {
  std::vector<std::string> out;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string firstWord(std::string_view text) {
  const std::size_t start = text.find_first_not_of(' ');
  if (start == std::string_view::npos) return {};
  const std::size_t end = text.find_first_of(" :", start);
  return std::string(text.substr(start, end == std::string_view::npos ? text.npos : end - start));
}

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

}  // namespace

// "name (Class)" per line.
std::vector<std::string> entityNamesOf(std::string_view poolList) {
  std::vector<std::string> names;
  for (const std::string& line : lines(poolList)) {
    if (line.find(" (") == std::string::npos) continue;
    names.push_back(line.substr(0, line.find(" (")));
  }
  return names;
}

// "in  name (type): help" or "out name (type): help".
std::vector<SignalEntry> signalEntriesOf(std::string_view signalsText) {
  std::vector<SignalEntry> entries;
  for (const std::string& line : lines(signalsText)) {
    const bool input = startsWith(line, "in ");
    if (!input && !startsWith(line, "out ")) continue;
    const std::string_view rest = std::string_view(line).substr(line.find(' '));
    SignalEntry entry{firstWord(rest), input, {}};
    const std::size_t open = line.find(" (");
    const std::size_t close = line.find(')', open);
    if (open != std::string::npos && close != std::string::npos) entry.type = line.substr(open + 2, close - open - 2);
    entries.push_back(std::move(entry));
  }
  return entries;
}

std::vector<std::string> signalNamesOf(std::string_view signalsText) {
  std::vector<std::string> names;
  for (SignalEntry& entry : signalEntriesOf(signalsText)) names.push_back(std::move(entry.name));
  return names;
}

// "- name ARGS: help".
std::vector<std::string> commandNamesOf(std::string_view helpText) {
  std::vector<std::string> names;
  for (const std::string& line : lines(helpText)) {
    if (startsWith(line, "- ")) names.push_back(firstWord(std::string_view(line).substr(2)));
  }
  return names;
}

std::vector<std::string> Completer::complete(std::string_view word, bool firstWord) {
  std::vector<std::string> candidates;
  try {
    const std::size_t dot = word.find('.');
    if (dot == std::string_view::npos) {
      if (firstWord) candidates = builtins();
      for (const std::string& e : entityNamesOf(client_.runAndRead("pool.list"))) candidates.push_back(e);
    } else {
      const std::string entity(word.substr(0, dot));
      for (const std::string& s : signalNamesOf(client_.runAndRead(entity + ".signals")))
        candidates.push_back(entity + "." + s);
      for (const std::string& c : commandNamesOf(client_.runAndRead(entity + ".help")))
        candidates.push_back(entity + "." + c);
    }
  } catch (const std::exception&) {
    return {};
  }
  std::erase_if(candidates, [&](const std::string& c) { return !startsWith(c, word); });
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  return candidates;
}

}  // namespace sot::client
