// Physics of the simulated HRP-2 against the equations and the reference data
// (docs/simulator.md: 56.037 kg; docs/architecture.md §5: waist at 0.6487 m with the soles on the ground).
#include <sot/simulator/simulation.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

namespace sot::simulator {
namespace {

std::string defaultScenePath() {
  return std::string(std::getenv("SOT_SOURCE_DIR")) + "/simulator/scenes/default.scene";
}

double tiltOf(const Eigen::Isometry3d& pose) { return std::acos(std::clamp(pose.linear()(2, 2), -1.0, 1.0)); }

Eigen::Vector3d worldForce(const Simulation& sim, int sensor) {
  const auto& reading = sim.sensors().forceSensors[sensor];
  return sim.framePose(kForceSensorNames[sensor]).linear() * Eigen::Vector3d(reading[0], reading[1], reading[2]);
}

double verticalAnkleForce(const Simulation& sim) { return worldForce(sim, 0).z() + worldForce(sim, 1).z(); }

TEST(SimulationTest, StartsInHalfSittingWithTheSolesOnTheGround) {
  Simulation sim(loadScene(defaultScenePath()));
  EXPECT_NEAR(sim.robot().totalMass(), 56.037, 0.01);
  EXPECT_NEAR(sim.framePose("BODY").translation().z(), 0.6487, 1e-9);
  for (const double height : sim.footLowestCornerHeights()) EXPECT_NEAR(height, 0.0, 1e-3);
  EXPECT_NEAR(sim.framePose("RLEG_SOLE").translation().z(), 0.0, 1e-3);
  EXPECT_NEAR(sim.framePose("LLEG_SOLE").translation().z(), 0.0, 1e-3);
}

TEST(SimulationTest, HoldsHalfSittingForTenSeconds) {
  Simulation sim(loadScene(defaultScenePath()));
  const double waistHeight = sim.framePose("BODY").translation().z();
  const Eigen::Vector3d rightSole = sim.framePose("RLEG_SOLE").translation();
  const Eigen::Vector3d leftSole = sim.framePose("LLEG_SOLE").translation();
  const double weight = sim.robot().totalMass() * Simulation::kGravity;
  double forceSum = 0.0;
  int forceSamples = 0;
  Eigen::Vector2d pressureSum = Eigen::Vector2d::Zero();
  double worstTilt = 0.0;
  while (sim.time() < 10.0 - 1e-9) {
    sim.stepControlPeriod();
    worstTilt = std::max(worstTilt, tiltOf(sim.framePose("BODY")));
    if (sim.time() > 9.0) {
      forceSum += verticalAnkleForce(sim);
      pressureSum += ankleLoad(sim).centreOfPressure;
      ++forceSamples;
    }
  }
  EXPECT_LT(std::abs(sim.framePose("BODY").translation().z() - waistHeight), 0.005);
  EXPECT_LT(worstTilt, 0.5 * std::numbers::pi / 180.0);
  EXPECT_LT((sim.framePose("RLEG_SOLE").translation() - rightSole).head<2>().norm(), 0.001);
  EXPECT_LT((sim.framePose("LLEG_SOLE").translation() - leftSole).head<2>().norm(), 0.001);
  EXPECT_NEAR(verticalAnkleForce(sim), weight, 0.02 * weight);
  EXPECT_NEAR(forceSum / forceSamples, weight, 0.02 * weight);
  // Standing still, the centre of pressure the sensors measure is under the centre of mass.
  EXPECT_LT((pressureSum / forceSamples - sim.centerOfMass().head<2>()).norm(), 0.002);
  // Standing still, the IMU reads gravity as an upward specific force and no rotation.
  EXPECT_NEAR(sim.sensors().accelerometer[2], Simulation::kGravity, 0.05);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sim.sensors().rateGyro[k], 0.0, 1e-3);
  EXPECT_NEAR(sim.sensors().attitude[1], std::asin(-sim.framePose("BODY").linear()(2, 0)), 1e-9);
}

TEST(SimulationTest, TracksASquatWithoutFalling) {
  Simulation sim(loadScene(defaultScenePath()));
  const std::vector<double> start = sim.jointReferences();
  const std::vector<std::string>& names = sim.jointNames();
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const Eigen::Vector3d rightSole = sim.framePose("RLEG_SOLE").translation();
  double worstError = 0.0, worstTilt = 0.0;
  std::vector<double> reference = start;
  while (sim.time() < 2.0 - 1e-9) {
    // Knees +-0.3 rad over 2 s; hips and ankles take half each so the feet stay flat.
    const double knee = 0.3 * std::sin(std::numbers::pi * (sim.time() + Simulation::kControlPeriod));
    for (const char* leg : {"RLEG", "LLEG"}) {
      const std::string prefix(leg);
      reference[index(prefix + "_JOINT2")] = start[index(prefix + "_JOINT2")] - knee / 2.0;
      reference[index(prefix + "_JOINT3")] = start[index(prefix + "_JOINT3")] + knee;
      reference[index(prefix + "_JOINT4")] = start[index(prefix + "_JOINT4")] - knee / 2.0;
    }
    sim.setJointReferences(reference);
    sim.stepControlPeriod();
    for (std::size_t j = 0; j < reference.size(); ++j) {
      worstError = std::max(worstError, std::abs(sim.sensors().jointPositions[j] - reference[j]));
    }
    worstTilt = std::max(worstTilt, tiltOf(sim.framePose("BODY")));
  }
  EXPECT_LT(worstError, 0.01);
  EXPECT_LT(worstTilt, 0.5 * std::numbers::pi / 180.0);
  EXPECT_LT((sim.framePose("RLEG_SOLE").translation() - rightSole).norm(), 0.001);
  EXPECT_GT(sim.framePose("BODY").translation().z(), 0.6);
}

TEST(SimulationTest, WristSensorReadsTheHandsWeightAndAPush) {
  Simulation sim(loadScene(defaultScenePath()));
  const RobotDescription& robot = sim.robot();
  const double handWeight =
      (robot.links[robot.linkIndex("RARM_LINK5")].mass + robot.links[robot.linkIndex("RARM_LINK6")].mass) *
      Simulation::kGravity;
  while (sim.time() < 1.0 - 1e-9) sim.stepControlPeriod();
  const Eigen::Vector3d resting = worldForce(sim, 2);
  EXPECT_NEAR(resting.z(), -handWeight, 0.02);
  EXPECT_NEAR(resting.head<2>().norm(), 0.0, 0.02);

  const Eigen::Vector3d push(0.0, -20.0, 0.0);
  sim.applyExternalWrench("RARM_LINK6", push, Eigen::Vector3d::Zero(), 1.0);
  while (sim.time() < 1.5 - 1e-9) sim.stepControlPeriod();
  const Eigen::Vector3d change = worldForce(sim, 2) - resting;
  EXPECT_NEAR(change.dot(push.normalized()), 20.0, 1.0);
  EXPECT_LT((change - push).norm(), 1.0);
  const Eigen::Vector3d other = worldForce(sim, 3);
  EXPECT_NEAR(
      other.z(),
      -handWeight * robot.links[robot.linkIndex("LARM_LINK5")].mass / robot.links[robot.linkIndex("RARM_LINK5")].mass,
      0.5);

  while (sim.time() < 3.0 - 1e-9) sim.stepControlPeriod();
  EXPECT_LT((worldForce(sim, 2) - resting).norm(), 0.05);
}

TEST(SimulationTest, APersonPullsTheWristThroughASpringDamper) {
  Scene scene = loadScene(defaultScenePath());
  ScenePerson person;
  person.frame = "RARM_FORCE_SENSOR";
  person.stiffness = 200.0;
  person.damping = 20.0;
  person.start = 0.5;
  person.waypoints = {{0.5, Eigen::Vector3d(0.05, 0.0, 0.0)}};
  scene.persons.push_back(person);
  Simulation sim(scene);
  while (sim.time() < 0.5 - 1e-9) sim.stepControlPeriod();
  const Eigen::Vector3d resting = worldForce(sim, 2);
  const Eigen::Vector3d grip = sim.framePose("RARM_FORCE_SENSOR").translation();
  while (sim.time() < 2.0 - 1e-9) sim.stepControlPeriod();
  // The stiff arm servos keep the wrist still, so the pull is k times the anchor's travel.
  const Eigen::Vector3d wrist = sim.framePose("RARM_FORCE_SENSOR").translation();
  EXPECT_LT((wrist - grip).norm(), 0.002);
  const Eigen::Vector3d expected = 200.0 * (grip + Eigen::Vector3d(0.05, 0.0, 0.0) - wrist);
  EXPECT_LT((sim.personForce("RARM_FORCE_SENSOR") - expected).norm(), 0.1);
  EXPECT_LT((worldForce(sim, 2) - resting - expected).norm(), 0.5);

  sim.setPersonTarget("RARM_FORCE_SENSOR", grip + Eigen::Vector3d(0.0, 0.0, 0.02));
  while (sim.time() < 2.5 - 1e-9) sim.stepControlPeriod();
  EXPECT_NEAR((worldForce(sim, 2) - resting).z(), 4.0, 0.5);
  EXPECT_NEAR((worldForce(sim, 2) - resting).x(), 0.0, 0.5);

  sim.setPersonEnabled("RARM_FORCE_SENSOR", false);
  while (sim.time() < 3.0 - 1e-9) sim.stepControlPeriod();
  EXPECT_EQ(sim.personForce("RARM_FORCE_SENSOR"), Eigen::Vector3d::Zero());
  EXPECT_LT((worldForce(sim, 2) - resting).norm(), 0.05);
}

TEST(SimulationTest, FallsFreelyWithoutGround) {
  Scene scene = loadScene(defaultScenePath());
  scene.ground = false;
  Simulation sim(scene);
  const double start = sim.framePose("BODY").translation().z();
  while (sim.time() < 0.5 - 1e-9) sim.stepControlPeriod();
  const double t = sim.time();
  EXPECT_NEAR(sim.framePose("BODY").translation().z(), start - 0.5 * Simulation::kGravity * t * t, 0.01);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sim.sensors().accelerometer[k], 0.0, 0.05);
}

