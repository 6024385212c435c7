// The entity graph drawn for the page: Graphviz's dot turns `pool.graph` into SVG.
#pragma once

#include <string>

namespace sot::viewer {

// The SVG of a dot text; when dot fails or is missing, an SVG that says why.
std::string drawGraph(const std::string& dot);

}  // namespace sot::viewer
