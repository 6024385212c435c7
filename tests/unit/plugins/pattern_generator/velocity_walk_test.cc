// On-line walking without physics: pg.parsecmd :velocity chooses each step from the velocity
// asked at that moment. The footprints are read where the ankle references land, and checked
// against steps computed by hand, HRP-2's step limits, and the continuity of the CoM.
#include "hrp2_fixture.hh"

#include <sot/graph/engine.hh>
#include <sot/graph/signal.hh>
#include <sot/pattern_generator/velocity_steps.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

namespace sot::pattern_generator {
namespace {

constexpr double kStepPeriod = 0.78 + 0.02;  // the default single + double support
constexpr double kDegree = std::numbers::pi / 180;

struct Landing {
  Foot foot;
  Eigen::Vector2d position;
  double yaw;
  int tick;
};

class VelocityWalkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    engine.plugins().load("sot-pattern-generator");
    pg = &engine.pool().create("PatternGenerator", "pg");
    static_cast<graph::Input<graph::Vector>&>(pg->signal("position")).set(test::halfSitting());
  }
  std::string run(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> args;
    for (std::string w; in >> w;) args.push_back(w);
    return pg->runCommand("parsecmd", args);
  }
  std::string error(const std::string& command, const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> args;
    for (std::string w; in >> w;) args.push_back(w);
    try {
      pg->runCommand(command, args);
    } catch (const graph::GraphError& e) {
      return e.what();
    }
    return "(no error)";
  }
  template <class T> const T& read(const char* signal) {
    return static_cast<graph::Output<T>&>(pg->signal(signal))(engine.time());
  }
  bool walking() { return read<graph::Vector>("inprocess")[0] == 1.0; }
  // Every step within the limits and the CoM reference continuous, its acceleration under
  // `accelerationBound` (m/s²), under velocities changed at random every 0.1 s.
  void expectContinuousComUnderRandomVelocities(double accelerationBound);

  // One tick; records a landing when an ankle reference comes back to the ground.
  void tick() {
    engine.tick();
    const graph::Homogeneous* feet[2] = {&read<graph::Homogeneous>("rightfootref"),
                                         &read<graph::Homogeneous>("leftfootref")};
    for (int f = 0; f < 2; ++f) {
      const graph::Homogeneous& T = *feet[f];
      if (!groundSet_) ground_[f] = T(2, 3);
      const bool up = T(2, 3) > ground_[f] + 1e-9;
      if (raised_[f] && !up) {
        landings.push_back(
            {f == 0 ? Foot::Right : Foot::Left, T.block<2, 1>(0, 3), std::atan2(T(1, 0), T(0, 0)), ticks});
      }
      raised_[f] = up;
    }
    groundSet_ = true;
    ++ticks;
  }

  graph::Engine engine;
  graph::Entity* pg = nullptr;
  std::vector<Landing> landings;
  int ticks = 0;

 private:
  bool raised_[2] = {false, false}, groundSet_ = false;
  double ground_[2] = {0, 0};
};

// The step from landing a to landing b in a's frame (what :stepseq would have said).
RelativeStep relative(const Landing& a, const Landing& b) {
  const Eigen::Vector2d d = Eigen::Rotation2Dd(a.yaw).inverse() * (b.position - a.position);
  return {d.x(), d.y(), std::remainder(b.yaw - a.yaw, 2 * std::numbers::pi) / kDegree};
}

TEST(VelocitySteps, AVelocityIsScaledAsAWholeIntoHrp2sRange) {
  const VelocityLimits limits;
  const WalkVelocity fast = saturate({0.5, 0.1, 10}, limits);  // twice the forward limit
  EXPECT_DOUBLE_EQ(fast.forward, 0.25);
  EXPECT_DOUBLE_EQ(fast.lateral, 0.05);
  EXPECT_DOUBLE_EQ(fast.turnDegrees, 5);
  EXPECT_DOUBLE_EQ(saturate({-0.3, 0, 0}, limits).forward, -0.15);
  EXPECT_DOUBLE_EQ(saturate({0, 0, -40}, limits).turnDegrees, -20);
  EXPECT_TRUE(isStill({0.001, -0.001, 1.5}, limits));
  EXPECT_FALSE(isStill({0, 0, 2.5}, limits));
}

