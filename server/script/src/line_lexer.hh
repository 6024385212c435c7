// Splits one script line into words: blanks separate them, "double quotes" group them (with the
// escapes of the literal syntax), and '#' outside quotes starts a comment.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sot::script {

struct Word {
  std::string text;       // quotes removed, escapes decoded
  std::size_t begin = 0;  // offsets in the line
  std::size_t end = 0;
};

struct LexedLine {
  std::string_view code;  // the line without its comment
  std::vector<Word> words;

  // The raw text after word i, without surrounding blanks: the VALUE of `set E.sig VALUE`.
  std::string_view restAfter(std::size_t i) const;
};

// Throws GraphError on an unterminated quote or a bad escape. `line` must outlive the result.
LexedLine lexLine(std::string_view line);

bool isBlank(char c);

}  // namespace sot::script
