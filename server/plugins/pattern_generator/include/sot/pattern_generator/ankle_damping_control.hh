// Per-foot ankle damping (compliance) control on the ankle force sensors. For each foot, the
// measured moment about the sole point under the ankle, low-passed, is driven to its target —
// zero, or for the support foot in single support the moment that puts the centre of pressure
// at the ZMP target — by turning the foot about the ankle:
//   dθ/dt = k·deadBand(τ_meas − τ_des)/(m·g·lever) − θ/T_leak,
// the dead band being a distance on the centre of pressure (× the foot's vertical force).
#pragma once

#include <Eigen/Core>

namespace sot::pattern_generator {

class AnkleDampingControl {
 public:
  struct Parameters {
    double gain = 0.4;         // k, 1/s
    double deadBand = 0.03;    // on the centre of pressure, m
    double leakTime = 0.1;     // T_leak, s
    double filterTime = 0.03;  // low-pass of the measured wrench, s (the simulated CoP rings at ~23 Hz)
    double weight = 549.72;    // m·g, N
    double leverArm = 0.1;     // m
    double maxAngle = 0.2;     // |θ| bound, rad
  };
  // Wrench exerted by the ground on the foot at the sole point under the ankle, in the foot
  // frame (fx fy fz τx τy τz); `copTarget` is the wanted centre of pressure in that frame (x, y).
  struct FootMeasure {
    Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Vector2d copTarget = Eigen::Vector2d::Zero();
    bool aimAtTarget = false;  // false: the moment is driven to zero
  };

  AnkleDampingControl() = default;
  explicit AnkleDampingControl(const Parameters& parameters) : parameters_(parameters) {}

  // Advances both feet (0 right, 1 left) by dt seconds.
  void update(double dt, const FootMeasure& right, const FootMeasure& left);
  // Foot rotation about its own x (roll) and y (pitch) axes, to add to the ankle roll and pitch joints.
  const Eigen::Vector2d& rotation(int foot) const { return feet_[foot].angle; }
  void reset();

  Parameters& parameters() { return parameters_; }
  const Parameters& parameters() const { return parameters_; }

 private:
  struct FootState {
    Eigen::Vector3d filtered = Eigen::Vector3d::Zero();  // fz, τx, τy
    Eigen::Vector2d angle = Eigen::Vector2d::Zero();     // roll, pitch
    bool started = false;
  };
  void updateFoot(double dt, const FootMeasure& measure, FootState& foot) const;

  Parameters parameters_;
  FootState feet_[2];
};

}  // namespace sot::pattern_generator
