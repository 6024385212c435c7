// Kajita's preview control of the cart-table model (one horizontal axis): the CoM jerk that
// makes the table's ZMP p = x − (z_c/g)·ẍ track a reference known `previewSteps` samples ahead.
// Integrator-augmented (Katayama) form, gains from the discrete Riccati equation.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace sot::pattern_generator {

class PreviewController {
 public:
  struct Parameters {
    double samplingPeriod = 0.005;
    double comHeight = 0.8085;  // above the ground
    int previewSteps = 320;
    double trackingWeight = 1.0;  // Q, on the ZMP error
    double inputWeight = 1e-6;    // R, on the jerk increment
    double gravity = 9.81;
  };
  // CoM position, velocity and acceleration along the axis, and the running sum of ZMP errors.
  struct AxisState {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double errorSum = 0;
  };

  // Throws std::invalid_argument on a non-positive period, height or horizon.
  explicit PreviewController(const Parameters& parameters);

  // ZMP of the cart-table for the state.
  double zmp(const AxisState& state) const { return output_.dot(state.x); }
  // One sample: `reference(j)` is the ZMP reference j samples from now, j = 0..previewSteps.
  template <class Reference> void step(AxisState& state, const Reference& reference) const {
    state.errorSum += zmp(state) - reference(0);
    double jerk = -integralGain_ * state.errorSum - stateGain_.dot(state.x);
    for (int j = 1; j <= parameters_.previewSteps; ++j) jerk -= previewGains_[j - 1] * reference(j);
    state.x = transition_ * state.x + input_ * jerk;
  }

  const Parameters& parameters() const { return parameters_; }
  double integralGain() const { return integralGain_; }
  const Eigen::RowVector3d& stateGain() const { return stateGain_; }
  const std::vector<double>& previewGains() const { return previewGains_; }
  // The Riccati solution of the augmented system (4 × 4) and the iterations it took.
  const Eigen::Matrix4d& riccati() const { return riccati_; }
  int riccatiIterations() const { return riccatiIterations_; }
  // Augmented system matrices, for checking the Riccati solution.
  Eigen::Matrix4d augmentedTransition() const;
  Eigen::Vector4d augmentedInput() const;

 private:
  Parameters parameters_;
  Eigen::Matrix3d transition_;
  Eigen::Vector3d input_;
  Eigen::RowVector3d output_;
  Eigen::Matrix4d riccati_;
  int riccatiIterations_ = 0;
  double integralGain_ = 0;
  Eigen::RowVector3d stateGain_;
  std::vector<double> previewGains_;
};

}  // namespace sot::pattern_generator
