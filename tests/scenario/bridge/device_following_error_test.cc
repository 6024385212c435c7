// The OpenHRP device's following-error watchdog: encoders lagging the commanded joints beyond the
// limit make the device hold the encoders' positions of that moment until OpenHRP.resume; a
// servo that follows within the limit never trips it. Neither the check nor a held tick allocates.
#include <sot/openhrp/device.hh>

#include <allocation_counter.hh>
#include <sot/graph/engine.hh>
#include <sot/graph/pool.hh>

#include <gtest/gtest.h>

#include <memory>

namespace sot::openhrp {
namespace {

constexpr int kJoints = 3;
constexpr int kLaggingJoint = 1;  // RLEG_JOINT3
constexpr double kPeriod = 0.005;
constexpr double kKneeRate = 1.2;  // rad/s: 0.006 rad per period

class DeviceFollowingErrorTest : public ::testing::Test {
 protected:
  DeviceFollowingErrorTest() {
    engine.setDt(kPeriod);
    auto created = std::make_unique<Device>("OpenHRP");
    created->configure(kJoints, graph::Vector::Constant(6 + kJoints, -3), graph::Vector::Constant(6 + kJoints, 3),
                       graph::Vector::Constant(6 + kJoints, 3));
    device = &static_cast<Device&>(engine.pool().add(std::move(created), "OpenHRP"));
    device->setJointNames({"RLEG_JOINT2", "RLEG_JOINT3", "RLEG_JOINT4"});
    graph::Vector q = graph::Vector::Zero(6 + kJoints);
    q[2] = 0.6487;
    q.tail(kJoints) << -0.453786, 0.872665, -0.418879;
    device->sensors().encoders = q.tail(kJoints);
    device->resetState(q);
    graph::Vector qdot = graph::Vector::Zero(6 + kJoints);
    qdot[6 + kLaggingJoint] = kKneeRate;
    device->control.set(qdot);
  }

  graph::Vector commandedJoints() const { return device->integratedState().tail(kJoints); }

  // One control period: the robot time, the encoders as the servos left them, one tick.
  void tick(const graph::Vector& encoders) {
    ++periods;
    device->sensors().time = periods * kPeriod;
    device->sensors().encoders = encoders;
    engine.tick();
  }

