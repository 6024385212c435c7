// The Stack of Tasks controlling the simulated HRP-2 in-process (as the scenario test builds it):
// µs per control period spent in input+control+output (SotController::periodTimes) beside the
// physics step of the same periods (Simulation::stepControlPeriod), and the deadline misses.
// Two runs: standing only, and standing with the right-wrist task pushed at 0.5 s. Each figure
// is given in wall time (what the deadline is about) and in CPU time of this thread (what the
// work costs, whatever else the machine runs), so preemption shows as the difference.
//   bench_bridge [SECONDS]     (default 10)
#include <sot/openhrp/sot_controller.hh>
#include <sot/simulator/control_loop.hh>
#include <sot/simulator/scene.hh>
#include <sot/simulator/simulated_robot_io.hh>
#include <sot/simulator/simulation.hh>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <future>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace sot;
using simulator::Simulation;

constexpr double kDeadlineMicroseconds = 5000;
constexpr double kPushTime = 0.5;

std::string sourcePath(const std::string& relative) { return std::string(SOT_SOURCE_DIR) + "/" + relative; }

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(p / 100.0 * double(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

double threadCpuMicroseconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e6 * static_cast<double>(now.tv_sec) + 1e-3 * static_cast<double>(now.tv_nsec);
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  double oneMinute = 0;
  in >> oneMinute;
  return std::to_string(oneMinute).substr(0, 4);
}

struct RunFigures {
  openhrp::PeriodTimes controller;
  std::vector<double> physicsMicroseconds;
  std::vector<double> controllerCpuMicroseconds, physicsCpuMicroseconds;
  std::uint64_t heldTicks = 0;
  double wristError = -1;  // distance to the target 3 s after the push; -1 without a push
  double waistTilt = 0;    // largest angle between the waist's z axis and the vertical (rad)
  std::string profile;     // engine.profile's table, for a profiled run
};

RunFigures runStanding(double seconds, bool pushWristTask, bool profiled = false) {
  const simulator::Scene scene = simulator::loadScene(sourcePath("simulator/scenes/default.scene"));
  Simulation simulation(scene);
  simulator::SimulatedRobotIo io(simulation, {{"script", sourcePath("scripts/hrp2-init.sot")}});
  openhrp::SotController controller(io);
  std::mutex mutex;
  simulator::ControlLoop loop(simulation, mutex, &controller, &io);
  // Before the loop owns the engine, after it lets go: the commands then run at once.
  const auto profile = [&](std::vector<std::string> args) {
    return controller.engine().execute(
        [&] { return controller.engine().pool().get("engine").runCommand("profile", args); });
  };
  if (profiled) profile({"on"});
  loop.start();

  const int periods = static_cast<int>(seconds / Simulation::kControlPeriod + 0.5);
  const int pushPeriod = static_cast<int>(kPushTime / Simulation::kControlPeriod + 0.5);
  const int checkPeriod = pushPeriod + static_cast<int>(3.0 / Simulation::kControlPeriod + 0.5);
  RunFigures figures;
  for (std::vector<double>* v :
       {&figures.physicsMicroseconds, &figures.controllerCpuMicroseconds, &figures.physicsCpuMicroseconds}) {
    v->reserve(static_cast<std::size_t>(periods));
  }
  std::optional<std::future<std::string>> pushed;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  for (int period = 0; period < periods; ++period) {
    if (pushWristTask && period == pushPeriod) {
      target = simulation.framePose("RARM_LINK5").translation() + Eigen::Vector3d(0.2, 0, 0.1);
      pushed = controller.engine().post(
          [&] { return controller.interpreter().runFile(sourcePath("scripts/reach-right-wrist.sot")); });
    }
    // ControlLoop::runPeriod, with the physics step timed on its own.
    const double controllerCpu = threadCpuMicroseconds();
    controller.input();
    controller.control();
    controller.output();
    figures.controllerCpuMicroseconds.push_back(threadCpuMicroseconds() - controllerCpu);
    const std::lock_guard lock(mutex);
    io.commitReferences();
    const auto start = std::chrono::steady_clock::now();
    const double physicsCpu = threadCpuMicroseconds();
    simulation.stepControlPeriod();
    figures.physicsCpuMicroseconds.push_back(threadCpuMicroseconds() - physicsCpu);
    figures.physicsMicroseconds.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    const double upright = simulation.framePose("BODY").linear()(2, 2);
    figures.waistTilt = std::max(figures.waistTilt, std::acos(std::clamp(upright, -1.0, 1.0)));
    if (pushWristTask && period == checkPeriod) {
      figures.wristError = (simulation.framePose("RARM_LINK5").translation() - target).norm();
    }
  }
  if (pushed) pushed->get();
  loop.stop();
  if (profiled) figures.profile = profile({});
  figures.controller = controller.periodTimes();
  figures.heldTicks = controller.device().heldTicks();
  return figures;
}

// Prints the run; returns its deadline misses.
std::size_t report(const char* title, double seconds, const RunFigures& run) {
  const openhrp::PeriodTimes& c = run.controller;
  const std::vector<double>& physics = run.physicsMicroseconds;
  const std::vector<double>& controllerCpu = run.controllerCpuMicroseconds;
  const std::vector<double>& physicsCpu = run.physicsCpuMicroseconds;
  const std::size_t misses = c.over(kDeadlineMicroseconds);
  const auto cpuMisses =
      std::count_if(controllerCpu.begin(), controllerCpu.end(), [](double us) { return us > kDeadlineMicroseconds; });
  std::printf("%s, %.1f s simulated (%zu periods of 5 ms)\n", title, seconds, c.microseconds.size());
  std::printf("  us per period                      p50        p99        max\n");
  std::printf("  input+control+output, wall  %10.1f %10.1f %10.1f\n", c.percentile(50), c.percentile(99),
              c.percentile(100));
  std::printf("  input+control+output, cpu   %10.1f %10.1f %10.1f\n", percentile(controllerCpu, 50),
              percentile(controllerCpu, 99), percentile(controllerCpu, 100));
  std::printf("  physics step (5 x 1 ms), wall %8.1f %10.1f %10.1f\n", percentile(physics, 50), percentile(physics, 99),
              percentile(physics, 100));
  std::printf("  physics step (5 x 1 ms), cpu  %8.1f %10.1f %10.1f\n", percentile(physicsCpu, 50),
              percentile(physicsCpu, 99), percentile(physicsCpu, 100));
  const double cpuRatio =
      percentile(physicsCpu, 50) > 0 ? percentile(controllerCpu, 50) / percentile(physicsCpu, 50) : 0;
  std::printf("  controller / physics, cpu p50: %.3f\n", cpuRatio);
  std::printf("  deadline misses (> %.0f us): %zu in wall time (must be 0), %td in cpu time; ticks held: %llu\n",
              kDeadlineMicroseconds, misses, cpuMisses, static_cast<unsigned long long>(run.heldTicks));
  std::printf("  waist tilt from the vertical, largest: %.2f deg\n", run.waistTilt * 180 / M_PI);
  if (run.wristError >= 0) {
    std::printf("  right wrist 3 s after the push: %.2f mm from its target (the task asks < 10 mm)\n",
                run.wristError * 1e3);
  }
  return misses;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  if (seconds < 4.0) {
    std::fprintf(stderr, "usage: bench_bridge [SECONDS >= 4]\n");
    return 2;
  }
  std::printf("bench_bridge: machine load (1 min) %s on %u cores\n", loadAverage().c_str(),
              std::max(1u, std::thread::hardware_concurrency()));
  const RunFigures standing = runStanding(seconds, false);
  std::size_t misses = report("standing", seconds, standing);
  misses += report("standing, right-wrist task pushed at 0.5 s", seconds, runStanding(seconds, true));
  // The same standing run with engine.profile on: its cost beside the run above.
  const RunFigures profiled = runStanding(seconds, false, true);
  misses += report("standing, engine.profile on", seconds, profiled);
  const double plain = percentile(standing.controllerCpuMicroseconds, 50);
  const double withProfile = percentile(profiled.controllerCpuMicroseconds, 50);
  std::printf("  controller cpu p50 with the profile on / off: %.1f / %.1f us = %.3f (the goal: under 1.02)\n",
              withProfile, plain, plain > 0 ? withProfile / plain : 0.0);
  std::printf("%s", profiled.profile.c_str());
  return misses == 0 ? 0 : 1;
}
