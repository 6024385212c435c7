// Simulated seconds per wall second (and per CPU second of this thread) for HRP-2 at 1 kHz
// physics with the 200 Hz controller bridge, beside the physics alone, in the same run: the
// converged contact solve (lcp), then Bullet's projected Gauss-Seidel at several iteration
// counts; with the standing and squat quality of each.
//   bench_simulator [SECONDS] [ITERATIONS...]     (defaults: 10 s; pgs at 50 20 15 10)
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include <sot/simulator/control_loop.hh>
#include <sot/simulator/controller_library.hh>
#include <sot/simulator/simulated_robot_io.hh>
#include <sot/simulator/simulation.hh>

namespace {

using namespace sot::simulator;

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct Speed {
  double wallRatio, cpuRatio;
};

struct Standing {
  double waistDrift, tilt, slide, forceError;
};

struct Squat {
  double trackingError, tilt, slide;
};

double tiltOf(const Simulation& sim) { return std::acos(std::clamp(sim.framePose("BODY").linear()(2, 2), -1.0, 1.0)); }

double slideOf(const Simulation& sim, const Eigen::Vector3d& right, const Eigen::Vector3d& left) {
  return std::max((sim.framePose("RLEG_SOLE").translation() - right).head<2>().norm(),
                  (sim.framePose("LLEG_SOLE").translation() - left).head<2>().norm());
}

template <typename Step> Speed timed(Simulation& sim, double seconds, Step&& step) {
  const auto wallStart = std::chrono::steady_clock::now();
  const double cpuStart = threadCpuSeconds();
  while (sim.time() < seconds - 1e-9) step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return {seconds / wall, seconds / (threadCpuSeconds() - cpuStart)};
}

// iterations 0: the lcp solver; otherwise pgs with that many.
Scene sceneWith(int iterations) {
  Scene scene = loadScene(SOT_DEFAULT_SCENE);
  scene.solver = iterations == 0 ? Scene::Solver::kLcp : Scene::Solver::kPgs;
  if (iterations > 0) scene.solverIterations = iterations;
  return scene;
}

Speed physicsAlone(int iterations, double seconds) {
  Simulation sim(sceneWith(iterations));
  return timed(sim, seconds, [&] { sim.stepControlPeriod(); });
}

Speed withController(int iterations, double seconds, Standing& standing) {
  Simulation sim(sceneWith(iterations));
  std::mutex mutex;
  SimulatedRobotIo io(sim, {});
  const ControllerLibrary library(SOT_HOLD_POSTURE_CONTROLLER);
  std::unique_ptr<Controller> controller = library.create(io);
  ControlLoop loop(sim, mutex, controller.get(), &io);
  const double waist = sim.framePose("BODY").translation().z();
  const Eigen::Vector3d right = sim.framePose("RLEG_SOLE").translation();
  const Eigen::Vector3d left = sim.framePose("LLEG_SOLE").translation();
  standing = {};
  loop.start();
  const Speed speed = timed(sim, seconds, [&] {
    loop.runPeriod();
    standing.tilt = std::max(standing.tilt, tiltOf(sim));
  });
  loop.stop();
  const double weight = sim.robot().totalMass() * Simulation::kGravity;
  const auto& f = sim.sensors().forceSensors;
  standing.waistDrift = std::abs(sim.framePose("BODY").translation().z() - waist);
  standing.slide = slideOf(sim, right, left);
  standing.forceError = std::abs(f[0][2] + f[1][2] - weight) / weight;
  return speed;
}

Squat squat(int iterations) {
  Simulation sim(sceneWith(iterations));
  const std::vector<double> start = sim.jointReferences();
  const Eigen::Vector3d right = sim.framePose("RLEG_SOLE").translation();
  const Eigen::Vector3d left = sim.framePose("LLEG_SOLE").translation();
  std::vector<double> reference = start;
  Squat result{};
  while (sim.time() < 2.0 - 1e-9) {
    const double knee = 0.3 * std::sin(std::numbers::pi * (sim.time() + Simulation::kControlPeriod));
    for (const char* leg : {"RLEG", "LLEG"}) {
      const std::string prefix(leg);
      for (const auto& [joint, share] : {std::pair{"_JOINT2", -0.5}, {"_JOINT3", 1.0}, {"_JOINT4", -0.5}}) {
        const int j = sim.robot().jointIndex(prefix + joint);
        reference[j] = start[j] + share * knee;
      }
    }
    sim.setJointReferences(reference);
    sim.stepControlPeriod();
    for (std::size_t j = 0; j < reference.size(); ++j) {
      result.trackingError = std::max(result.trackingError, std::abs(sim.sensors().jointPositions[j] - reference[j]));
    }
    result.tilt = std::max(result.tilt, tiltOf(sim));
  }
  result.slide = slideOf(sim, right, left);
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  std::vector<int> counts;
  for (int i = 2; i < argc; ++i) counts.push_back(std::atoi(argv[i]));
  if (counts.empty()) counts = {50, 20, 15, 10};
  counts.insert(counts.begin(), 0);
  std::printf(
      "HRP-2, 1 ms physics, 5 ms control, %.1f simulated s per run; ratios = simulated s per wall s (per CPU s)\n",
      seconds);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("%9s | %17s | %17s | %-44s | %s\n", "solver", "physics alone", "with controller",
              "standing (whole run): waist dz, tilt, slide, sum Fz error", "squat 2 s: max joint error, tilt, slide");
  for (const int iterations : counts) {
    const Speed alone = physicsAlone(iterations, seconds);
    Standing standing{};
    const Speed controlled = withController(iterations, seconds, standing);
    const Squat squatted = squat(iterations);
    std::printf(
        "%9s | %6.2fx (%6.2fx) | %6.2fx (%6.2fx) | %7.4f mm %7.4f deg %7.4f mm %6.3f%%     | %.5f rad %.4f deg %.4f "
        "mm\n",
        iterations == 0 ? "lcp" : ("pgs " + std::to_string(iterations)).c_str(), alone.wallRatio, alone.cpuRatio,
        controlled.wallRatio, controlled.cpuRatio, 1e3 * standing.waistDrift, standing.tilt * 180.0 / std::numbers::pi,
        1e3 * standing.slide, 100.0 * standing.forceError, squatted.trackingError,
        squatted.tilt * 180.0 / std::numbers::pi, 1e3 * squatted.slide);
  }
  if (std::FILE* load = std::fopen("/proc/loadavg", "r")) {
    double oneMinute = 0.0;
    if (std::fscanf(load, "%lf", &oneMinute) == 1) {
      std::printf("machine load average (1 min) at the end: %.2f (wall ratios suffer from it; CPU ratios less)\n",
                  oneMinute);
    }
    std::fclose(load);
  }
  std::printf(
      "requirements: >= 4x real time (aim 10x); standing: dz < 5 mm, tilt < 0.5 deg, slide < 1 mm, "
      "sum Fz within 2%%; squat: error < 0.01 rad\n");
  return 0;
}
