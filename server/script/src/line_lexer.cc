#include "line_lexer.hh"

#include <sot/graph/value_text.hh>

namespace sot::script {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view LexedLine::restAfter(std::size_t i) const {
  std::size_t b = i < words.size() ? words[i].end : code.size();
  std::size_t e = code.size();
  while (b < e && isBlank(code[b])) ++b;
  while (e > b && isBlank(code[e - 1])) --e;
  return code.substr(b, e - b);
}

LexedLine lexLine(std::string_view line) {
  LexedLine lexed;
  std::size_t pos = 0;
  bool inWord = false;
  Word word;
  while (pos < line.size()) {
    const char c = line[pos];
    if (c == '#') break;
    if (isBlank(c)) {
      if (inWord) {
        word.end = pos;
        lexed.words.push_back(std::move(word));
        word = Word{};
        inWord = false;
      }
      ++pos;
      continue;
    }
    if (!inWord) {
      word.begin = pos;
      inWord = true;
    }
    if (c == '"') {
      std::string unquoted;
      pos += graph::readQuoted(line.substr(pos), unquoted);
      word.text += unquoted;
    } else {
      word.text += c;
      ++pos;
    }
  }
  if (inWord) {
    word.end = pos;
    lexed.words.push_back(std::move(word));
  }
  lexed.code = line.substr(0, pos);
  return lexed;
}

}  // namespace sot::script
