#include <sot/force/admittance.hh>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>

namespace sot::force {

Eigen::Vector3d deadband(const Eigen::Vector3d& x, double band) {
  const double norm = x.norm();
  if (norm <= band) return Eigen::Vector3d::Zero();
  return x * ((norm - band) / norm);
}

Vector6 contactWrench(const Vector6& sensorWrench, const Eigen::Matrix3d& contactRotation,
                      const Eigen::Matrix3d& sensorRotation, const Eigen::Vector3d& sensorOffset) {
  const Eigen::Matrix3d toWorld = contactRotation * sensorRotation;
  Vector6 wrench;
  wrench.head<3>() = toWorld * sensorWrench.head<3>();
  wrench.tail<3>() = toWorld * sensorWrench.tail<3>() + (contactRotation * sensorOffset).cross(wrench.head<3>());
  return wrench;
}

Vector6 admittanceStep(const Matrix6& inverseApparentInertia, const Matrix6& damping, const Vector6& wrench,
                       const Vector6& velocity, double dt) {
  const Matrix6 system = Matrix6::Identity() + dt * inverseApparentInertia * damping;
  const Vector6 rhs = velocity + dt * inverseApparentInertia * wrench;
  return system.partialPivLu().solve(rhs);
}

bool saturate(Vector6& twist, double maxLinear, double maxAngular) {
  auto clamp = [](auto part, double limit) {
    const double norm = part.norm();
    if (norm <= limit) return false;
    part *= limit / norm;
    return true;
  };
  const bool linear = clamp(twist.head<3>(), maxLinear);
  const bool angular = clamp(twist.tail<3>(), maxAngular);
  return linear || angular;
}

double eigenvalueRatio(const Matrix6& symmetric) {
  const Eigen::SelfAdjointEigenSolver<Matrix6> eigen(symmetric, Eigen::EigenvaluesOnly);
  const Vector6& values = eigen.eigenvalues();  // ascending
  if (eigen.info() != Eigen::Success || !(values[5] > 0) || values[0] < 0) return 0;
  return values[0] / values[5];
}

double eigenvalueRatioLowerBound(const Matrix6& symmetric) {
  const Eigen::LLT<Matrix6> factor(symmetric);
  if (factor.info() != Eigen::Success) return 0;
  // tr M⁻¹ = ‖L⁻¹‖²_F with M = L Lᵀ.
  Matrix6 inverseFactor = Matrix6::Identity();
  factor.matrixL().solveInPlace(inverseFactor);
  const double bound = 1 / (symmetric.trace() * inverseFactor.squaredNorm());
  return std::isfinite(bound) && bound > 0 ? bound : 0;
}

bool eigenvalueRatioUnder(const Matrix6& symmetric, double limit, double& ratio) {
  ratio = eigenvalueRatioLowerBound(symmetric);
  if (ratio >= limit) return false;
  ratio = eigenvalueRatio(symmetric);
  return ratio < limit;
}

namespace {

// The offset's unknowns are scaled so that the minimum-norm solution explains a torque by the
// lever first: with one sample, o is then only the torque along the weight (to 1e-6 relative).
constexpr double kOffsetScale = 1e-2;

Eigen::Matrix3d cross(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

void SensorBias::addSample(const Vector6& wrench, const Eigen::Matrix3d& sensorRotation) {
  ++samples_;
  forceSum_ += sensorRotation * wrench.head<3>();
  worldForce_ = forceSum_ / samples_;
  // τ = c × f + o = [−[f]×  s·I] (c, o/s)
  Eigen::Matrix<double, 3, 6> rows;
  rows << -cross(wrench.head<3>()), kOffsetScale * Eigen::Matrix3d::Identity();
  normal_.noalias() += rows.transpose() * rows;
  rhs_.noalias() += rows.transpose() * wrench.tail<3>();
  // Minimum-norm least squares: the directions of the normal matrix with no information are left out.
  const Eigen::SelfAdjointEigenSolver<Matrix6> eigen(normal_);
  const Vector6& values = eigen.eigenvalues();
  const double threshold = 1e-10 * values.cwiseAbs().maxCoeff();
  Vector6 inverse = Vector6::Zero();
  for (int i = 0; i < 6; ++i) {
    if (values[i] > threshold) inverse[i] = 1 / values[i];
  }
  const Vector6 solution = eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose() * rhs_;
  lever_ = solution.head<3>();
  torqueOffset_ = kOffsetScale * solution.tail<3>();
}

void SensorBias::clear() { *this = SensorBias(); }

Vector6 SensorBias::at(const Eigen::Matrix3d& sensorRotation) const {
  Vector6 bias;
  bias.head<3>() = sensorRotation.transpose() * worldForce_;
  bias.tail<3>() = lever_.cross(bias.head<3>()) + torqueOffset_;
  return bias;
}

}  // namespace sot::force
