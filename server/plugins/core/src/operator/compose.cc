#include <sot/core/operator/compose.hh>

#include <sot/model/free_flyer.hh>

namespace sot::core {

Compose::Compose(const std::string& name) : graph::Entity(name) {
  sout.computeWith([this](graph::Homogeneous& out, graph::Time t) {
        const graph::Vector& v = sin(t);
        if (v.size() != 6)
          throw graph::GraphError(this->name() + ".sin: expected 6 entries, got " + std::to_string(v.size()));
        out.setIdentity();
        out.topLeftCorner<3, 3>() = model::rpyToRotation(v.segment<3>(3));
        out.topRightCorner<3, 1>() = v.head<3>();
      })
      .dependsOn(sin);
}

}  // namespace sot::core
