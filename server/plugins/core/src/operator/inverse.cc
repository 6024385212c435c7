#include <sot/core/operator/inverse.hh>

namespace sot::core {

Inverse::Inverse(const std::string& name) : graph::Entity(name) {
  sout.computeWith([this](graph::Homogeneous& out, graph::Time t) {
        const graph::Homogeneous& m = sin(t);
        out.setIdentity();
        out.topLeftCorner<3, 3>() = m.topLeftCorner<3, 3>().transpose();
        out.topRightCorner<3, 1>().noalias() = -m.topLeftCorner<3, 3>().transpose() * m.topRightCorner<3, 1>();
      })
      .dependsOn(sin);
}

}  // namespace sot::core