TEST(VelocitySteps, EveryStepInTheRangeIsFeasibleAndSidewaysStepsNeverCross) {
  const StepLimits limits;
  const VelocityLimits range;
  // By hand: 0.2 m/s forward for 0.8 s is 0.16 m; 0.1 m/s to the left, 0.16 m on the left foot's step.
  const RelativeStep forward = stepFor({0.2, 0, 0}, Foot::Right, kStepPeriod, limits);
  EXPECT_NEAR(forward.dx, 0.16, 1e-12);
  EXPECT_NEAR(forward.dy, 0.19, 1e-12);
  EXPECT_NEAR(stepFor({0, 0.1, 0}, Foot::Right, kStepPeriod, limits).dy, 0.19 + 0.16, 1e-12);
  EXPECT_NEAR(stepFor({0, 0.1, 0}, Foot::Left, kStepPeriod, limits).dy, -0.19, 1e-12);
  EXPECT_NEAR(stepFor({0, 0, 15}, Foot::Left, kStepPeriod, limits).dthetaDegrees, 12, 1e-12);
  for (double vx : {-0.15, -0.05, 0.0, 0.1, 0.25}) {
    for (double vy : {-0.1, 0.0, 0.1}) {
      for (double w : {-20.0, 0.0, 20.0}) {
        for (Foot support : {Foot::Right, Foot::Left}) {
          const WalkVelocity v = saturate({vx, vy, w}, range);
          const RelativeStep step = stepFor(v, support, kStepPeriod, limits);
          EXPECT_EQ(stepInfeasibility(step, support, limits), "") << vx << " " << vy << " " << w;
          EXPECT_NEAR(step.dx, vx * kStepPeriod, 1e-12);  // within the range: not scaled
        }
      }
    }
  }
  // A slow gait (3 s a step) would make 0.75 m strides: scaled down to the 0.3 m limit.
  const RelativeStep slow = stepFor({0.25, 0, 0}, Foot::Right, 3.0, limits);
  EXPECT_EQ(stepInfeasibility(slow, Foot::Right, limits), "");
  EXPECT_NEAR(slow.dx, 0.3, 1e-6);
}

TEST_F(VelocityWalkTest, ForwardStepsLandWhereTheVelocityPutsThem) {
  run(":velocity 0.2 0 0");
  tick();
  EXPECT_TRUE(walking());       // started at once
  while (ticks < 2000) tick();  // 10 s: the 2 s start, then 10 steps
  ASSERT_GE(landings.size(), 9u);
  EXPECT_EQ(landings[0].foot, Foot::Left);  // forward, the left foot first
  for (std::size_t i = 1; i < landings.size(); ++i) {
    const RelativeStep step = relative(landings[i - 1], landings[i]);
    EXPECT_NE(landings[i].foot, landings[i - 1].foot);
    EXPECT_NEAR(step.dx, 0.16, 1e-6) << "step " << i;
    EXPECT_NEAR(std::abs(step.dy), 0.19, 1e-6) << "step " << i;
    EXPECT_NEAR(step.dthetaDegrees, 0, 1e-9);
    EXPECT_EQ(landings[i].tick - landings[i - 1].tick, 160);  // one step period apart
  }
  EXPECT_TRUE(walking());
}

TEST_F(VelocityWalkTest, ZeroVelocityEndsInDoubleSupportWithinOneStep) {
  run(":velocity 0.2 0 0");
  while (ticks < 1200) tick();
  const std::size_t before = landings.size();
  run(":velocity 0 0 0");
  const int asked = ticks;
  while (walking() && ticks < 3000) tick();
  ASSERT_FALSE(walking());
  // The step under way, and at most one more to put the feet side by side.
  EXPECT_LE(landings.size() - before, 2u);
  EXPECT_LT(ticks - asked, 2 * 160 + 500 + 20);  // two step periods, then the 2.5 s hold
  EXPECT_EQ(read<int>("contactphase"), 0);
  const graph::Homogeneous& right = read<graph::Homogeneous>("rightfootref");
  const graph::Homogeneous& left = read<graph::Homogeneous>("leftfootref");
  const Eigen::Vector3d across = left.topRightCorner<3, 1>() - right.topRightCorner<3, 1>();
  EXPECT_NEAR(across.head<2>().norm(), 0.19, 1e-6);  // side by side
  EXPECT_NEAR(across.x(), 0, 1e-6);
  // Standing still, nothing moves; asked again, it walks again.
  for (int i = 0; i < 100; ++i) tick();
  EXPECT_FALSE(walking());
  run(":velocity 0.1 0 0");
  tick();
  EXPECT_TRUE(walking());
}

TEST_F(VelocityWalkTest, TurningAndSidewaysStepsKeepTheirRate) {
  run(":velocity 0 0 15");  // 12 degrees a step, turning left: the left foot first
  while (ticks < 2000) tick();
  ASSERT_GE(landings.size(), 9u);
  EXPECT_EQ(landings[0].foot, Foot::Left);
  for (std::size_t i = 1; i < landings.size(); ++i) {
    EXPECT_NEAR(relative(landings[i - 1], landings[i]).dthetaDegrees, 12, 1e-6) << "step " << i;
  }
  const double yawRate =
      (landings.back().yaw - landings[1].yaw) / ((landings.back().tick - landings[1].tick) * engine.dt());
  EXPECT_NEAR(yawRate / kDegree, 15, 0.01);
}

