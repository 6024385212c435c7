// The axes an operational point's Jacobian Jq is given in, and the `frame [local|world]`
// command of the entities that read one (FeaturePoint6d, sot-force's TaskForce).
#pragma once

#include <sot/graph/entity.hh>

#include <string>

namespace sot::core {

// Local: [v; ω] of the point in its own frame (Dynamic's J<point>); World: in world axes.
enum class JacobianFrame { Local, World };

// The frame named by the command's first argument; throws naming the command otherwise.
JacobianFrame parseJacobianFrame(const graph::CommandArgs& args);
// What the command prints: "local\n" or "world\n".
std::string jacobianFrameText(JacobianFrame frame);

}  // namespace sot::core
