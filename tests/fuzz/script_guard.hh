// What the fuzz targets refuse to hand to the interpreter.
#pragma once

#include <string_view>

namespace sot::fuzz {

// Words that reach outside the process (files written, libraries loaded) or loop for as long as
// they are told (ticks, repeated scaling): not the robustness under test.
inline bool reachesOutside(std::string_view text) {
  for (std::string_view word : {"writegraph", "Plugin", "tick", "scale"}) {
    if (text.find(word) != std::string_view::npos) return true;
  }
  return false;
}

}  // namespace sot::fuzz
