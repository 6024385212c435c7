// Walking with compliant arms (the paper's Fig. 4), with the SoT in the loop on the simulated
// HRP-2: scripts/case-study.sot, the force tasks calibrated, then scripts/walk-with-person.sot
// and 4 steps of 0.15 m while a person holds both wrists and walks along, 6 cm ahead of the robot
// by the end. Everything asserted is the simulator's truth: the feet against pg's plan, the
// person's spring forces, where the wrists end up in the waist's frame. The same walk with the
// force tasks removed (the arms held by the posture task) is the reference: stiff arms keep the
// person's pull, compliant ones go with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "sot_in_the_loop.hh"

namespace sot {
namespace {

using simulator::Simulation;
using testing::inWaist;
using testing::kWrists;
using testing::SotInTheLoop;

constexpr double kHold = 1.0;      // the person takes the wrists (s)
constexpr double kWalkSent = 1.5;  // pg.parsecmd :stepseq
constexpr double kLead = 0.06;     // how far ahead of the robot's 0.6 m the person ends up
constexpr const char* kFourSteps = "0 -0.095 0 0.15 0.19 0 0.15 -0.19 0 0.15 0.19 0 0.15 -0.19 0";

struct Outcome {
  bool fell = false, finished = false;
  double maxTilt = 0, footError = 0, distance = 0;
  double maxForce = 0, finalForce = 0;  // the larger of the two persons' (N)
  double maxForceTime = 0;
  double handShift = 0;  // the wrists' mean forward move in the waist frame (m)
};

// The case study's scene, with a person of 300 N/m and 30 N s/m taking each wrist at kHold and
// moving it as `displacement` says (waypoints every `step` s, for `seconds`).
simulator::Scene sceneWithPerson(const std::function<Eigen::Vector3d(int wrist, double t)>& displacement,
                                 double seconds, double step) {
  simulator::Scene scene = testing::sceneWithoutPersons();
  for (int h = 0; h < 2; ++h) {
    simulator::ScenePerson person;
    person.frame = kWrists[h];
    person.stiffness = 300;
    person.damping = 30;
    person.start = kHold;
    for (double t = step; t <= seconds + 1e-9; t += step) person.waypoints.push_back({t, displacement(h, t)});
    scene.persons.push_back(person);
  }
  return scene;
}

Outcome walkWithPerson(bool compliant) {
  // Still while the robot starts; then walking the robot's 0.6 m, 6 cm more, as its CoM goes
  // (the first swing begins 2 s after the walk is sent, the last foot lands 4 s later).
  SotInTheLoop run(sceneWithPerson(
      [](int, double t) { return Eigen::Vector3d(std::clamp((t - 2.3) / 4.5, 0.0, 1.0) * (0.6 + kLead), 0, 0); }, 7.0,
      0.5));
  Simulation& simulation = run.simulation;
  simulator::ControlLoop& loop = run.loop;
  graph::Engine& engine = run.engine;
  const auto runText = [&run](const std::string& text) { run.runText(text); };
  const Eigen::Vector3d startRight = simulation.framePose("RLEG_LINK5").translation();
  const Eigen::Vector3d startLeft = simulation.framePose("LLEG_LINK5").translation();
  Eigen::Vector3d restHands[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Outcome o;
  bool switched = false, sent = false;
  auto& inprocess = static_cast<graph::Output<graph::Vector>&>(engine.pool().signal("pg.inprocess"));
  for (int period = 0; period < 4000; ++period) {
    const double t = simulation.time();
    if (!switched && t >= 0.5) {
      // Calibrated while nobody holds the hands, then the walking stack with or without them.
      runText("taskForce.calibrate\ntaskForceLH.calibrate");
      std::string script = "run " + test::sourceTreePath("scripts/walk-with-person.sot");
      if (!compliant) script += "\nsot.rm taskForce\nsot.rm taskForceLH";
      runText(script);
      for (int h = 0; h < 2; ++h) restHands[h] = inWaist(simulation, kWrists[h]);
      switched = true;
    }
    if (!sent && t >= kWalkSent) {
      runText(std::string("pg.parsecmd :stepseq ") + kFourSteps);
      sent = true;
    }
    loop.runPeriod();
    const simulator::SensorState& s = simulation.sensors();
    o.maxTilt = std::max(o.maxTilt, simulator::waistTilt(s));
    if (simulator::hasFallen(s)) {
      o.fell = true;
      break;
    }
    if (t > kHold + 0.1) {
      for (const char* wrist : kWrists) {
        const double force = simulation.personForce(wrist).norm();
        if (force > o.maxForce) {
          o.maxForce = force;
          o.maxForceTime = t;
        }
      }
    }
    if (sent && t > kWalkSent + 1 && inprocess(engine.time())[0] == 0.0) {
      o.finished = true;
      break;
    }
  }
  for (const char* wrist : kWrists) o.finalForce = std::max(o.finalForce, simulation.personForce(wrist).norm());
  for (int h = 0; h < 2; ++h) o.handShift += 0.5 * (inWaist(simulation, kWrists[h]) - restHands[h]).x();
  const auto footRef = [&](const char* name) {
    return static_cast<graph::Output<graph::Homogeneous>&>(engine.pool().signal(name))(engine.time());
  };
  const graph::Homogeneous right = footRef("pg.rightfootref"), left = footRef("pg.leftfootref");
  const Eigen::Vector3d rightNow = simulation.framePose("RLEG_LINK5").translation();
  const Eigen::Vector3d leftNow = simulation.framePose("LLEG_LINK5").translation();
  o.footError = std::max((rightNow - right.topRightCorner<3, 1>()).head<2>().norm(),
                         (leftNow - left.topRightCorner<3, 1>()).head<2>().norm());
  o.distance = (0.5 * (rightNow + leftNow - startRight - startLeft)).head<2>().norm();
  std::printf(
      "%s arms: fell %d, finished %d, distance %.4f m, foot error %.4f m, max tilt %.4f rad, person's force max "
      "%.1f N (at %.2f s), at the end %.1f N, hands moved %.3f m forward in the waist frame\n",
      compliant ? "compliant" : "stiff", o.fell, o.finished, o.distance, o.footError, o.maxTilt, o.maxForce,
      o.maxForceTime, o.finalForce, o.handShift);
  return o;
}

TEST(WalkWithPerson, CompliantArmsGoWithThePersonWhileHrp2WalksOnItsPlan) {
  const Outcome compliant = walkWithPerson(true);
  EXPECT_FALSE(compliant.fell);
  EXPECT_TRUE(compliant.finished);
  EXPECT_LT(compliant.footError, 0.01);
  EXPECT_NEAR(compliant.distance, 0.6, 0.01);
  EXPECT_LT(compliant.maxTilt, 0.05);
  EXPECT_LT(compliant.maxForce, 30);

  const Outcome stiff = walkWithPerson(false);
  EXPECT_FALSE(stiff.fell);
  // Held stiff, the hands stay where the posture puts them and the person keeps pulling them its
  // 6 cm ahead; compliant, they went most of the way with it and the pull has faded.
  EXPECT_LT(std::abs(stiff.handShift), 0.015);
  EXPECT_GT(compliant.handShift, 0.6 * kLead);
  EXPECT_GT(stiff.finalForce, 0.7 * 300 * kLead);
  EXPECT_LT(compliant.finalForce, 0.5 * stiff.finalForce);
}

}  // namespace
}  // namespace sot
