// Object File Format mesh (OFF) to binary STL, coordinates unchanged.
#pragma once

#include <string>

namespace sot::tools {

// Polygons are split into triangle fans; facet normals follow the right-hand rule.
// Throws std::runtime_error naming the file on any malformed input.
void convertOffToStl(const std::string& offPath, const std::string& stlPath, const std::string& solidName);

}  // namespace sot::tools
