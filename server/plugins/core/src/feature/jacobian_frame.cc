#include <sot/core/feature/jacobian_frame.hh>

namespace sot::core {

JacobianFrame parseJacobianFrame(const graph::CommandArgs& args) {
  if (args.text(0) == "local") return JacobianFrame::Local;
  if (args.text(0) == "world") return JacobianFrame::World;
  throw graph::GraphError(args.where() + ": expected local or world, got '" + args.text(0) + "'");
}

std::string jacobianFrameText(JacobianFrame frame) { return frame == JacobianFrame::Local ? "local\n" : "world\n"; }

}  // namespace sot::core
