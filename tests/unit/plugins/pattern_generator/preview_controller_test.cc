#include <sot/pattern_generator/preview_controller.hh>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sot::pattern_generator {
namespace {

PreviewController::Parameters walkingParameters() {
  PreviewController::Parameters p;
  p.samplingPeriod = 0.005;
  p.comHeight = 0.8085;
  p.previewSteps = 320;
  return p;
}

TEST(PreviewController, RiccatiSolutionSatisfiesTheEquation) {
  const PreviewController controller(walkingParameters());
  const Eigen::Matrix4d A = controller.augmentedTransition();
  const Eigen::Vector4d b = controller.augmentedInput();
  const Eigen::Matrix4d& P = controller.riccati();
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = 1;
  const double R = 1e-6;
  const Eigen::Matrix4d residual =
      A.transpose() * P * A - A.transpose() * P * b * b.transpose() * P * A / (R + b.dot(P * b)) + Q - P;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9 * P.cwiseAbs().maxCoeff());
  EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-9 * P.cwiseAbs().maxCoeff());
  // docs/walking.md: plain iteration converged in about 1300 iterations.
  EXPECT_GT(controller.riccatiIterations(), 800);
  EXPECT_LT(controller.riccatiIterations(), 2000);
}

TEST(PreviewController, PreviewGainsDecayOverTheHorizon) {
  const PreviewController controller(walkingParameters());
  const std::vector<double>& g = controller.previewGains();
  ASSERT_EQ(g.size(), 320u);
  double peak = 0;
  for (double x : g) peak = std::max(peak, std::abs(x));
  // The notes: the last preview gain is below 1% of the peak (the tail folded into it aside).
  EXPECT_LT(std::abs(g[g.size() - 2]) / peak, 0.01);
  EXPECT_DOUBLE_EQ(g.front(), -controller.integralGain());
}

TEST(PreviewController, StandingStillAnywhereStaysStill) {
  const PreviewController controller(walkingParameters());
  for (double x0 : {0.0, 1.0, -25.0}) {
    PreviewController::AxisState state;
    state.x << x0, 0, 0;
    for (int k = 0; k < 400; ++k) controller.step(state, [x0](int) { return x0; });
    EXPECT_NEAR(state.x(0), x0, 1e-9);
    EXPECT_NEAR(state.x(1), 0, 1e-9);
  }
}

// The cart-table ZMP of the CoM trajectory, from its positions alone (p = x − z_c/g·ẍ, ẍ by
// central differences), follows a stepping reference once the CoM has settled.
TEST(PreviewController, CartTableZmpTracksTheReference) {
  const PreviewController::Parameters p = walkingParameters();
  const PreviewController controller(p);
  const int samples = 1600;
  auto reference = [](int k) { return k < 400 ? 0.0 : k < 800 ? 0.1 : k < 1200 ? -0.1 : 0.0; };
  PreviewController::AxisState state;
  std::vector<double> x;
  for (int k = 0; k < samples; ++k) {
    x.push_back(state.x(0));
    EXPECT_NEAR(controller.zmp(state), state.x(0) - p.comHeight / p.gravity * state.x(2), 1e-15);
    controller.step(state, [&](int j) { return reference(k + j); });
  }
  const double T = p.samplingPeriod;
  for (int k : {390, 790, 1190, 1590}) {
    const double acceleration = (x[k + 1] - 2 * x[k] + x[k - 1]) / (T * T);
    const double zmp = x[k] - p.comHeight / p.gravity * acceleration;
    EXPECT_NEAR(zmp, reference(k), 2e-3) << "sample " << k;
  }
  // The CoM moves ahead of the reference (preview), but stays between its extremes.
  EXPECT_GT(x[399], 0.0);
  for (double v : x) EXPECT_LT(std::abs(v), 0.105);
}

TEST(PreviewController, RefusesNonsense) {
  PreviewController::Parameters p = walkingParameters();
  p.comHeight = 0;
  EXPECT_THROW(PreviewController{p}, std::invalid_argument);
  p = walkingParameters();
  p.previewSteps = 0;
  EXPECT_THROW(PreviewController{p}, std::invalid_argument);
}

}  // namespace
}  // namespace sot::pattern_generator