std::string robotErrorOf(const std::string& extraLines) {
  const std::string urdf = std::string(std::getenv("SOT_SOURCE_DIR")) + "/models/hrp2/hrp2.urdf";
  try {
    Simulation sim(parseScene("robot " + urdf + "\n" + extraLines, "/scenes/test.scene"));
  } catch (const SceneError& error) {
    return error.what();
  }
  return "no error";
}

TEST(SimulationTest, SceneErrorsFoundWithTheRobotNameTheLine) {
  EXPECT_EQ(robotErrorOf("posture RLEG_JOINT0 0\nposture RLEG_JOINT9 0.1\n")
                .rfind("/scenes/test.scene:3: posture: no joint 'RLEG_JOINT9' in ", 0),
            0u);
  EXPECT_EQ(robotErrorOf("\nposture HEAD_JOINT0 2\n")
                .rfind("/scenes/test.scene:3: posture: HEAD_JOINT0 = 2.000000 is outside the joint's limits", 0),
            0u);
  EXPECT_EQ(robotErrorOf("foot RLEG_LINK9 0.2 0.1 0.02 0 0 0\n")
                .rfind("/scenes/test.scene:2: foot: no link 'RLEG_LINK9' in ", 0),
            0u);
  EXPECT_EQ(robotErrorOf("person HAND stiffness 1 damping 1 start 0\n")
                .rfind("/scenes/test.scene:2: person: no link or frame 'HAND' in ", 0),
            0u);
  EXPECT_EQ(robotErrorOf("\n\nwrench NOSE start 0 duration 1 force 0 0 1\n")
                .rfind("/scenes/test.scene:4: wrench: no link or frame 'NOSE'", 0),
            0u);
}