TEST_F(VelocityWalkTest, ToTheRightTheRightFootLeadsAndTheFeetNeverCross) {
  run(":velocity 0 -0.1 0");
  while (ticks < 2000) tick();
  ASSERT_GE(landings.size(), 9u);
  EXPECT_EQ(landings[0].foot, Foot::Right);
  const StepLimits limits;
  for (std::size_t i = 1; i < landings.size(); ++i) {
    const RelativeStep step = relative(landings[i - 1], landings[i]);
    EXPECT_EQ(stepInfeasibility(step, landings[i - 1].foot, limits), "") << "step " << i;
  }
  // 0.16 m every two steps: 0.1 m/s, between two landings of the same foot.
  const Landing& first = landings[1];
  const Landing& last = landings.back().foot == first.foot ? landings.back() : landings[landings.size() - 2];
  const double speed = (last.position.y() - first.position.y()) / ((last.tick - first.tick) * engine.dt());
  EXPECT_NEAR(speed, -0.1, 0.1 * 0.15);
}

// Standing, a walk starts from 2 cm/s or 5 °/s; walking, anything above a stop keeps it going.
TEST_F(VelocityWalkTest, AVelocityHoveringAboutAStopStartsNoWalkButKeepsOneGoing) {
  run(":velocity 0.015 0 4.5");  // above a stop (5 mm/s, 2 °/s), below a start
  for (int i = 0; i < 100; ++i) tick();
  EXPECT_FALSE(walking());
  EXPECT_TRUE(landings.empty());
  run(":velocity 0 0 5");
  tick();
  EXPECT_TRUE(walking());
  run(":velocity 0.01 0 0");
  while (ticks < 900) tick();
  EXPECT_TRUE(walking());
  EXPECT_GE(landings.size(), 3u);
  run(":velocity 0 0 3");  // a turn above a stop (2 °/s), below a start
  while (ticks < 1300) tick();
  EXPECT_TRUE(walking());
  run(":velocity 0 0 1.5");  // a stop
  while (ticks < 1800) tick();
  EXPECT_FALSE(walking());
}

// A velocity changed in the middle of a step applies to the next swing, not to the one after it;
// changed less than 0.2 s before a swing begins, that swing keeps its footprint. The timeline: the
// first swing begins 1.2 s (240 ticks) after the start, one begins every 0.8 s (160 ticks) after.
TEST_F(VelocityWalkTest, AVelocityChangedMidStepAppliesToTheNextSwing) {
  run(":velocity 0.1 0 0");
  while (ticks < 300) tick();  // the first swing is under way, the second begins at 400
  run(":velocity 0.2 0 0");
  while (ticks < 530) tick();  // the third swing begins at 560: within 0.2 s
  run(":velocity 0.05 0 0");
  while (ticks < 1200) tick();
  ASSERT_GE(landings.size(), 4u);
  EXPECT_NEAR(relative(landings[0], landings[1]).dx, 0.2 * kStepPeriod, 1e-6);   // asked mid-step
  EXPECT_NEAR(relative(landings[1], landings[2]).dx, 0.2 * kStepPeriod, 1e-6);   // too late for it
  EXPECT_NEAR(relative(landings[2], landings[3]).dx, 0.05 * kStepPeriod, 1e-6);  // the one after
}

