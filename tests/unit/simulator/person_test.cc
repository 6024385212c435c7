#include <sot/simulator/person.hh>

#include <gtest/gtest.h>

namespace sot::simulator {
namespace {

ScenePerson config() {
  ScenePerson person;
  person.frame = "HAND";
  person.stiffness = 100.0;
  person.damping = 10.0;
  person.start = 1.0;
  person.waypoints = {{2.0, {0.2, 0.0, 0.0}}, {4.0, {0.2, 0.4, 0.0}}};
  return person;
}

TEST(PersonSpringTest, WaitsThenGripsWithoutAJerk) {
  PersonSpring person(config());
  const Eigen::Vector3d grip(1.0, 2.0, 3.0);
  EXPECT_EQ(person.force(0.5, grip, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  EXPECT_FALSE(person.anchor().has_value());
  EXPECT_EQ(person.force(1.0, grip, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  ASSERT_TRUE(person.anchor().has_value());
  EXPECT_EQ(*person.anchor(), grip);
}

TEST(PersonSpringTest, FollowsTheWaypointsAsASpringDamper) {
  PersonSpring person(config());
  const Eigen::Vector3d grip(1.0, 2.0, 3.0);
  person.force(1.0, grip, Eigen::Vector3d::Zero());
  // Halfway to the first waypoint: anchor 0.1 m along x; F = k (anchor - p) - c v.
  const Eigen::Vector3d velocity(0.0, 0.0, 0.5);
  const Eigen::Vector3d force = person.force(2.0, grip, velocity);
  EXPECT_TRUE(force.isApprox(Eigen::Vector3d(100.0 * 0.1, 0.0, -10.0 * 0.5)));
  person.force(4.0, grip, Eigen::Vector3d::Zero());
  EXPECT_TRUE(person.anchor()->isApprox(grip + Eigen::Vector3d(0.2, 0.2, 0.0)));
  person.force(10.0, grip, Eigen::Vector3d::Zero());
  EXPECT_TRUE(person.anchor()->isApprox(grip + Eigen::Vector3d(0.2, 0.4, 0.0)));
}

TEST(PersonSpringTest, CanBeSwitchedOffAndRetargeted) {
  PersonSpring person(config());
  const Eigen::Vector3d grip = Eigen::Vector3d::Zero();
  person.force(1.5, grip, Eigen::Vector3d::Zero());
  person.setEnabled(false);
  EXPECT_EQ(person.force(2.0, grip, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  person.setEnabled(true);
  person.setTarget(Eigen::Vector3d(0.0, 0.0, 0.05));
  EXPECT_TRUE(person.force(2.0, grip, Eigen::Vector3d::Zero()).isApprox(Eigen::Vector3d(0.0, 0.0, 5.0)));
}

// Waiting at (1, 0, 1) with a 0.1 m reach, for the hand to rest there 0.5 s.
ScenePerson waitingConfig() {
  ScenePerson person = config();
  person.reach = SceneReach{.point = {1.0, 0.0, 1.0}, .radius = 0.1, .still = 0.5};
  return person;
}

TEST(PersonSpringTest, TakesHoldOnceTheHandHasRestedWithinReach) {
  PersonSpring person(waitingConfig());
  const Eigen::Vector3d far(0.5, 0.0, 1.0), near(1.05, 0.0, 1.0), still = Eigen::Vector3d::Zero();
  const Eigen::Vector3d jitter(0.004, 0.0, 0.0), moved(0.02, 0.0, 0.0);
  EXPECT_EQ(person.force(0.0, far, still), Eigen::Vector3d::Zero()) << "out of reach";
  EXPECT_EQ(person.force(1.0, near, still), Eigen::Vector3d::Zero()) << "comes to rest";
  EXPECT_EQ(person.force(1.2, near + jitter, Eigen::Vector3d(0.5, 0, 0)), Eigen::Vector3d::Zero())
      << "a few mm, and a jittery speed: still at rest";
  EXPECT_EQ(person.force(1.4, near + moved, still), Eigen::Vector3d::Zero()) << "moved 2 cm: the wait starts again";
  EXPECT_EQ(person.force(1.8, near + moved - jitter, still), Eigen::Vector3d::Zero());
  EXPECT_FALSE(person.holdStart().has_value());
  EXPECT_EQ(person.force(1.9, near + moved, still), Eigen::Vector3d::Zero()) << "grips where the hand is: no jerk";
  ASSERT_TRUE(person.holdStart().has_value());
  EXPECT_EQ(*person.holdStart(), 1.9);
  // The waypoints count from the grip: halfway to the first one (2 s) 1 s later.
  EXPECT_TRUE(person.force(2.9, near + moved, still).isApprox(Eigen::Vector3d(100.0 * 0.1, 0.0, 0.0)));
  EXPECT_TRUE(person.force(3.0, far, still).norm() > 0) << "holding: it follows the hand anywhere";
}

TEST(PersonSpringTest, SwitchedOffWhileWaitingItWaitsAnewWhenSwitchedOn) {
  PersonSpring person(waitingConfig());
  const Eigen::Vector3d near(1.05, 0.0, 1.0), still = Eigen::Vector3d::Zero();
  person.force(1.0, near, still);
  person.force(1.4, near, still);
  person.setEnabled(false);
  person.force(1.45, near, still);
  person.setEnabled(true);
  person.force(1.6, near, still);
  EXPECT_FALSE(person.holdStart().has_value()) << "0.6 s since the first rest, but only 0 s since switched on";
  person.force(2.1, near, still);
  ASSERT_TRUE(person.holdStart().has_value());
  EXPECT_EQ(*person.holdStart(), 2.1);
}

}  // namespace
}  // namespace sot::simulator
