#include <sot/viewer/json.hh>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace sot::viewer {

std::string jsonString(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (byte < 0x20 || byte >= 0x7f) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", byte);
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

namespace {

std::string stringArray(const std::vector<std::string>& items) {
  std::string json = "[";
  for (std::size_t i = 0; i < items.size(); ++i) json += (i ? "," : "") + jsonString(items[i]);
  return json + "]";
}

}  // namespace

std::string helloMessage(std::string_view mode, const std::vector<std::string>& joints, double duration) {
  return R"({"type":"hello","mode":)" + jsonString(mode) + ",\"joints\":" + stringArray(joints) +
         ",\"duration\":" + jsonNumber(duration) + "}";
}

std::string signalsMessage(const std::vector<std::string>& names) {
  return R"({"type":"signals","names":)" + stringArray(names) + "}";
}

std::string errorMessage(std::string_view text) { return R"({"type":"error","message":)" + jsonString(text) + "}"; }

namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  ClientMessage object() {
    ClientMessage message;
    std::set<std::string> seen;
    expect('{');
    if (!consume('}')) {
      do {
        const std::string key = string();
        if (!seen.insert(key).second) fail("the key \"" + key + "\" is given twice");
        expect(':');
        value(key, message);
      } while (consume(','));
      expect('}');
    }
    skipSpace();
    if (position_ != text_.size()) fail("text after the object");
    if (message.type.empty()) fail("no \"type\"");
    return message;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("message at byte " + std::to_string(position_) + ": " + what);
  }
  void skipSpace() {
    while (position_ < text_.size() && (text_[position_] == ' ' || text_[position_] == '\n' ||
                                        text_[position_] == '\t' || text_[position_] == '\r'))
      ++position_;
  }
  bool consume(char c) {
    skipSpace();
    if (position_ < text_.size() && text_[position_] == c) {
      ++position_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!consume(c)) fail(std::string("expected '") + c + "'");
  }

  std::string string() {
    expect('"');
    std::string out;
    while (true) {
      if (position_ >= text_.size()) fail("unterminated string");
      const char c = text_[position_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("a control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (position_ >= text_.size()) fail("unterminated string");
      switch (const char e = text_[position_++]) {
        case '"':
        case '\\':
        case '/': out += e; break;
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          unsigned code = 0;
          if (position_ + 4 > text_.size() ||
              std::from_chars(text_.data() + position_, text_.data() + position_ + 4, code, 16).ptr !=
                  text_.data() + position_ + 4)
            fail("a \\u escape needs four hexadecimal digits");
          position_ += 4;
          // Names are ASCII; anything else is kept as a marker that no name matches.
          out += code < 0x80 ? static_cast<char>(code) : '?';
          break;
        }
        default: fail(std::string("unknown escape \\") + e);
      }
    }
  }

  double number() {
    skipSpace();
    double value = 0;
    const char* begin = text_.data() + position_;
    const auto [end, error] = std::from_chars(begin, text_.data() + text_.size(), value);
    if (error != std::errc() || !std::isfinite(value)) fail("expected a finite number");
    position_ += static_cast<std::size_t>(end - begin);
    return value;
  }

  void value(const std::string& key, ClientMessage& message) {
    skipSpace();
    if (position_ >= text_.size()) fail("expected a value");
    const char c = text_[position_];
    if (c == '{' || c == '[') fail("nested values are not understood (key \"" + key + "\")");
    if (c == '"') {
      std::string text = string();
      if (key == "type")
        message.type = std::move(text);
      else if (key == "signal")
        message.signal = std::move(text);
      else if (key == "value" || key == "time")
        fail("\"" + key + "\" must be a number");
      return;
    }
    for (const std::string_view word : {"true", "false", "null"}) {
      if (text_.substr(position_, word.size()) == word) {
        position_ += word.size();
        if (key == "type" || key == "signal" || key == "value" || key == "time") fail("bad value for \"" + key + "\"");
        return;
      }
    }
    const double parsed = number();
    if (key == "value")
      message.value = parsed;
    else if (key == "time")
      message.time = parsed;
    else if (key == "type" || key == "signal")
      fail("\"" + key + "\" must be a string");
  }

  std::string_view text_;
  std::size_t position_ = 0;
};

}  // namespace

ClientMessage parseClientMessage(std::string_view text) {
  if (text.size() > kMaxClientMessage)
    throw std::invalid_argument("message of " + std::to_string(text.size()) + " bytes (at most " +
                                std::to_string(kMaxClientMessage) + ")");
  return Parser(text).object();
}

}  // namespace sot::viewer
