#include <sot/graph/entity.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/value_text.hh>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace sot::graph {
namespace {

// Literals echoed in errors are cut around the interesting character and made printable, so a
// megabyte of junk gives a readable message.
std::string excerpt(std::string_view text, std::size_t around = 0) {
  constexpr std::size_t kWidth = 32;
  std::size_t begin = 0;
  std::size_t end = text.size();
  if (text.size() > 2 * kWidth) {
    begin = around > kWidth ? around - kWidth : 0;
    end = std::min(text.size(), begin + 2 * kWidth);
  }
  std::string out = begin > 0 ? "..." : "";
  for (std::size_t i = begin; i < end; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return end < text.size() ? out + "..." : out;
}

// A cursor over a literal; errors say which character was unexpected.
class Reader {
 public:
  Reader(std::string_view text, SignalType type) : text_(text), type_(type) {}

  void skipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  bool atEnd() {
    skipSpace();
    return pos_ == text_.size();
  }
  void expect(char c) {
    skipSpace();
    if (pos_ >= text_.size() || text_[pos_] != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }
  bool accept(char c) {
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double number() {
    skipSpace();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && std::string_view(",()[] \t").find(text_[pos_]) == std::string_view::npos) ++pos_;
    if (start == pos_) fail("expected a number");
    const std::string_view word = text_.substr(start, pos_ - start);
    try {
      return parseNumber(word, "");
    } catch (const GraphError&) {
      pos_ = start;
      fail("'" + excerpt(word) + "' is not a finite number");
    }
  }
  long count() {
    const std::size_t start = pos_;
    const double n = number();
    if (n < 0 || n != std::floor(n) || n > 1e6) {
      pos_ = start;
      fail("expected a size (a whole number, at most 1000000)");
    }
    return static_cast<long>(n);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw GraphError("bad " + std::string(typeName(type_)) + " literal '" + excerpt(text_, pos_) + "': " + what +
                     " at character " + std::to_string(pos_ + 1));
  }

 private:
  std::string_view text_;
  SignalType type_;
  std::size_t pos_ = 0;
};

Vector readVector(Reader& r) {
  r.expect('[');
  const long n = r.count();
  r.expect(']');
  r.expect('(');
  Vector v(n);
  for (long i = 0; i < n; ++i) {
    if (i > 0) r.expect(',');
    if (i == 0 && n > 0 && r.accept(')')) r.fail("expected " + std::to_string(n) + " numbers, got 0");
    v[i] = r.number();
    if (i + 1 < n && r.accept(')')) r.fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(i + 1));
  }
  if (r.accept(',')) r.fail("more than the " + std::to_string(n) + " numbers announced");
  r.expect(')');
  return v;
}

Matrix readMatrix(Reader& r) {
  r.expect('[');
  const long rows = r.count();
  r.expect(',');
  const long cols = r.count();
  r.expect(']');
  if (rows * cols > 1000000) r.fail("more than 1000000 entries");
  r.expect('(');
  Matrix m(rows, cols);
  for (long i = 0; i < rows; ++i) {
    if (i > 0) r.expect(',');
    r.expect('(');
    for (long j = 0; j < cols; ++j) {
      if (j > 0) {
        if (r.accept(')'))
          r.fail("row " + std::to_string(i + 1) + " has " + std::to_string(j) + " numbers, expected " +
                 std::to_string(cols));
        r.expect(',');
      }
      m(i, j) = r.number();
    }
    if (r.accept(',')) r.fail("row " + std::to_string(i + 1) + " has more than " + std::to_string(cols) + " numbers");
    r.expect(')');
  }
  if (r.accept(',')) r.fail("more than the " + std::to_string(rows) + " rows announced");
  r.expect(')');
  return m;
}

std::string trimmed(std::string_view text) {
  std::size_t b = 0;
  std::size_t e = text.size();
  while (b < e && (text[b] == ' ' || text[b] == '\t')) ++b;
  while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t')) --e;
  return std::string(text.substr(b, e - b));
}

void appendMatrix(std::string& out, const Eigen::Ref<const Matrix>& m) {
  out += "[" + std::to_string(m.rows()) + "," + std::to_string(m.cols()) + "](";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out += i > 0 ? ",(" : "(";
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (j > 0) out += ',';
      out += formatNumber(m(i, j));
    }
    out += ')';
  }
  out += ')';
}

// Text that would not read back as itself without quotes: empty, padded, quoted, or holding
// what the script reads as a comment or a line end.
bool needsQuotes(std::string_view text) {
  if (text.empty() || text.front() == ' ' || text.front() == '\t' || text.back() == ' ' || text.back() == '\t') {
    return true;
  }
  return text.find_first_of("\"#\n\r") != std::string_view::npos;
}

}  // namespace

