// How the states write numbers and poses in their messages.
#pragma once

#include <string>

namespace sot::decision {

// x with `digits` decimals: "0.700".
std::string fixed(double x, int digits = 3);
// "(0.700, 0.000, 0.0°)"
std::string describePose(double x, double y, double yawRadians);

}  // namespace sot::decision