TEST(SimulationTest, RefusesNonFiniteAndOutOfLimitReferences) {
  Simulation sim(loadScene(defaultScenePath()));
  std::vector<double> reference = sim.jointReferences();
  const std::vector<double> start = reference;
  const int chest = sim.robot().jointIndex("CHEST_JOINT0");
  const int head = sim.robot().jointIndex("HEAD_JOINT1");
  reference[chest] = std::numeric_limits<double>::quiet_NaN();
  reference[head] = 100.0;
  sim.setJointReferences(reference);
  EXPECT_EQ(sim.referenceGuard().heldCount(), 1);
  EXPECT_EQ(sim.referenceGuard().clampedCount(), 1);
  EXPECT_EQ(sim.jointReferences()[chest], start[chest]);
  EXPECT_EQ(sim.jointReferences()[head], sim.robot().joints[head].upper);
  sim.setJointReferences(std::vector<double>(3, 0.0));
  EXPECT_EQ(sim.referenceGuard().wrongSizeCount(), 1);
  reference[head] = start[head];
  reference[chest] = std::numeric_limits<double>::infinity();
  for (int period = 0; period < 200; ++period) {
    sim.setJointReferences(reference);
    sim.stepControlPeriod();
  }
  EXPECT_EQ(sim.referenceGuard().heldCount(), 201);
  for (const double q : sim.sensors().jointPositions) EXPECT_TRUE(std::isfinite(q));
  EXPECT_NEAR(sim.sensors().jointPositions[chest], start[chest], 1e-3);
  EXPECT_NEAR(sim.framePose("BODY").translation().z(), 0.6487, 0.005);
}

}  // namespace
}  // namespace sot::simulator
