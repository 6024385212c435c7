// The math of the admittance tasks (paper §IV-C), free of graph types so that it can be tested
// and reused on its own. Wrenches are [f; τ], twists [v; ω], 6-vectors.
#pragma once

#include <Eigen/Core>

namespace sot::force {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// A soft dead band: x shortened by `band` along its own direction, zero when |x| <= band, so
// that the output is continuous in x (no jump when a force crosses the band).
Eigen::Vector3d deadband(const Eigen::Vector3d& x, double band);

// A wrench measured about the sensor origin, in sensor axes, as the wrench about the contact
// point r in world axes. `contactRotation` is r's world orientation; `sensorRotation` and
// `sensorOffset` place the sensor frame in r's frame.
//   f_r = R_r R_rs f_s,   τ_r = R_r R_rs τ_s + (R_r p_rs) × f_r
Vector6 contactWrench(const Vector6& sensorWrench, const Eigen::Matrix3d& contactRotation,
                      const Eigen::Matrix3d& sensorRotation, const Eigen::Vector3d& sensorOffset);

// One tick of eq. 11 with M = Λ (the apparent inertia, Λ⁻¹ = J A⁻¹ Jᵀ):
//   Λ r̈ + B ṙ = f   →   (I + dt·Λ⁻¹B) ṙ(k+1) = ṙ(k) + dt·Λ⁻¹f
// i.e. explicit in f, implicit in the damping. The implicit damping keeps the step stable for
// any dt when B is positive definite: the hand's rotational apparent inertia is so small
// (Λ⁻¹ of several hundred) that an explicit step would diverge at 5 ms for a usual B. It needs
// Λ⁻¹ only, and its fixed point is B ṙ = f, the steady state of eq. 11.
Vector6 admittanceStep(const Matrix6& inverseApparentInertia, const Matrix6& damping, const Vector6& wrench,
                       const Vector6& velocity, double dt);

// Scales the linear and the angular parts of a twist down to the given norms; true when it did.
bool saturate(Vector6& twist, double maxLinear, double maxAngular);

// λ_min / λ_max of a symmetric positive semi-definite matrix (0 when it is zero or indefinite).
double eigenvalueRatio(const Matrix6& symmetric);
// A lower bound of that ratio, by a Cholesky factor instead of an eigen-decomposition:
// 1 / (tr M · tr M⁻¹), since λ_max ≤ tr M and 1 / λ_min ≤ tr M⁻¹; at least the ratio / 36.
// 0 when M is not positive definite (or holds a NaN).
double eigenvalueRatioLowerBound(const Matrix6& symmetric);
// Whether λ_min / λ_max of M is under `limit`, by the bound first: the eigenvalues are computed
// only when the bound is under the limit too. `ratio` receives the exact ratio when they are,
// the bound (at least `limit`) when they are not.
bool eigenvalueRatioUnder(const Matrix6& symmetric, double limit, double& ratio);

// What a wrist sensor reads from the hand alone: the hand's weight W, a force fixed in the world
// applied at a point c fixed in the sensor frame, plus the sensor's own constant torque offset o:
//   bias(R) = [Rᵀ W; c × Rᵀ W + o],  R the sensor's world orientation.
// Each sample is a reading taken with nothing touching the hand. W is their mean in the world;
// (c, o) solve τ_i = c × f_i + o in the least-squares sense, with the minimum norm where the
// samples leave them undetermined. One sample cannot tell the part of c along the weight, nor o
// from c × f: the torque is put on the lever as far as it can be, and the bias is exact at that
// orientation, and for the force at any. Each sample is matched exactly; samples at three
// orientations (with weight directions not on one line in the sensor frame) determine c and o,
// and the bias is then exact at every orientation.
class SensorBias {
 public:
  void addSample(const Vector6& wrench, const Eigen::Matrix3d& sensorRotation);
  void clear();
  int sampleCount() const { return samples_; }
  bool calibrated() const { return samples_ > 0; }
  // The bias, in sensor axes, with the sensor at world orientation `sensorRotation`.
  Vector6 at(const Eigen::Matrix3d& sensorRotation) const;

  const Eigen::Vector3d& worldForce() const { return worldForce_; }
  const Eigen::Vector3d& lever() const { return lever_; }
  const Eigen::Vector3d& torqueOffset() const { return torqueOffset_; }

 private:
  int samples_ = 0;
  Eigen::Vector3d forceSum_ = Eigen::Vector3d::Zero();
  Matrix6 normal_ = Matrix6::Zero();  // of the least squares in (c, o / kOffsetScale)
  Vector6 rhs_ = Vector6::Zero();
  Eigen::Vector3d worldForce_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lever_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torqueOffset_ = Eigen::Vector3d::Zero();
};

}  // namespace sot::force
