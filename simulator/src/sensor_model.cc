#include "sensor_model.hh"

#include <numbers>

namespace sot::simulator {

SensorModel::SensorModel(const SceneSensorModel& model, double physicsStep) : model_(model), random_(model.seed) {
  if (model.forceFilterHz > 0) {
    // The exact discretisation of dy/dt = (x - y)/τ over a step, τ = 1/(2π fc).
    smoothing_ = 1 - std::exp(-2 * std::numbers::pi * model.forceFilterHz * physicsStep);
  }
}

void SensorModel::filterStep(const std::array<std::array<double, 6>, 4>& wrenches) {
  for (std::size_t s = 0; s < wrenches.size(); ++s) {
    for (int k = 0; k < 6; ++k) {
      const double noise = k < 3 ? model_.forceNoise : model_.torqueNoise;
      const double reading = wrenches[s][k] + (noise > 0 ? noise * normal_(random_) : 0.0);
      filtered_[s][k] = filterStarted_ ? filtered_[s][k] + smoothing_ * (reading - filtered_[s][k]) : reading;
    }
  }
  filterStarted_ = true;
}

void SensorModel::finish(SensorState& sensors) {
  if (readsEveryStep() && filterStarted_) sensors.forceSensors = filtered_;
  for (std::size_t s = 0; s < sensors.forceSensors.size(); ++s) {
    for (int k = 0; k < 6; ++k) sensors.forceSensors[s][k] += model_.forceBias[s][k];
  }
  const auto add = [this](std::array<double, 3>& values, double sigma) {
    if (sigma <= 0) return;
    for (double& value : values) value += sigma * normal_(random_);
  };
  add(sensors.rateGyro, model_.gyroNoise);
  add(sensors.accelerometer, model_.accelerometerNoise);
  add(sensors.attitude, model_.attitudeNoise);
}

}  // namespace sot::simulator
