#include <sot/core/compose.hh>

#include <Eigen/Geometry>

namespace sot::core {

Compose::Compose(const std::string& name) : Entity(name) {
  sout.computeWith([this](Homogeneous& out, Time t) {
        const Vector& v = sin(t);
        if (v.size() != 6) throw GraphError(this->name() + ".sin: expected 6 entries, got " + std::to_string(v.size()));
        out.setIdentity();
        out.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                                        .toRotationMatrix();
        out.topRightCorner<3, 1>() = v.head<3>();
      })
      .dependsOn(sin);
}

}  // namespace sot::core
