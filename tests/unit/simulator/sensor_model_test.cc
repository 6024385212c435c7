// The sensor model of a scene (SceneSensorModel) on HRP-2 standing: the same physics with and
// without it (no controller, so the readings do not feed back), the difference against the
// noise's and the filter's own statistics.
#include <sot/simulator/simulation.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <vector>

namespace sot::simulator {
namespace {

Scene standing() { return loadScene(std::string(std::getenv("SOT_SOURCE_DIR")) + "/simulator/scenes/default.scene"); }

struct Series {
  std::vector<SensorState> samples;
};

Series run(const Scene& scene, double seconds) {
  Simulation sim(scene);
  Series series;
  while (sim.time() < seconds - 1e-9) {
    sim.stepControlPeriod();
    series.samples.push_back(sim.sensors());
  }
  return series;
}

double standardDeviation(const std::vector<double>& values) {
  double mean = 0, squares = 0;
  for (const double v : values) mean += v / static_cast<double>(values.size());
  for (const double v : values) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

TEST(SensorModelTest, OffByDefaultTheReadingsAreThePhysics) {
  const SceneSensorModel model = standing().sensorModel;
  EXPECT_FALSE(model.forceModelled());
  EXPECT_EQ(model.gyroNoise + model.accelerometerNoise + model.attitudeNoise, 0.0);
}

// White noise of σ per 1 kHz reading, unfiltered: each 5 ms sample carries one reading's noise.
TEST(SensorModelTest, ForceNoiseHasTheScenesStandardDeviation) {
  Scene noisy = standing();
  noisy.sensorModel.forceNoise = 1.0;
  noisy.sensorModel.torqueNoise = 0.05;
  const Series clean = run(standing(), 10.0), measured = run(noisy, 10.0);
  std::vector<double> fz, ty;
  for (std::size_t k = 0; k < clean.samples.size(); ++k) {
    fz.push_back(measured.samples[k].forceSensors[0][2] - clean.samples[k].forceSensors[0][2]);
    ty.push_back(measured.samples[k].forceSensors[2][4] - clean.samples[k].forceSensors[2][4]);
  }
  EXPECT_NEAR(standardDeviation(fz), 1.0, 0.05);
  EXPECT_NEAR(standardDeviation(ty), 0.05, 0.0025);
}

// Through the first-order low-pass y += α (x - y), α = 1 - exp(-2π fc h), white noise of σ
// comes out with σ √(α / (2 - α)).
TEST(SensorModelTest, TheLowPassFiltersTheNoiseAsItsEquationSays) {
  Scene noisy = standing();
  noisy.sensorModel.forceNoise = 1.0;
  noisy.sensorModel.forceFilterHz = 50;
  const Series clean = run(standing(), 10.0), measured = run(noisy, 10.0);
  std::vector<double> fx;
  for (std::size_t k = 0; k < clean.samples.size(); ++k) {
    fx.push_back(measured.samples[k].forceSensors[1][0] - clean.samples[k].forceSensors[1][0]);
  }
  const double alpha = 1 - std::exp(-2 * std::numbers::pi * 50 * Simulation::kPhysicsStep);
  EXPECT_NEAR(standardDeviation(fx), std::sqrt(alpha / (2 - alpha)), 0.03);
}

// A 20 N pull on the right wrist from t = 1 s: the filtered sensor follows 1 - exp(-t/τ).
TEST(SensorModelTest, TheLowPassDelaysAStepByItsTimeConstant) {
  Scene pulled = standing();
  SceneWrench pull;
  pull.frame = "RARM_FORCE_SENSOR";
  pull.start = 1.0;
  pull.duration = 1.0;
  pull.force = Eigen::Vector3d(0, 0, -20);
  pulled.wrenches.push_back(pull);
  Scene filtered = pulled;
  filtered.sensorModel.forceFilterHz = 20;
  const Series raw = run(pulled, 1.2), slow = run(filtered, 1.2);
  const double tau = 1 / (2 * std::numbers::pi * 20);
  const std::size_t before = static_cast<std::size_t>(1.0 / Simulation::kControlPeriod + 0.5) - 1;
  const double rest = raw.samples[before].forceSensors[2][2];
  const double settled = raw.samples.back().forceSensors[2][2];
  ASSERT_GT(std::abs(settled - rest), 15.0);
  for (const std::size_t k : {before + 2, before + 4, before + 8}) {
    const double t = raw.samples[k].time - 1.0;
    const double share = (slow.samples[k].forceSensors[2][2] - rest) / (settled - rest);
    EXPECT_NEAR(share, 1 - std::exp(-t / tau), 0.05) << "at " << t << " s after the pull";
  }
}

TEST(SensorModelTest, BiasAndImuNoiseAreAddedAndRunsRepeat) {
  Scene modelled = standing();
  modelled.sensorModel.forceBias[3] = {1, 2, 3, 0.1, 0.2, 0.3};
  modelled.sensorModel.gyroNoise = 0.01;
  modelled.sensorModel.accelerometerNoise = 0.02;
  modelled.sensorModel.attitudeNoise = 0.001;
  const Series clean = run(standing(), 5.0), first = run(modelled, 5.0), again = run(modelled, 5.0);
  Scene reseeded = modelled;
  reseeded.sensorModel.seed = 2;
  const Series other = run(reseeded, 5.0);
  std::vector<double> gyro, accelerometer, attitude;
  for (std::size_t k = 0; k < clean.samples.size(); ++k) {
    for (int a = 0; a < 6; ++a) {
      ASSERT_NEAR(first.samples[k].forceSensors[3][a] - clean.samples[k].forceSensors[3][a],
                  modelled.sensorModel.forceBias[3][a], 1e-9);
    }
    gyro.push_back(first.samples[k].rateGyro[1] - clean.samples[k].rateGyro[1]);
    accelerometer.push_back(first.samples[k].accelerometer[2] - clean.samples[k].accelerometer[2]);
    attitude.push_back(first.samples[k].attitude[0] - clean.samples[k].attitude[0]);
    ASSERT_EQ(first.samples[k].rateGyro, again.samples[k].rateGyro);
  }
  EXPECT_NEAR(standardDeviation(gyro), 0.01, 0.001);
  EXPECT_NEAR(standardDeviation(accelerometer), 0.02, 0.002);
  EXPECT_NEAR(standardDeviation(attitude), 0.001, 0.0001);
  EXPECT_NE(first.samples.back().rateGyro, other.samples.back().rateGyro);
}

}  // namespace
}  // namespace sot::simulator