  graph::Engine engine;
  Device* device = nullptr;
  int periods = 0;
};

TEST_F(DeviceFollowingErrorTest, FollowingWithinTheLimitNeverTrips) {
  EXPECT_EQ(device->followingErrorLimit(), Device::kDefaultFollowingErrorLimit);
  // Encoders 0.15 rad behind the references of the last period, and the other joints 0.1 off.
  const graph::Vector offset = (graph::Vector(kJoints) << 0.1, -0.15, 0.1).finished();
  tick(commandedJoints());
  double mostBehind = 0;
  for (int i = 0; i < 400; ++i) {
    const graph::Vector encoders = commandedJoints() + offset;
    mostBehind = std::max(mostBehind, (commandedJoints() - encoders).cwiseAbs().maxCoeff());
    tick(encoders);
  }
  EXPECT_FALSE(device->followingErrorHeld());
  EXPECT_EQ(device->heldTicks(), 0u) << device->lastHoldReason();
  EXPECT_NEAR(device->largestFollowingError(), 0.15, 1e-12);
  EXPECT_NEAR(mostBehind, 0.15, 1e-12);
  // The knee went on integrating all along: 401 periods of 0.006 rad (clamped at 3 rad).
  EXPECT_NEAR(commandedJoints()[kLaggingJoint], std::min(0.872665 + 401 * kKneeRate * kPeriod, 3.0), 1e-9);
  EXPECT_NE(device->statusText().find("following error: largest 0.15 rad (RLEG_JOINT3), limit 0.2 rad\n"),
            std::string::npos)
      << device->statusText();
}

TEST_F(DeviceFollowingErrorTest, LaggingEncodersTripAHoldAtTheEncodersUntilResume) {
  // The knee's encoder moves at a quarter of the commanded rate: 0.0045 rad more behind each period,
  // over the 0.2 rad limit at the 46th (0.201 rad behind).
  graph::Vector encoders = commandedJoints();
  testing::internal::CaptureStderr();
  int tripPeriod = 0;
  graph::Vector encodersAtTrip;
  while (!device->followingErrorHeld() && periods < 100) {
    encoders[kLaggingJoint] += 0.25 * kKneeRate * kPeriod;
    encodersAtTrip = encoders;
    tick(encoders);
    tripPeriod = periods;
  }
  ASSERT_TRUE(device->followingErrorHeld());
  EXPECT_EQ(tripPeriod, 46);
  // The references are the encoders at the trip, not the runaway command: the robot stays there
  // however the encoders move on.
  EXPECT_EQ(commandedJoints(), encodersAtTrip);
  const graph::Vector heldState = device->integratedState();
  for (int i = 0; i < 20; ++i) {
    encoders[kLaggingJoint] += 0.001;
    tick(encoders);
    EXPECT_EQ(device->integratedState(), heldState);
    EXPECT_EQ(device->state(engine.time()), heldState);
  }
  const std::string printed = testing::internal::GetCapturedStderr();
  const std::string message =
      "OpenHRP: holding position at t=0.230 s: following error of RLEG_JOINT3 0.201 rad over the 0.2 rad limit\n";
  EXPECT_EQ(printed, message);  // once, not every held tick
  EXPECT_EQ(device->heldTicks(), 21u);
  const std::string status = device->statusText();
  EXPECT_NE(status.find("held 21 ticks"), std::string::npos) << status;
  EXPECT_NE(status.find("holding until OpenHRP.resume"), std::string::npos) << status;
  EXPECT_NE(status.find("last hold: following error of RLEG_JOINT3 0.201 rad over the 0.2 rad limit"),
            std::string::npos)
      << status;

  // Resume: the state's joints become the encoders of now, and integration starts from there.
  EXPECT_EQ(device->runCommand("resume", {}), "");
  EXPECT_FALSE(device->followingErrorHeld());
  EXPECT_EQ(commandedJoints(), encoders);
  tick(encoders);
  EXPECT_FALSE(device->followingErrorHeld());
  EXPECT_EQ(device->heldTicks(), 21u);
  EXPECT_NEAR(commandedJoints()[kLaggingJoint], encoders[kLaggingJoint] + kKneeRate * kPeriod, 1e-12);
  EXPECT_EQ(device->statusText().find("holding until"), std::string::npos);
  EXPECT_EQ(device->runCommand("resume", {}), "OpenHRP: not held by the following-error watchdog\n");
}

TEST_F(DeviceFollowingErrorTest, TheLimitIsASettingAndAJointWithoutANameIsNamedByItsIndex) {
  EXPECT_EQ(device->runCommand("followingErrorLimit", {}), "0.2\n");
  EXPECT_EQ(device->runCommand("followingErrorLimit", std::vector<std::string>{"0.05"}), "0.05\n");
  EXPECT_THROW(device->runCommand("followingErrorLimit", std::vector<std::string>{"0"}), graph::GraphError);
  EXPECT_EQ(device->followingErrorLimit(), 0.05);
  EXPECT_THROW(device->setJointNames({"RLEG_JOINT2"}), graph::GraphError);

  Device unnamed("unnamed");
  unnamed.configure(kJoints, graph::Vector::Constant(6 + kJoints, -3), graph::Vector::Constant(6 + kJoints, 3),
                    graph::Vector::Constant(6 + kJoints, 3));
  unnamed.sensors().encoders[2] = 0.3;
  testing::internal::CaptureStderr();
  unnamed.onTick(1);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("following error of encoder 2 0.3 rad over the 0.2 rad limit"),
            std::string::npos);
  EXPECT_TRUE(unnamed.followingErrorHeld());
}

TEST_F(DeviceFollowingErrorTest, TheCheckAndTheHeldTicksAllocateNothing) {
  graph::Vector encoders = commandedJoints();
  tick(encoders);  // warm-up: the signals' buffers are sized
  long followingAllocations = 0;
  for (int i = 0; i < 20; ++i) {
    encoders = commandedJoints();
    sot::test::AllocationScope scope;
    tick(encoders);
    followingAllocations += scope.allocations();
  }
  EXPECT_EQ(followingAllocations, 0);
  encoders[kLaggingJoint] -= 0.3;
  testing::internal::CaptureStderr();
  tick(encoders);  // the trip builds its message once
  ASSERT_TRUE(device->followingErrorHeld());
  long heldAllocations = 0;
  for (int i = 0; i < 20; ++i) {
    sot::test::AllocationScope scope;
    tick(encoders);
    heldAllocations += scope.allocations();
  }
  testing::internal::GetCapturedStderr();
  EXPECT_EQ(heldAllocations, 0);
}

}  // namespace
}  // namespace sot::openhrp
