#include <sot/pattern_generator/leg_inverse_kinematics.hh>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sot::pattern_generator {
namespace {

const model::AxisKind kAxes[6] = {model::AxisKind::Z, model::AxisKind::X, model::AxisKind::Y,
                                  model::AxisKind::Y, model::AxisKind::Y, model::AxisKind::X};

}  // namespace

LegInverseKinematics::LegInverseKinematics(const model::Model& model, const std::string& hipYawJoint) {
  const int rank = model.jointIndex(hipYawJoint);
  firstStateIndex_ = model.stateIndexOfJoint(rank);
  for (int i = 0; i < 6; ++i) {
    bodies_[i] = model.bodyOfJoint(rank + i);
    const model::Body& body = model.bodies[bodies_[i]];
    const std::string where = model.source + ": leg joint " + model.jointNames[rank + i - 1];
    if (i > 0 && body.parent != bodies_[i - 1])
      throw std::runtime_error(where + " is not the child of the previous one");
    if (i == 0 && body.parent != 0) throw std::runtime_error(where + " is not on the waist");
    if (!body.jointRotationIsIdentity || body.axisKind != kAxes[i] || body.axis.sum() < 0) {
      throw std::runtime_error(where + ": expected a hip yaw-roll-pitch, knee pitch, ankle pitch-roll leg");
    }
    const Eigen::Vector3d& t = body.jointTranslation;
    const bool fits = i == 0 || (i == 3 ? t.x() == 0 && t.z() < 0 : i == 4 ? t.x() == 0 && t.z() < 0 : t.isZero());
    if (!fits)
      throw std::runtime_error(where + ": offset " + std::to_string(t.x()) + " " + std::to_string(t.y()) + " " +
                               std::to_string(t.z()) + " does not fit the closed-form leg");
  }
  hipOffset_ = model.bodies[bodies_[0]].jointTranslation;
  thigh_ = -model.bodies[bodies_[3]].jointTranslation.z();
  shank_ = -model.bodies[bodies_[4]].jointTranslation.z();
  lateral_ = model.bodies[bodies_[3]].jointTranslation.y() + model.bodies[bodies_[4]].jointTranslation.y();
}

bool LegInverseKinematics::solve(const Eigen::Isometry3d& waist, const Eigen::Isometry3d& ankle, Angles& q) const {
  const Eigen::Matrix3d& Ra = ankle.linear();
  const Eigen::Vector3d hip = waist * hipOffset_;
  // Hip seen from the ankle, in the ankle frame: −Rx(q5)ᵀ·(u_x, d, u_z) with u in the sagittal plane.
  const Eigen::Vector3d r = Ra.transpose() * (hip - ankle.translation());
  const double a = thigh_, b = shank_, d = lateral_;
  const double planar2 = r.squaredNorm() - d * d;
  const double cosKnee = (planar2 - a * a - b * b) / (2 * a * b);
  const bool reachable = cosKnee >= -1 && cosKnee <= 1 && planar2 >= 0;
  q(3) = std::acos(std::clamp(cosKnee, -1.0, 1.0));

  // Ankle roll: (Rx(q5)·r)_y = r_y·cos q5 − r_z·sin q5 = −d, with the hip above the ankle.
  const double rho = std::hypot(r.y(), r.z());
  const double phi = std::atan2(r.z(), r.y());
  q(5) = std::acos(std::clamp(-d / rho, -1.0, 1.0)) - phi;
  q(5) = std::remainder(q(5), 2 * M_PI);
  const double c5 = std::cos(q(5)), s5 = std::sin(q(5));
  const double wx = r.x(), wz = r.y() * s5 + r.z() * c5;  // Rx(q5)·r = (wx, −d, wz)

  // Ankle pitch: (−u_z, u_x) = (wz, −wx) is (A, B) = (a·cos q3 + b, a·sin q3) turned by q4.
  const double A = a * std::cos(q(3)) + b, B = a * std::sin(q(3));
  q(4) = std::atan2(-wx, wz) - std::atan2(B, A);

  // Hip: Rz(q0)·Rx(q1)·Ry(q2) = Rwᵀ·Ra·Rx(−q5)·Ry(−q3−q4).
  const Eigen::Matrix3d M = waist.linear().transpose() * Ra * Eigen::AngleAxisd(-q(5), Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(-q(3) - q(4), Eigen::Vector3d::UnitY());
  q(0) = std::atan2(-M(0, 1), M(1, 1));
  q(1) = std::asin(std::clamp(M(2, 1), -1.0, 1.0));
  q(2) = std::atan2(-M(2, 0), M(2, 2));
  return reachable;
}

}  // namespace sot::pattern_generator
