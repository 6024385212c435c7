#include <sot/pattern_generator/whole_body_ik.hh>

#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>

#include <stdexcept>

namespace sot::pattern_generator {
namespace {

Eigen::Matrix3d elementaryRotation(model::AxisKind kind, const Eigen::Vector3d& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d R;
  switch (kind) {
    case model::AxisKind::X: R << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case model::AxisKind::Y: R << c, 0, s, 0, 1, 0, -s, 0, c; break;
    case model::AxisKind::Z: R << c, -s, 0, s, c, 0, 0, 0, 1; break;
    case model::AxisKind::General: R = Eigen::AngleAxisd(angle, axis).toRotationMatrix(); break;
  }
  return R;
}

}  // namespace

WholeBodyIk::WholeBodyIk(const model::Model& model)
    : model_(model), legs_{LegInverseKinematics(model, "RLEG_JOINT0"), LegInverseKinematics(model, "LLEG_JOINT0")} {
  for (int leg = 0; leg < 2; ++leg) {
    for (int i = 0; i < 6; ++i) {
      const model::Body& body = model.bodies[legs_[leg].bodies()[i]];
      legBodies_[leg][i] = {body.mass, body.com, body.jointTranslation, body.axis, body.axisKind};
    }
  }
  setPosture(Eigen::VectorXd::Zero(model.nq));
}

void WholeBodyIk::setPosture(const Eigen::VectorXd& q) {
  model_.checkStateSize(q.size(), "posture");
  posture_ = q;
  // The upper body's mass and CoM in the waist frame: the whole robot at the origin, minus the legs.
  Eigen::VectorXd atOrigin = q;
  atOrigin.head<6>().setZero();
  model::Data data(model_);
  model::forwardKinematics(model_, data, atOrigin);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double mass = 0;
  for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
    bool inLeg = false;
    for (const LegInverseKinematics& leg : legs_) {
      for (int i = 0; i < 6; ++i) inLeg = inLeg || leg.bodies()[i] == static_cast<int>(b);
    }
    if (inLeg) continue;
    mass += model_.bodies[b].mass;
    moment += model_.bodies[b].mass * (data.bodyPlacements[b] * model_.bodies[b].com);
  }
  upperMass_ = mass;
  upperCom_ = mass > 0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();
  jacobianKnown_ = false;
}

Eigen::Vector3d WholeBodyIk::legMoment(int leg, const Eigen::Isometry3d& waist, const Eigen::VectorXd& q) const {
  Eigen::Matrix3d R = waist.linear();
  Eigen::Vector3d p = waist.translation();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  const int first = legs_[leg].firstStateIndex();
  for (int i = 0; i < 6; ++i) {
    const LegBody& body = legBodies_[leg][i];
    p += R * body.translation;
    R = R * elementaryRotation(body.axisKind, body.axis, q[first + i]);
    moment += body.mass * (p + R * body.com);
  }
  return moment;
}

Eigen::Vector3d WholeBodyIk::centerOfMass(const Eigen::Isometry3d& waist, const Eigen::VectorXd& q) const {
  const Eigen::Vector3d moment = upperMass_ * (waist * upperCom_) + legMoment(0, waist, q) + legMoment(1, waist, q);
  return moment / model_.totalMass;
}

WholeBodyIk::Result WholeBodyIk::solve(const Eigen::Vector3d& com, double waistYaw, const Eigen::Isometry3d& rightAnkle,
                                       const Eigen::Isometry3d& leftAnkle, Eigen::VectorXd& q) {
  model_.checkStateSize(q.size(), "q");
  const int firstRight = legs_[0].firstStateIndex(), firstLeft = legs_[1].firstStateIndex();
  const Eigen::Vector3d guess = q.head<3>();
  q = posture_;
  q.head<3>() = guess;
  q.segment<3>(3) << 0, 0, waistYaw;
  Eigen::Isometry3d waist = Eigen::Isometry3d::Identity();
  waist.linear() = Eigen::AngleAxisd(waistYaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  LegInverseKinematics::Angles angles;

  Result result;
  auto residual = [&](const Eigen::Vector3d& position) {
    waist.translation() = position;
    result.reachable = legs_[0].solve(waist, rightAnkle, angles);
    q.segment<6>(firstRight) = angles;
    result.reachable = legs_[1].solve(waist, leftAnkle, angles) && result.reachable;
    q.segment<6>(firstLeft) = angles;
    return Eigen::Vector3d(centerOfMass(waist, q) - com);
  };

  Eigen::Vector3d position = guess;
  Eigen::Vector3d error = residual(position);
  if (!jacobianKnown_) {
    const double h = 1e-6;
    for (int c = 0; c < 3; ++c) {
      jacobian_.col(c) = (residual(position + h * Eigen::Vector3d::Unit(c)) - error) / h;
    }
    jacobianKnown_ = true;
    error = residual(position);
  }
  while (error.norm() > tolerance && result.iterations < maxIterations) {
    const Eigen::Vector3d stepTaken = -jacobian_.partialPivLu().solve(error);
    position += stepTaken;
    const Eigen::Vector3d next = residual(position);
    // Broyden: keeps the Jacobian estimate current as the legs bend.
    if (stepTaken.norm() > 1e-7) {
      jacobian_ += (next - error - jacobian_ * stepTaken) * stepTaken.transpose() / stepTaken.squaredNorm();
    }
    error = next;
    ++result.iterations;
  }
  q.head<3>() = position;
  result.comError = error.norm();
  return result;
}

}  // namespace sot::pattern_generator
