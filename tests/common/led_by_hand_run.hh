#pragma once
// Led by the hand, with the SoT in the loop on the simulated HRP-2, in one process:
// scripts/case-study.sot, the force tasks calibrated, scripts/walk-with-person.sot and
// scripts/led-by-hand.sot; then a person holding both wrists walks backwards and turns about the
// point it has led the robot to (where the robot is to turn in place), and stops. Nothing tells
// the robot where to go but the pull on its hands. Every figure is the simulator's truth: where
// the feet end up, the person's spring forces, the tilt, the steps taken once the lead has
// stopped asking. For scenario_led_by_hand_test and bench_led_by_hand.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <sot/pattern_generator/pattern_generator.hh>
#include <sot/pattern_generator/velocity_steps.hh>

#include "sot_in_the_loop.hh"

namespace sot::testing {

inline constexpr double kSwitch = 0.5;     // calibration and the scripts (s)
inline constexpr double kHold = 1.0;       // the person takes the wrists
inline constexpr double kWalkStart = 2.0;  // the person sets off backwards (by default)
inline constexpr double kTurnTime = 2.5;   // the person's turn
inline constexpr double kSettle = 10.0;    // after the turn: the robot should have stopped by then
inline constexpr double kStiffness = 300;  // the person's arms (N/m), as in walk_with_person_test
inline constexpr double kDamping = 30;     // N s/m

// What the person does: `distance` backwards in `walkTime`, then turns `turnDegrees` to its right
// (facing the robot: the robot is to turn left) about the point it has led the robot to.
struct Lead {
  const char* name;
  double distance, walkTime, turnDegrees;
  double walkStart = kWalkStart;  // later: the same lead, its timing shifted against the grip and pg's looks
  double turnStart() const { return walkStart + walkTime; }
  double end() const { return turnStart() + kTurnTime + kSettle; }
};

// 0 to 1 over `duration` from `start`, at constant speed between ramps of a fifth of it each
// (smooth: the speed rises and falls as a cubic).
inline double trapezoid(double t, double start, double duration) {
  const double ramp = 0.2 * duration;
  const double s = std::clamp(t - start, 0.0, duration);
  const double speed = 1.0 / (duration - ramp);  // cruise, so that the whole is 1
  const auto rampDistance = [&](double u) {      // distance along a ramp after u of it
    const double x = u / ramp;
    return speed * ramp * (x * x * x - 0.5 * x * x * x * x);
  };
  if (s < ramp) return rampDistance(s);
  if (s > duration - ramp) return 1.0 - rampDistance(duration - s);
  return rampDistance(ramp) + speed * (s - ramp);
}

inline double yawOf(const Eigen::Isometry3d& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }

struct Outcome {
  bool fell = false, stopped = false;  // stopped: pg's walk is over at the end
  double maxTilt = 0, maxTiltTime = 0, maxForce = 0, maxForceTime = 0;
  double distance = 0;  // how far the feet went (m)
  double positionError = 0, yawErrorDegrees = 0;
  int steps = 0;            // swings begun
  double stillAt = -1;      // when the lead last began to ask for a stop, after the person's moves
  int stepsAfterStill = 0;  // swings begun since
};

// `extra`: script lines run after led-by-hand.sot; `timeline`: a line every 0.5 s on stdout.
inline Outcome ledByHand(const Lead& lead, const std::string& extra = "", bool timeline = false) {
  simulator::Scene scene = sceneWithoutPersons();
  for (const char* wrist : kWrists) {
    simulator::ScenePerson person;
    person.frame = wrist;
    person.stiffness = kStiffness;
    person.damping = kDamping;
    person.start = kHold;
    scene.persons.push_back(person);
  }
  SotInTheLoop run(scene);
  simulator::Simulation& simulation = run.simulation;
  graph::Engine& engine = run.engine;
  const auto midFeet = [&] {
    const Eigen::Isometry3d right = simulation.framePose("RLEG_LINK5"), left = simulation.framePose("LLEG_LINK5");
    Eigen::Vector3d middle = 0.5 * (right.translation() + left.translation());
    double yaw = 0.5 * (yawOf(right) + yawOf(left));
    return std::pair{middle, yaw};
  };
  const auto [feetStart, yawStart] = midFeet();
  // Where the person leads the robot: 1 m ahead, turned about that point.
  const Eigen::Vector2d centre = feetStart.head<2>() + Eigen::Vector2d(lead.distance, 0);
  std::vector<simulator::Simulation::PersonReading> persons;
  Eigen::Vector3d grip[2];
  bool switched = false, gripped = false;
  Outcome o;
  auto& inprocess = static_cast<graph::Output<graph::Vector>&>(engine.pool().signal("pg.inprocess"));
  graph::Output<graph::Vector>* velocity = nullptr;  // once led-by-hand.sot has made it
  auto& phase = static_cast<graph::Output<int>&>(engine.pool().signal("pg.contactphase"));
  int phaseBefore = 0;
  double nextPrint = 0;
  for (int period = 0; period < static_cast<int>(lead.end() / 0.005); ++period) {
    const double t = simulation.time();
    if (!switched && t >= kSwitch) {
      run.runText("taskForce.calibrate\ntaskForceLH.calibrate");
      run.runText("run " + test::sourceTreePath("scripts/walk-with-person.sot") + "\nrun " +
                  test::sourceTreePath("scripts/led-by-hand.sot") + "\n" + extra);
      velocity = &static_cast<graph::Output<graph::Vector>&>(engine.pool().signal("lead.velocity"));
      switched = true;
    }
    if (!gripped && t > kHold + 0.01) {
      simulation.persons(persons);
      for (int h = 0; h < 2; ++h) {
        for (const auto& p : persons)
          if (p.frame == kWrists[h] && p.hand) grip[h] = *p.hand;
      }
      gripped = true;
    }
    if (gripped) {
      // The person turns to its right, facing the robot: the pair of hands turns left about the centre.
      const Eigen::Rotation2Dd turn(lead.turnDegrees * std::numbers::pi / 180 *
                                    trapezoid(t, lead.turnStart(), kTurnTime));
      for (int h = 0; h < 2; ++h) {
        Eigen::Vector3d anchor = grip[h];
        anchor.x() += lead.distance * trapezoid(t, lead.walkStart, lead.walkTime);
        anchor.head<2>() = centre + turn * (anchor.head<2>() - centre);
        simulation.setPersonTarget(kWrists[h], anchor);
      }
    }
    run.loop.runPeriod();
    const simulator::SensorState& s = simulation.sensors();
    if (simulator::waistTilt(s) > o.maxTilt) {
      o.maxTilt = simulator::waistTilt(s);
      o.maxTiltTime = t;
    }
    if (simulator::hasFallen(s)) {
      o.fell = true;
      break;
    }
    for (const char* wrist : kWrists) {
      const double force = simulation.personForce(wrist).norm();
      if (force > o.maxForce) {
        o.maxForce = force;
        o.maxForceTime = t;
      }
    }
    if (!switched) continue;
    const graph::Vector& v = (*velocity)(engine.time());
    // What the lead asks of pg: walking, anything above a stop keeps the walk going; standing,
    // only a start starts one (a turn that ended a few degrees past its mark leaves the lead
    // asking a little, and the robot is to stand).
    const pattern_generator::WalkVelocity asked{v[0], v[1], v[2]};
    const bool still = inprocess(engine.time())[0] != 0.0
                           ? pattern_generator::isStill(asked, pattern_generator::VelocityLimits())
                           : !pattern_generator::startsWalk(asked, pattern_generator::VelocityLimits());
    // The last stop the lead asks for after the person's moves, and the swings begun since.
    if (!still) {
      o.stillAt = -1;
      o.stepsAfterStill = 0;
    } else if (o.stillAt < 0 && t > lead.turnStart() + kTurnTime) {
      o.stillAt = t;
    }
    if (timeline && t >= nextPrint) {
      const auto [feet, yaw] = midFeet();
      std::printf("t %5.2f feet %6.3f %6.3f yaw %5.1f v %6.3f %6.3f %5.1f F %5.1f %5.1f N walking %g\n", t, feet.x(),
                  feet.y(), (yaw - yawStart) * 180 / std::numbers::pi, v[0], v[1], v[2],
                  simulation.personForce(kWrists[0]).norm(), simulation.personForce(kWrists[1]).norm(),
                  inprocess(engine.time())[0]);
      nextPrint = t + 0.5;
    }
    const int phaseNow = phase(engine.time());
    if (phaseNow != 0 && phaseBefore == 0) {  // a swing begins
      ++o.steps;
      // pg looks at a changed velocity every kRedecideInterval at most: a swing that begins
      // before it could have seen the stop is the one under way.
      if (o.stillAt >= 0 && t > o.stillAt + pattern_generator::PatternGenerator::kRedecideInterval) {
        ++o.stepsAfterStill;
      }
    }
    phaseBefore = phaseNow;
  }
  const auto [feetEnd, yawEnd] = midFeet();
  o.distance = (feetEnd.head<2>() - feetStart.head<2>()).norm();
  o.positionError = (feetEnd.head<2>() - centre).norm();
  o.yawErrorDegrees = std::abs((yawEnd - yawStart) * 180 / std::numbers::pi - lead.turnDegrees);
  o.stopped = inprocess(engine.time())[0] == 0.0;
  return o;
}

}  // namespace sot::testing
