#include "simulated_walk.hh"

#include <sot/model/load_urdf.hh>
#include <sot/simulator/scene.hh>
#include <sot/simulator/simulation.hh>

#include <chrono>
#include <cmath>
#include <numbers>

namespace sot::pattern_generator::bench {

std::vector<RelativeStep> forwardSteps(int count, double length) {
  std::vector<RelativeStep> steps{{0, -0.095, 0}};
  for (int i = 0; i < count; ++i) steps.push_back({length, i % 2 == 0 ? 0.19 : -0.19, 0});
  return steps;
}

std::vector<RelativeStep> turningSteps(int count, double degrees) {
  std::vector<RelativeStep> steps{{0, -0.095, 0}};
  for (int i = 0; i < count; ++i) steps.push_back({0, i % 2 == 0 ? 0.19 : -0.19, degrees});
  return steps;
}

std::vector<RelativeStep> sidewaysSteps(int count, double width) {
  // The left foot opens by `width`, the right foot follows.
  std::vector<RelativeStep> steps{{0, -0.095, 0}};
  for (int i = 0; i < count; ++i) steps.push_back({0, i % 2 == 0 ? 0.19 + width : -0.19, 0});
  return steps;
}

namespace {

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

WalkOutcome runSimulatedWalk(const SimulatedWalk& walk, const std::string& sourceDir) {
  const auto wallStart = std::chrono::steady_clock::now();
  simulator::Scene scene = simulator::loadScene(sourceDir + "/simulator/scenes/default.scene");
  const model::Model model = model::loadUrdf(sourceDir + "/models/hrp2/hrp2.urdf");

  // Where the walk will step, to lay the tile under one footprint.
  WalkGenerator generator(model);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nq);
  q0.head<3>() = scene.basePosition;
  q0.segment<3>(3) = scene.baseRpy;
  for (int j = 0; j < model.nq - 6; ++j) {
    const auto it = scene.posture.find(model.jointNames[j]);
    if (it != scene.posture.end()) q0[6 + j] = it->second;
  }
  generator.start(q0, walk.steps, walk.parameters);
  if (walk.tileHeight > 0) {
    const Footprint& print = generator.schedule().footprints().at(walk.tileUnder);
    const Eigen::Vector2d centre =
        print.position +
        Eigen::Rotation2Dd(print.yaw) * Eigen::Vector2d(0.015, print.foot == Foot::Right ? -0.01 : 0.01);
    scene.boxes.push_back({"tile", Eigen::Vector3d(0.30, 0.18, walk.tileHeight),
                           Eigen::Vector3d(centre.x(), centre.y(), walk.tileHeight / 2),
                           Eigen::Vector3d(0, 0, print.yaw)});
  }
  simulator::Simulation simulation(scene);
  std::vector<double> references(model.nq - 6);
  for (int j = 0; j < model.nq - 6; ++j) references[j] = q0[6 + j];
  for (int i = 0; i < 100; ++i) {  // settle on the ground for 0.5 s
    simulation.setJointReferences(references);
    simulation.stepControlPeriod();
  }
  const Eigen::Vector3d startRight = simulation.framePose("RLEG_LINK5").translation();
  const Eigen::Vector3d startLeft = simulation.framePose("LLEG_LINK5").translation();

  AnkleDampingControl stabilizer(walk.stabilizer);
  WalkOutcome outcome;
  const double T = simulator::Simulation::kControlPeriod;
  Eigen::Vector2d filteredZmp = Eigen::Vector2d::Zero();
  bool filterStarted = false;
  const int extra = static_cast<int>(1.0 / T);  // one more second standing after the walk
  for (int k = 0; k < generator.length() + extra; ++k) {
    const WalkSample& s = generator.sample(k);
    for (int j = 0; j < model.nq - 6; ++j) references[j] = s.q[6 + j];
    const simulator::SensorState& sensors = simulation.sensors();
    if (walk.stabilized) {
      AnkleDampingControl::FootMeasure feet[2];
      const AnklePose* plan[2] = {&s.right, &s.left};
      for (int f = 0; f < 2; ++f) {
        for (int c = 0; c < 6; ++c) feet[f].wrench[c] = sensors.forceSensors[f][c];
        feet[f].aimAtTarget = s.phase == (f == 0 ? ContactPhase::RightSupport : ContactPhase::LeftSupport);
        feet[f].copTarget =
            Eigen::Rotation2Dd(plan[f]->yaw).inverse() * (s.zmpPlan.head<2>() - plan[f]->position.head<2>());
      }
      stabilizer.update(T, feet[0], feet[1]);
      references[4] += stabilizer.rotation(0).y();
      references[5] += stabilizer.rotation(0).x();
      references[10] += stabilizer.rotation(1).y();
      references[11] += stabilizer.rotation(1).x();
    }
    if (walk.pushForceY != 0 && std::abs(k * T - walk.pushTime) < T / 2) {
      simulation.applyExternalWrench("BODY", Eigen::Vector3d(0, walk.pushForceY, 0), Eigen::Vector3d::Zero(),
                                     walk.pushDuration);
    }
    simulation.setJointReferences(references);
    simulation.stepControlPeriod();

    const simulator::SensorState& now = simulation.sensors();
    outcome.maxTilt = std::max(outcome.maxTilt, simulator::waistTilt(now));
    if (simulator::hasFallen(now)) {
      outcome.fell = true;
      break;
    }
    // Measured ZMP: the feet's centres of pressure weighted by their vertical forces.
    double fzSum = 0;
    Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
    const char* soles[2] = {"RLEG_SOLE", "LLEG_SOLE"};
    for (int f = 0; f < 2; ++f) {
      const double fz = now.forceSensors[f][2];
      if (fz < 10) continue;
      const Eigen::Vector3d cop(-now.forceSensors[f][4] / fz, now.forceSensors[f][3] / fz, 0);
      weighted += fz * (simulation.framePose(soles[f]) * cop).head<2>();
      fzSum += fz;
    }
    if (fzSum > 0) {
      const Eigen::Vector2d zmp = weighted / fzSum;
      filteredZmp = filterStarted ? Eigen::Vector2d(filteredZmp + T / (0.01 + T) * (zmp - filteredZmp)) : zmp;
      filterStarted = true;
    }
    if (k < generator.length() && s.phase != ContactPhase::Double) {
      outcome.maxZmpError = std::max(outcome.maxZmpError, (filteredZmp - s.zmpPlan.head<2>()).norm());
    }
  }
  const WalkSample& end = generator.sample(generator.length() - 1);
  const Eigen::Isometry3d right = simulation.framePose("RLEG_LINK5"), left = simulation.framePose("LLEG_LINK5");
  outcome.footError = std::max((right.translation() - end.right.position).head<2>().norm(),
                               (left.translation() - end.left.position).head<2>().norm());
  outcome.footYawError = std::max(std::abs(std::remainder(yawOf(right.linear()) - end.right.yaw, 2 * std::numbers::pi)),
                                  std::abs(std::remainder(yawOf(left.linear()) - end.left.yaw, 2 * std::numbers::pi)));
  outcome.distance = (0.5 * (right.translation() + left.translation() - startRight - startLeft)).head<2>().norm();
  outcome.simulatedSeconds = simulation.time();
  outcome.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return outcome;
}

}  // namespace sot::pattern_generator::bench
