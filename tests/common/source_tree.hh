// Paths into the source tree: ctest sets SOT_SOURCE_DIR; a program run by hand (a benchmark)
// falls back to the tree it was built from.
#pragma once

#include <cstdlib>
#include <string>

namespace sot::test {

inline std::string sourceTreePath(const std::string& relative) {
  const char* source = std::getenv("SOT_SOURCE_DIR");
  return std::string(source ? source : SOT_BUILD_SOURCE_DIR) + "/" + relative;
}

inline std::string hrp2UrdfPath() { return sourceTreePath("models/hrp2/hrp2.urdf"); }

}  // namespace sot::test
