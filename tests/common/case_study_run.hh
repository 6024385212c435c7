#pragma once
// The case study in one process, with no CORBA: the scene of scripts/demo, the SoT running
// scripts/case-study.sot in the controller bridge, and what sot-planner and sot-decision do
// (the footsteps to 0.5 m in front of the person, sent to pg; pg.inprocess polled each second of
// robot time; scripts/interact.sot once the walk is over). For the tests and benchmarks that
// look at the simulated robot through a whole run: each control period's sensors and truth.
#include <sot/simulator/scene.hh>

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sot::graph {
class Engine;
}

namespace sot::testing {

struct CaseStudyPeriod {
  double time = 0;
  std::array<std::array<double, 6>, 4> wrenches{};  // the four force sensors, sensor frames
  std::array<double, 2> zmp{};                      // from the ankle sensors, world, m
  std::array<double, 6> waist{};                    // the simulator's truth: x y z roll pitch yaw
  std::array<double, 6> estimated{};                // OpenHRP.robotState's waist part (leg odometry)
  double residual = 0;                              // of the period's contact solves
  int factorisations = 0;                           // the most of a step of the period
  double controllerMicroseconds = 0;                // input + control + output, wall time
  int unconverged = 0;
};

struct CaseStudyRun {
  std::vector<CaseStudyPeriod> periods;
  double switchTime = -1;  // when interact.sot ran (robot time, s); -1 if it did not
  double wallSeconds = 0, cpuSeconds = 0;
  bool fell = false;    // the waist below 0.5 m
  std::string profile;  // engine.profile's table at the end, when asked for
};

struct CaseStudyOptions {
  double seconds = 20;      // of robot time, unpaced
  double walkStart = 0.05;  // when the steps are sent (sot-decision: its first tick); < 0: never
  // Changes to the scene loaded from simulator/scenes/case-study.scene (e.g. the solver).
  std::function<void(simulator::Scene&)> adjust;
  // Each control period lasts at least this long (the rest slept, as a real loop waits for its
  // next period and its caches go cold meanwhile); 0: unpaced.
  double periodSeconds = 0;
  bool profile = false;  // engine.profile on from the start, its table kept in the run
  // Called at the end of each period (after its sleep, if paced), with the controller's engine,
  // between its ticks, and the robot time: for a benchmark that reads the graph's values there.
  std::function<void(graph::Engine&, double)> afterPeriod;
};

CaseStudyRun runCaseStudy(const CaseStudyOptions& options);
inline CaseStudyRun runCaseStudy(double seconds, std::function<void(simulator::Scene&)> adjust = {}) {
  CaseStudyOptions options;
  options.seconds = seconds;
  options.adjust = std::move(adjust);
  return runCaseStudy(options);
}

// The root-mean-square change of sensor `sensor`'s axis `axis` from one period to the next,
// over the periods with from ≤ t < to.
double sampleToSampleRms(const CaseStudyRun& run, int sensor, int axis, double from, double to);

// The largest distance of the measured ZMP from its own moving average over `window` s, over
// from ≤ t < to: how much it swings about where the robot's balance puts it.
double zmpSwing(const CaseStudyRun& run, double from, double to, double window = 0.1);

}  // namespace sot::testing
