// A walk of the pattern generator in the Bullet simulation, the references fed straight to the
// servos (articular mode, no SoT in between), optionally through the ankle damping control:
// what the references are worth physically, with and without the stabilizer.
#pragma once

#include <sot/pattern_generator/ankle_damping_control.hh>
#include <sot/pattern_generator/walk_generator.hh>

#include <string>
#include <vector>

namespace sot::pattern_generator::bench {

struct SimulatedWalk {
  std::string name;
  std::vector<RelativeStep> steps;
  WalkParameters parameters;
  bool stabilized = false;
  AnkleDampingControl::Parameters stabilizer;
  double tileHeight = 0;  // an unexpected floor tile under footprint `tileUnder` (0: none)
  int tileUnder = 2;
  double pushForceY = 0;  // lateral push on the waist (N), for pushDuration s at pushTime s
  double pushTime = 0, pushDuration = 0.1;
};

struct WalkOutcome {
  bool fell = false;
  double distance = 0;      // of the feet's middle, m
  double footError = 0;     // worst final ankle position error against the plan, m
  double footYawError = 0;  // rad
  double maxTilt = 0;       // of the waist, rad
  double maxZmpError = 0;   // |measured ZMP (10 ms low-pass) − zmpplan| in single support, m
  double simulatedSeconds = 0;
  double wallSeconds = 0;
};

// `sourceDir` is the project's root (for the scene and the URDF).
WalkOutcome runSimulatedWalk(const SimulatedWalk& walk, const std::string& sourceDir);

std::vector<RelativeStep> forwardSteps(int count, double length);
std::vector<RelativeStep> turningSteps(int count, double degrees);
std::vector<RelativeStep> sidewaysSteps(int count, double width);  // to the left

}  // namespace sot::pattern_generator::bench