std::string quoteText(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

std::size_t readQuoted(std::string_view text, std::string& out) {
  out.clear();
  if (text.empty() || text.front() != '"') throw GraphError("expected a quoted string");
  for (std::size_t i = 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') return i + 1;
    if (c != '\\') {
      out += c;
      continue;
    }
    if (++i == text.size()) break;
    switch (text[i]) {
      case '"': out += '"'; break;
      case '\\': out += '\\'; break;
      case 'n': out += '\n'; break;
      case 't': out += '\t'; break;
      case 'r': out += '\r'; break;
      default:
        throw GraphError("bad escape '\\" + excerpt(text.substr(i, 1)) + "' in the string " + excerpt(text, i) +
                         " (known: \\\" \\\\ \\n \\t \\r)");
    }
  }
  throw GraphError("missing closing quote in the string " + excerpt(text));
}

std::string formatNumber(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

std::string formatValue(const Value& value) {
  switch (static_cast<SignalType>(value.index())) {
    case SignalType::Double: return formatNumber(std::get<double>(value));
    case SignalType::Int: return std::to_string(std::get<int>(value));
    case SignalType::Bool: return std::get<bool>(value) ? "true" : "false";
    case SignalType::Vector: {
      const Vector& v = std::get<Vector>(value);
      std::string out = "[" + std::to_string(v.size()) + "](";
      for (Eigen::Index i = 0; i < v.size(); ++i) {
        if (i > 0) out += ',';
        out += formatNumber(v[i]);
      }
      return out + ")";
    }
    case SignalType::Matrix: {
      std::string out;
      appendMatrix(out, std::get<Matrix>(value));
      return out;
    }
    case SignalType::Homogeneous: {
      std::string out;
      appendMatrix(out, std::get<Homogeneous>(value));
      return out;
    }
    case SignalType::Flags: {
      const Flags& f = std::get<Flags>(value);
      if (f.count() == 0 && f.rest()) return "*";
      std::string out;
      for (int i = 0; i < f.count(); ++i) out += f[i] ? '1' : '0';
      return out.empty() ? "0" : out;
    }
    case SignalType::String: {
      const std::string& text = std::get<std::string>(value);
      return needsQuotes(text) ? quoteText(text) : text;
    }
    case SignalType::EntityRef: {
      const Entity* e = std::get<EntityRef>(value).entity;
      return e ? e->name() : "none";
    }
  }
  return "";
}

Value parseValue(SignalType type, std::string_view text, const Pool* pool) {
  Reader r(text, type);
  switch (type) {
    case SignalType::Double: {
      const double x = r.number();
      if (!r.atEnd()) r.fail("unexpected text after the number");
      return x;
    }
    case SignalType::Int: {
      const std::string word = trimmed(text);
      long n = 0;
      try {
        n = parseInteger(word, "");
      } catch (const GraphError&) {
        throw GraphError("bad int literal '" + excerpt(word) + "': expected a whole number");
      }
      if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max()) {
        throw GraphError("bad int literal '" + word + "': out of the range of an int");
      }
      return static_cast<int>(n);
    }
    case SignalType::Bool: {
      const std::string word = trimmed(text);
      if (word == "true" || word == "1") return true;
      if (word == "false" || word == "0") return false;
      throw GraphError("bad bool literal '" + excerpt(word) + "': expected true, false, 1 or 0");
    }
    case SignalType::Vector: {
      Vector v = readVector(r);
      if (!r.atEnd()) r.fail("unexpected text after the vector");
      return v;
    }
    case SignalType::Matrix: {
      Matrix m = readMatrix(r);
      if (!r.atEnd()) r.fail("unexpected text after the matrix");
      return m;
    }
    case SignalType::Homogeneous: {
      const Matrix m = readMatrix(r);
      if (!r.atEnd()) r.fail("unexpected text after the matrix");
      if (m.rows() != 4 || m.cols() != 4) {
        throw GraphError("bad homogeneous matrix literal: expected a 4x4 matrix, got " + std::to_string(m.rows()) +
                         "x" + std::to_string(m.cols()));
      }
      if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
        throw GraphError("bad homogeneous matrix literal: the last row must be (0,0,0,1)");
      }
      return Homogeneous(m);
    }
    case SignalType::Flags: {
      const std::string word = trimmed(text);
      if (word == "*") return Flags::all();
      if (word.empty()) throw GraphError("bad flags literal '': expected bits such as 111000, or *");
      try {
        return Flags::fromBits(word);
      } catch (const GraphError& e) {
        throw GraphError("bad flags literal '" + excerpt(word) + "': " + e.what());
      }
    }
    case SignalType::String: {
      const std::string word = trimmed(text);
      if (word.empty() || word.front() != '"') return word;
      std::string unquoted;
      const std::size_t used = readQuoted(word, unquoted);
      if (used != word.size()) {
        throw GraphError("bad string literal '" + excerpt(word, used) + "': unexpected text after the closing quote");
      }
      return unquoted;
    }
    case SignalType::EntityRef: {
      const std::string word = trimmed(text);
      if (word == "none") return EntityRef{};
      if (!isValidEntityName(word)) {
        throw GraphError("bad entity reference '" + excerpt(word) + "': expected the name of an entity, or none");
      }
      if (!pool) throw GraphError("entity reference '" + word + "' cannot be resolved here");
      return EntityRef{&pool->get(word)};
    }
  }
  throw GraphError("unknown signal type");
}

}  // namespace sot::graph
