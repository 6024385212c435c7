#pragma once
// The scene's sensor model (SceneSensorModel): noise and a first-order low-pass on the
// force/torque sensors read every physics step, a constant bias on them, noise on the IMU. The
// noise comes from one seeded generator, so that a scene's runs repeat bit for bit.

#include <array>
#include <random>

#include <sot/simulator/controller.hh>
#include <sot/simulator/scene.hh>

namespace sot::simulator {

class SensorModel {
 public:
  SensorModel(const SceneSensorModel& model, double physicsStep);

  // Whether the force sensors must be read at every physics step (noise or filter).
  bool readsEveryStep() const { return model_.forceModelled(); }
  // After a physics step: the wrenches it read, into the filter.
  void filterStep(const std::array<std::array<double, 6>, 4>& wrenches);
  // At the end of a control period: the filtered wrenches (when read every step), the bias and
  // the IMU noise, into `sensors`.
  void finish(SensorState& sensors);

 private:
  SceneSensorModel model_;
  double smoothing_ = 1;  // of the low-pass per step: y += smoothing (x - y)
  bool filterStarted_ = false;
  std::array<std::array<double, 6>, 4> filtered_{};
  std::mt19937_64 random_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace sot::simulator
