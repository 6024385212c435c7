#include "text.hh"

#include <cstdio>
#include <numbers>

namespace sot::decision {

std::string fixed(double x, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, x);
  return text;
}

std::string describePose(double x, double y, double yawRadians) {
  return "(" + fixed(x) + ", " + fixed(y) + ", " + fixed(yawRadians * 180 / std::numbers::pi, 1) + "°)";
}

}  // namespace sot::decision