// A velocity changed every 0.1 s, at random within and beyond the range: every step is within
// HRP-2's limits, and the CoM reference moves on without a jump in position or velocity.
void VelocityWalkTest::expectContinuousComUnderRandomVelocities(double accelerationBound) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> vx(-0.3, 0.4), vy(-0.15, 0.15), w(-30, 30);
  graph::Vector previous = read<graph::Vector>("comref"), previousVelocity = read<graph::Vector>("dcomref");
  double largestJump = 0, largestVelocityJump = 0, largestMismatch = 0;
  for (int i = 0; i < 3000; ++i) {
    if (i % 20 == 0) {
      std::ostringstream line;
      line << ":velocity " << vx(random) << " " << vy(random) << " " << w(random);
      run(line.str());
    }
    tick();
    const graph::Vector& com = read<graph::Vector>("comref");
    const graph::Vector& velocity = read<graph::Vector>("dcomref");
    largestJump = std::max(largestJump, (com - previous).head<2>().norm());
    largestVelocityJump = std::max(largestVelocityJump, (velocity - previousVelocity).head<2>().norm());
    // The position moves by what its velocity says: no jump hidden from dcomref.
    largestMismatch = std::max(largestMismatch,
                               (com - previous - 0.5 * engine.dt() * (velocity + previousVelocity)).head<2>().norm());
    previous = com;
    previousVelocity = velocity;
  }
  ASSERT_GE(landings.size(), 14u);
  const StepLimits limits;
  for (std::size_t i = 1; i < landings.size(); ++i) {
    EXPECT_EQ(stepInfeasibility(relative(landings[i - 1], landings[i]), landings[i - 1].foot, limits), "")
        << "step " << i;
  }
  // The cart-table CoM: at most 0.8 m/s (the steps' 0.25 m/s, the turn and the sway from foot to
  // foot) and `accelerationBound` m/s² (4: g times a ZMP at most 0.3 m from the CoM, over 0.8 m of
  // height); a jump of 1 mm in one tick would be 0.2 m/s and 40 m/s².
  EXPECT_LT(largestJump, 0.8 * engine.dt());
  EXPECT_LT(largestVelocityJump, accelerationBound * engine.dt());
  EXPECT_LT(largestMismatch, 1e-5);  // the jerk's T³·j/12, where 1 mm of jump would be 1e-3
  std::printf("largest CoM change in a tick %.5f m, of its velocity %.5f m/s, off its velocity %.2g m\n", largestJump,
              largestVelocityJump, largestMismatch);
}

TEST_F(VelocityWalkTest, AVelocityChangedEveryTenthOfASecondGivesAContinuousCom) {
  expectContinuousComUnderRandomVelocities(4.0);
}

// led-by-hand.sot's quicker steps (0.6 s a step, the start a step period): the same velocities,
// changed as no person's lead changes them, ask the CoM for more at a change (4.7 m/s² against
// 3.0 at the default 0.8 s): 5 m/s² is g times a ZMP 0.4 m from the CoM. Still continuous.
TEST_F(VelocityWalkTest, WithQuickerStepsTooTheComStaysContinuous) {
  run(":singlesupporttime 0.58");
  expectContinuousComUnderRandomVelocities(5.0);
}

TEST_F(VelocityWalkTest, BadVelocityCommandsAreRefusedAndChangeNothing) {
  EXPECT_EQ(error("parsecmd", ":velocity 0.1 0"),
            "pg.parsecmd :velocity: expected VX VY (m/s) OMEGA (degrees/s), 'on' (follow the input pg.velocity) or "
            "'off', got 2 arguments");
  EXPECT_EQ(error("parsecmd", ":velocity 0.1 x 0"), "pg.parsecmd :velocity (VY): expected a number, got 'x'");
  EXPECT_EQ(error("parsecmd", ":velocity on"),
            "pg.parsecmd :velocity: pg.velocity has no value (plug it, or give VX VY OMEGA)");
  tick();
  EXPECT_FALSE(walking());
  run(":stepseq 0 -0.095 0 0.2 0.19 0");
  EXPECT_EQ(error("parsecmd", ":velocity 0.1 0 0"),
            "pg.parsecmd :velocity: a :stepseq walk is under way (wait for its end or ':stop' it)");
  while (walking()) tick();
  run(":velocity 0 0 0");  // on-line, standing still
  EXPECT_EQ(error("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0"),
            "pg.parsecmd :stepseq: on-line walking is on (':velocity off' first)");
  EXPECT_EQ(error("addStep", "0.2 0.19 0"), "pg.addStep: on-line walking is on (':velocity off' first)");
  // A velocity of the wrong size fails the references, naming the input.
  static_cast<graph::Input<graph::Vector>&>(pg->signal("velocity")).set(graph::Vector::Zero(2));
  run(":velocity on");
  engine.tick();
  try {
    read<graph::Vector>("jointref");
    ADD_FAILURE() << "a velocity of 2 numbers was taken";
  } catch (const graph::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("pg.velocity: expected 3 finite numbers"), std::string::npos) << e.what();
  }
  run(":velocity off");
  EXPECT_EQ(error("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0"), "(no error)");
}

TEST_F(VelocityWalkTest, OffStopsTheWalkAtItsNextDoubleSupport) {
  run(":velocity 0.2 0 0");
  while (ticks < 1000) tick();
  run(":velocity off");
  int after = 0;
  while (walking() && after < 2000) {
    tick();
    ++after;
  }
  EXPECT_FALSE(walking());
  EXPECT_LT(after, 160 + 500 + 10);
  EXPECT_EQ(error("parsecmd", ":stepseq 0 -0.095 0 0.2 0.19 0"), "(no error)");
}

}  // namespace
}  // namespace sot::pattern_generator
