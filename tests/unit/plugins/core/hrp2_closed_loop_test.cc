// Closed-loop kinematics on HRP-2 (no physics): the stack of hrp2_stack.hh integrated with
// q += q̇·dt for 3 s. The feet must stay put, the CoM and wrist errors must decay as
// e(t) = e(0)·(1 − λ·dt)^k (explicit Euler of ė = −λe), and no joint may leave its limits.
#include "hrp2_stack.hh"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sot::core::test {
namespace {

double translationDrift(const graph::Homogeneous& a, const graph::Homogeneous& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

TEST(Hrp2ClosedLoop, FeetStayCoMAndWristConvergeAtTheirGainsWithinJointLimits) {
  graph::Engine engine;
  const graph::Vector q0 = halfSitting();
  Hrp2StackGains gains;
  Hrp2Stack stack(engine, q0, gains);
  const double dt = engine.dt();
  const int steps = static_cast<int>(std::lround(3.0 / dt));
  const model::Model& robot = hrp2();

  graph::Vector q = q0;
  stack.setState(q);
  const graph::Vector comError0 = stack.com.error(0);
  const graph::Vector wristError0 = stack.wrist.error(0);
  ASSERT_NEAR(comError0.norm(), 0.03, 1e-12);
  ASSERT_NEAR(wristError0.norm(), 0.2, 1e-12);

  double feetDrift = 0;
  double feetRotationDrift = 0;
  double worstComRatio = 0;
  double worstWristRatio = 0;
  for (int k = 1; k <= steps; ++k) {
    const graph::Vector& qdot = stack.sot.control(k);
    ASSERT_EQ(stack.sot.failure(), "") << "tick " << k;
    ASSERT_EQ(qdot.size(), 36);
    q += qdot * dt;
    stack.setState(q);
    for (int i = 6; i < 36; ++i) {
      ASSERT_GE(q[i], robot.lowerPositionLimits[i]) << robot.jointNames[i - 6] << " at tick " << k;
      ASSERT_LE(q[i], robot.upperPositionLimits[i]) << robot.jointNames[i - 6] << " at tick " << k;
    }
    feetDrift = std::max({feetDrift, translationDrift(stack.kin.pose(Hrp2Stack::kRightAnkle), stack.rleg0),
                          translationDrift(stack.kin.pose(Hrp2Stack::kLeftAnkle), stack.lleg0)});
    feetRotationDrift = std::max(feetRotationDrift, stack.taskFeet.error(k).norm());
    // Relative gap to the Euler-integrated exponential, as a fraction of the initial error.
    const graph::Vector comError = stack.com.error(k);
    const graph::Vector wristError = stack.wrist.error(k);
    const graph::Vector comExpected = comError0 * std::pow(1 - gains.com * dt, k);
    const graph::Vector wristExpected = wristError0 * std::pow(1 - gains.wrist * dt, k);
    worstComRatio = std::max(worstComRatio, (comError - comExpected).norm() / comError0.norm());
    worstWristRatio = std::max(worstWristRatio, (wristError - wristExpected).norm() / wristError0.norm());
  }
  std::printf("feet drift %.3g m (feet task |e| max %.3g), CoM off its exponential by %.3g of e(0), wrist by %.3g\n",
              feetDrift, feetRotationDrift, worstComRatio, worstWristRatio);
  EXPECT_LT(feetDrift, 1e-6);
  EXPECT_LT(worstComRatio, 0.01);
  EXPECT_LT(worstWristRatio, 0.01);
  // After 3 s at λ = 2 the errors are down to e^-6 of their start (0.25 %).
  EXPECT_LT(stack.com.error(steps).norm(), 0.004 * comError0.norm());
  EXPECT_LT(stack.wrist.error(steps).norm(), 0.004 * wristError0.norm());
}

}  // namespace
}  // namespace sot::core::test
