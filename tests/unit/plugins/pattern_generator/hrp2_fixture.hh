// HRP-2 in half-sitting (docs/architecture.md §5), for the walking tests.
#pragma once

#include <sot/model/load_urdf.hh>

#include "hrp2_half_sitting.hh"
#include "source_tree.hh"

#include <cstdlib>
#include <string>

namespace sot::pattern_generator::test {

inline std::string hrp2Urdf() { return sot::test::hrp2UrdfPath(); }

using sot::test::halfSitting;

}  // namespace sot::pattern_generator::test
