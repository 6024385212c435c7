#include "case_study_run.hh"

#include <sot/graph/engine.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/signal.hh>
#include <sot/openhrp/device.hh>
#include <sot/openhrp/sot_controller.hh>
#include <sot/planner/footstep_planner.hh>
#include <sot/simulator/control_loop.hh>
#include <sot/simulator/simulated_robot_io.hh>
#include <sot/simulator/simulation.hh>

#include <time.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <thread>

#include "source_tree.hh"

namespace sot::testing {
namespace {

using simulator::Simulation;

double processCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace

CaseStudyRun runCaseStudy(const CaseStudyOptions& options) {
  simulator::Scene scene = simulator::loadScene(test::sourceTreePath("simulator/scenes/case-study.scene"));
  if (options.adjust) options.adjust(scene);
  const double seconds = options.seconds;
  Simulation simulation(scene);
  simulator::SimulatedRobotIo io(simulation, {{"script", test::sourceTreePath("scripts/case-study.sot")}});
  openhrp::SotController controller(io);
  std::mutex mutex;
  simulator::ControlLoop loop(simulation, mutex, &controller, &io);
  // interact.sot takes 0.3-0.6 ms; on a machine loaded by other tests a preemption can stretch
  // it past the 3 ms a call may hold the loop. This harness drives the loop from its own thread:
  // what it measures is the robot, not that limit.
  controller.interpreter().setLoopHoldLimit(std::chrono::milliseconds(100));

  // What sot-decision is told in scripts/demo: the person at (1.2, 0) facing the robot, 0.5 m.
  const planner::Pose2d goal = planner::poseInFrontOf({1.2, 0.0, std::numbers::pi}, 0.5);
  const std::vector<planner::Step> steps = planner::planFootsteps({0, 0, 0}, goal, std::nullopt);
  const std::string stepseq = "pg.parsecmd :stepseq " + planner::stepseqArguments(steps);
  const auto walking = [&controller] {
    auto& inprocess =
        static_cast<graph::Output<graph::Vector>&>(controller.engine().pool().get("pg").signal("inprocess"));
    return std::string(inprocess(controller.engine().time())[0] != 0.0 ? "walking" : "standing");
  };

  CaseStudyRun run;
  const int periods = static_cast<int>(seconds / Simulation::kControlPeriod + 0.5);
  run.periods.reserve(static_cast<std::size_t>(periods));
  const auto profile = [&](std::vector<std::string> args) {
    return controller.engine().execute(
        [&] { return controller.engine().pool().get("engine").runCommand("profile", args); });
  };
  if (options.profile) profile({"on"});
  const auto wallStart = std::chrono::steady_clock::now();
  const double cpuStart = processCpuSeconds();
  auto deadline = wallStart;
  loop.start();
  std::optional<std::future<std::string>> sent, interaction;
  std::optional<std::future<std::string>> polled;
  double nextPoll = 0;
  for (int period = 0; period < periods; ++period) {
    const double t = simulation.time();
    if (!sent && options.walkStart >= 0 && t >= options.walkStart) {
      sent = controller.engine().post([&] { return controller.interpreter().runText(stepseq); });
      nextPoll = t + 1.0;
    }
    if (sent && !interaction && !polled && t >= nextPoll) {
      polled = controller.engine().post(walking);
      nextPoll += 1.0;
    }
    loop.runPeriod();
    if (options.periodSeconds > 0) {
      deadline += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(options.periodSeconds));
      std::this_thread::sleep_until(deadline);
    }
    if (options.afterPeriod) options.afterPeriod(controller.engine(), simulation.time());
    if (polled && polled->wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      if (polled->get() == "standing") {
        interaction = controller.engine().post(
            [&] { return controller.interpreter().runFile(test::sourceTreePath("scripts/interact.sot")); });
        run.switchTime = simulation.time();
      }
      polled.reset();
    }
    CaseStudyPeriod& row = run.periods.emplace_back();
    row.time = simulation.time();
    row.wrenches = simulation.sensors().forceSensors;
    const Eigen::Vector2d zmp = simulator::ankleLoad(simulation).centreOfPressure;
    row.zmp = {zmp.x(), zmp.y()};
    row.waist = simulation.sensors().basePose;
    const graph::Vector& measured = controller.device().robotState(controller.engine().time());
    for (int k = 0; k < 6; ++k) row.estimated[k] = measured[k];
    row.residual = simulation.contactSolve().residual;
    row.unconverged = simulation.contactSolve().unconverged;
    row.factorisations = simulation.contactSolve().factorisations;
    if (simulation.framePose("BODY").translation().z() < 0.5) run.fell = true;
  }
  loop.stop();
  if (options.profile) run.profile = profile({});
  const std::vector<float>& times = controller.periodTimes().microseconds;
  for (std::size_t i = 0; i < run.periods.size() && i < times.size(); ++i)
    run.periods[i].controllerMicroseconds = times[i];
  run.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  run.cpuSeconds = processCpuSeconds() - cpuStart;
  if (sent) sent->get();
  if (interaction) interaction->get();
  return run;
}

double sampleToSampleRms(const CaseStudyRun& run, int sensor, int axis, double from, double to) {
  double sum = 0;
  int count = 0;
  for (std::size_t i = 1; i < run.periods.size(); ++i) {
    const CaseStudyPeriod& a = run.periods[i - 1];
    if (a.time < from || a.time >= to) continue;
    const double change = run.periods[i].wrenches[sensor][axis] - a.wrenches[sensor][axis];
    sum += change * change;
    ++count;
  }
  if (count == 0) throw std::invalid_argument("no period in the interval");
  return std::sqrt(sum / count);
}

double zmpSwing(const CaseStudyRun& run, double from, double to, double window) {
  const auto half = static_cast<std::ptrdiff_t>(window / Simulation::kControlPeriod / 2 + 0.5);
  const auto n = static_cast<std::ptrdiff_t>(run.periods.size());
  double largest = 0;
  for (std::ptrdiff_t i = half; i + half < n; ++i) {
    if (run.periods[i].time < from || run.periods[i].time >= to) continue;
    std::array<double, 2> mean{};
    for (std::ptrdiff_t k = i - half; k <= i + half; ++k) {
      for (int a = 0; a < 2; ++a) mean[a] += run.periods[k].zmp[a] / static_cast<double>(2 * half + 1);
    }
    largest = std::max(largest, std::hypot(run.periods[i].zmp[0] - mean[0], run.periods[i].zmp[1] - mean[1]));
  }
  return largest;
}

}  // namespace sot::testing
