// Signal values as text, in the script's literal syntax; what format() prints, parse() reads.
//
//   double, int    1.5  -0  2e-3         bool   true false (or 1 0)
//   vector         [3](0,-0,0.64)        matrix [2,3]((1,2,3),(4,5,6))
//   homogeneous    a 4x4 matrix literal whose last row is (0,0,0,1)
//   flags          111000 (bit i is character i; later bits 0), or * for all
//   string         the text as given, or "quoted" with \" \\ \n \t \r escapes
//   entity ref     an entity name, or none
#pragma once

#include <sot/graph/types.hh>

#include <string>
#include <string_view>

namespace sot::graph {

class Pool;

std::string formatValue(const Value& value);
// Throws GraphError saying what was expected and at which character. Entity references are
// looked up in `pool`. NaN, infinities and out-of-range numbers are refused.
Value parseValue(SignalType type, std::string_view text, const Pool* pool);
// Shortest text that reads back to the same double.
std::string formatNumber(double x);

// A string in double quotes with its escapes, e.g. "a \"b\"".
std::string quoteText(std::string_view text);
// Reads the quoted string at the start of `text` (which starts with '"') into `out` and returns
// how many characters it took; throws GraphError on a missing closing quote or a bad escape.
std::size_t readQuoted(std::string_view text, std::string& out);

}  // namespace sot::graph
