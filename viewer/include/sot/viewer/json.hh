// The little JSON the viewer speaks: writing strings and numbers into its text messages, and
// reading the page's messages, which are flat objects ({"type":"watch","signal":"dyn.com"}).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace sot::viewer {

// A quoted JSON string; control characters and non-ASCII bytes are escaped.
std::string jsonString(std::string_view text);
// A JSON number, or null when it is not finite.
std::string jsonNumber(double value);

// The viewer's messages to its pages (docs/viewer.md): hello (a NaN duration is null, as live),
// the watched signals, an error.
std::string helloMessage(std::string_view mode, const std::vector<std::string>& joints, double duration);
std::string signalsMessage(const std::vector<std::string>& names);
std::string errorMessage(std::string_view text);

struct ClientMessage {
  std::string type;                                         // watch, unwatch, play, pause, speed, seek
  std::string signal;                                       // watch, unwatch
  double value = std::numeric_limits<double>::quiet_NaN();  // speed
  double time = std::numeric_limits<double>::quiet_NaN();   // seek
};

// Throws std::invalid_argument saying what is wrong and where: not an object, a nested value,
// a key given twice, no "type", more than kMaxClientMessage bytes. Other keys are ignored.
inline constexpr std::size_t kMaxClientMessage = 4096;
ClientMessage parseClientMessage(std::string_view text);

}  // namespace sot::viewer
