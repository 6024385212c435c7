#include "kdl_tree_from_model.hh"

#include <stdexcept>

namespace sot::model::test {

KDL::Frame toKdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

Eigen::Isometry3d fromKdl(const KDL::Frame& F) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()[r] = F.p[r];
  }
  return X;
}

namespace {

KDL::RigidBodyInertia inertiaOf(const Body& body) {
  const Eigen::Matrix3d& I = body.inertia;
  return KDL::RigidBodyInertia(body.mass, KDL::Vector(body.com.x(), body.com.y(), body.com.z()),
                               KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

}  // namespace

KdlRobot kdlTreeFromModel(const Model& model, const Eigen::Isometry3d& basePlacement) {
  KdlRobot robot{KDL::Tree("world"), {}};
  const Body& base = model.bodies[0];
  robot.tree.addSegment(
      KDL::Segment(base.name, KDL::Joint("base_fixed", KDL::Joint::None), toKdl(basePlacement), inertiaOf(base)),
      "world");
  robot.segmentOfBody.push_back(base.name);
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    const Body& body = model.bodies[i];
    Eigen::Isometry3d jointFrame = Eigen::Isometry3d::Identity();
    jointFrame.linear() = body.jointRotation;
    jointFrame.translation() = body.jointTranslation;
    const Eigen::Vector3d axisInParent = body.jointRotation * body.axis;
    const KDL::Joint joint(model.jointNames[static_cast<std::size_t>(body.velocityIndex - 6)],
                           KDL::Vector(body.jointTranslation.x(), body.jointTranslation.y(), body.jointTranslation.z()),
                           KDL::Vector(axisInParent.x(), axisInParent.y(), axisInParent.z()), KDL::Joint::RotAxis);
    if (!robot.tree.addSegment(KDL::Segment(body.name, joint, toKdl(jointFrame), inertiaOf(body)),
                               model.bodies[static_cast<std::size_t>(body.parent)].name)) {
      throw std::runtime_error("KDL refused segment " + body.name);
    }
    robot.segmentOfBody.push_back(body.name);
  }
  return robot;
}

KdlCenterOfMass::KdlCenterOfMass(const KdlRobot& robot)
    : placements_(robot.tree),
      jacobians_(robot.tree),
      bodyJacobian_(robot.tree.getNrOfJoints()),
      jacobian_(3, robot.tree.getNrOfJoints()) {
  for (const std::string& name : robot.segmentOfBody) {
    const KDL::RigidBodyInertia& inertia = GetTreeElementSegment(robot.tree.getSegments().at(name)).getInertia();
    bodies_.push_back({name, inertia.getMass(), inertia.getCOG()});
    totalMass_ += inertia.getMass();
  }
}

void KdlCenterOfMass::compute(const KDL::JntArray& q) {
  KDL::Vector firstMoment = KDL::Vector::Zero();
  jacobian_.setZero();
  KDL::Frame placement;
  for (const BodySegment& body : bodies_) {
    if (placements_.JntToCart(q, placement, body.name) < 0 || jacobians_.JntToJac(q, bodyJacobian_, body.name) < 0) {
      throw std::runtime_error("KDL failed on segment " + body.name);
    }
    const KDL::Vector bodyCom = placement * body.com;
    firstMoment += body.mass * bodyCom;
    // KDL's Jacobian moves the segment's origin; the body's centre of mass is what counts.
    bodyJacobian_.changeRefPoint(bodyCom - placement.p);
    jacobian_ += body.mass * bodyJacobian_.data.topRows<3>();
  }
  com_ = Eigen::Vector3d(firstMoment.x(), firstMoment.y(), firstMoment.z()) / totalMass_;
  jacobian_ /= totalMass_;
}

KdlJointSpaceInertia::KdlJointSpaceInertia(const KDL::Tree& tree)
    : inverseDynamics_(tree, KDL::Vector::Zero()),
      atRest_(tree.getNrOfJoints()),
      unitAcceleration_(tree.getNrOfJoints()),
      torques_(tree.getNrOfJoints()),
      inertia_(tree.getNrOfJoints(), tree.getNrOfJoints()) {}

const Eigen::MatrixXd& KdlJointSpaceInertia::compute(const KDL::JntArray& q) {
  const KDL::WrenchMap noExternalForce;
  for (unsigned k = 0; k < unitAcceleration_.rows(); ++k) {
    unitAcceleration_(k) = 1;
    if (inverseDynamics_.CartToJnt(q, atRest_, unitAcceleration_, noExternalForce, torques_) < 0) {
      throw std::runtime_error("KDL's inverse dynamics failed");
    }
    inertia_.col(k) = torques_.data;
    unitAcceleration_(k) = 0;
  }
  return inertia_;
}

}  // namespace sot::model::test
