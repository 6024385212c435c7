// The SoT's control period over the case study (tests/common/case_study_run.hh: the demo's scene,
// scripts/case-study.sot, the planner's steps, scripts/interact.sot after the walk, in one
// process), input + control + output per 5 ms period, by phase: the walk (2-5 s: single and
// double support) and the interaction (from the switch + 0.3 s), hot (periods back to back,
// only the physics in between) and cold (each period lasting 5 ms of wall time, as on the robot,
// the rest slept), then cold again with the loop pinned to each CPU in turn. Beside them, the reference: the tick's
// main arithmetic called directly, with no graph, on the values the graph holds after each period (two more runs, hot
// and cold). Then the five costliest entities of a profiled hot run (engine.profile).
//   bench_case_study_tick [SECONDS]     (robot time, up to 600; default 12: the walk and 4 s of
//                                        interaction)
#include <sot/core/task/stack_of_tasks.hh>
#include <sot/force/admittance.hh>
#include <sot/force/task_force.hh>
#include <sot/graph/engine.hh>
#include <sot/graph/pool.hh>
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/joint_space_inertia.hh>
#include <sot/model/load_urdf.hh>
#include <sot/model/model_path.hh>
#include <sot/solver/hierarchical_solver.hh>
#include <sot/solver/tree_cholesky.hh>
#include <sot/solver/upper_profile.hh>

#include <sched.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "case_study_run.hh"

namespace {

using sot::testing::CaseStudyRun;
namespace graph = sot::graph;
namespace model = sot::model;
namespace solver = sot::solver;

// What the graph computes in a period, called directly on the inputs it used: dyn's kinematics
// with the Jacobians of the feet and wrists and the CoM's, and when the stack is weighted (the
// interaction), the inertia matrix, its factor and each TaskForce's J A⁻¹ Jᵀ and its check; then
// the SOT's solve of the stack's levels as the tasks computed them. Left out: the features' and
// tasks' own arithmetic (errors, gains, small), the device's integration, and pg's walk (its
// generator and inverse kinematics).
class Arithmetic {
 public:
  Arithmetic() : model_(model::loadUrdf(model::findModel("hrp2"))), kinematics_(model_) {
    const auto frameOfJoint = [&](int rank) {
      return model_.frameIndex(model_.bodies[static_cast<std::size_t>(model_.bodyOfJoint(rank))].name);
    };
    frames_ = {frameOfJoint(6), frameOfJoint(12), model_.frameIndex("RARM_FORCE_SENSOR"),
               model_.frameIndex("LARM_FORCE_SENSOR")};
    jacobian_.setZero(6, model_.nv);
    cholesky_.setTree(model::inertiaTree(model_));  // as dyn's
    solver_.setReportsRates(false);                 // as the SOT entity's
  }

  // The period's arithmetic, in microseconds of wall time.
  double time(graph::Engine& engine) {
    gather(engine);
    const auto start = std::chrono::steady_clock::now();
    model::forwardKinematics(model_, kinematics_, q_);
    for (const int frame : frames_)
      model::frameJacobian(model_, kinematics_, frame, model::ReferenceFrame::Local, jacobian_);
    model::centerOfMass(model_, kinematics_);
    model::centerOfMassJacobian(model_, kinematics_);
    if (weighted_) {
      model::jointSpaceInertiaAfterKinematics(model_, kinematics_, inertia_);
      cholesky_.compute(inertia_, upper_);
      for (const graph::Matrix* J : forceJacobians_) {
        profile_.find(upper_);
        overFactor_ = *J;
        profile_.solveTransposedOnTheRight(upper_, overFactor_);
        inverseLambda_.noalias() = overFactor_ * overFactor_.transpose();
        double ratio = 0;
        sot::force::eigenvalueRatioUnder(inverseLambda_, sot::force::TaskForce::kSingularEigenvalueRatio, ratio);
        ratios_ += ratio;
      }
      solver_.solveFactored(levels_, damping_, upper_);
    } else {
      solver_.solve(levels_, damping_);
    }
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  }

 private:
  void gather(graph::Engine& engine) {
    graph::Pool& pool = engine.pool();
    const graph::Time t = engine.time();
    q_ = std::get<graph::Vector>(pool.signal("OpenHRP.state").read(t));
    damping_ = std::get<double>(pool.signal("sot.damping").read(t));
    weighted_ = std::get<graph::Matrix>(pool.signal("sot.weightCholesky").read(t)).size() > 0;
    levels_.clear();
    forceJacobians_.clear();
    int rows = 0;
    for (sot::core::Task* task : dynamic_cast<sot::core::StackOfTasks&>(pool.get("sot")).tasks()) {
      const graph::Matrix& J = task->jacobian.cached();
      if (J.rows() == 0) continue;
      levels_.push_back(solver::TaskLevel{J, task->task.cached()});
      rows = std::max(rows, static_cast<int>(J.rows()));
      if (dynamic_cast<sot::force::TaskForce*>(task)) forceJacobians_.push_back(&J);
    }
    solver_.reserve(model_.nv, rows, static_cast<int>(levels_.size()));
  }

  model::Model model_;
  model::Data kinematics_;
  std::array<int, 4> frames_{};
  model::Matrix6X jacobian_;
  graph::Vector q_;
  double damping_ = 0;
  bool weighted_ = false;
  std::vector<solver::TaskLevel> levels_;
  std::vector<const graph::Matrix*> forceJacobians_;
  solver::HierarchicalSolver solver_;
  solver::TreeCholesky cholesky_;
  solver::UpperProfile profile_;
  Eigen::MatrixXd inertia_, upper_, overFactor_;
  Eigen::Matrix<double, 6, 6> inverseLambda_;
  double ratios_ = 0;  // read by nothing: what the checks compute
};

// The goal for the cold p99, quoted.
constexpr double kGoalMicroseconds = 50;

struct Percentiles {
  double p50 = 0, p90 = 0, p99 = 0, max = 0;
  std::size_t periods = 0;
  std::size_t overGoal = 0;  // periods longer than kGoalMicroseconds
};

Percentiles percentiles(std::vector<double> us) {
  Percentiles result;
  if (us.empty()) return result;
  std::sort(us.begin(), us.end());
  result.p50 = us[us.size() / 2];
  result.p90 = us[us.size() * 90 / 100];
  result.overGoal = static_cast<std::size_t>(us.end() - std::upper_bound(us.begin(), us.end(), kGoalMicroseconds));
  result.p99 = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  result.max = us.back();
  result.periods = us.size();
  return result;
}

Percentiles phase(const CaseStudyRun& run, double from, double to) {
  std::vector<double> us;
  for (const auto& p : run.periods) {
    if (p.time >= from && p.time < to) us.push_back(p.controllerMicroseconds);
  }
  return percentiles(std::move(us));
}

// A run of the case study whose periods are followed by the arithmetic alone: (time, µs) pairs.
struct ArithmeticRun {
  CaseStudyRun run;
  std::vector<std::pair<double, double>> times;
  Percentiles phase(double from, double to) const {
    std::vector<double> us;
    for (const auto& [time, microseconds] : times) {
      if (time >= from && time < to) us.push_back(microseconds);
    }
    return percentiles(std::move(us));
  }
};

ArithmeticRun runWithArithmetic(sot::testing::CaseStudyOptions options) {
  ArithmeticRun result;
  Arithmetic arithmetic;
  result.times.reserve(static_cast<std::size_t>(options.seconds / 0.005) + 1);
  options.afterPeriod = [&](graph::Engine& engine, double time) {
    result.times.emplace_back(time, arithmetic.time(engine));
  };
  result.run = sot::testing::runCaseStudy(options);
  return result;
}

// The CPUs this process may run on, the first kMaxPinnedCpus of them: each gets a cold run of its
// own, the loop's thread pinned there. Which CPU an unpinned run lands on, and the state the host
// keeps that CPU in, can decide its cold figures (docs/benchmarks.md).
constexpr int kMaxPinnedCpus = 4;

std::vector<int> allowedCpus() {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof mask, &mask) != 0) return cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE && static_cast<int>(cpus.size()) < kMaxPinnedCpus; ++cpu) {
    if (CPU_ISSET(cpu, &mask)) cpus.push_back(cpu);
  }
  return cpus;
}

// The run with the calling thread (the loop's) pinned to `cpu`, its affinity restored after.
std::optional<CaseStudyRun> runPinned(const sot::testing::CaseStudyOptions& options, int cpu) {
  cpu_set_t before;
  CPU_ZERO(&before);
  if (sched_getaffinity(0, sizeof before, &before) != 0) return std::nullopt;
  cpu_set_t only;
  CPU_ZERO(&only);
  CPU_SET(cpu, &only);
  if (sched_setaffinity(0, sizeof only, &only) != 0) return std::nullopt;
  CaseStudyRun run = sot::testing::runCaseStudy(options);
  sched_setaffinity(0, sizeof before, &before);
  return run;
}

constexpr const char* kUsage = "usage: bench_case_study_tick [SECONDS]  (robot time, 0 < SECONDS <= 600; default 12)\n";

// SECONDS as given, or a refusal: anything but one number in range.
std::optional<double> parseSeconds(int argc, char** argv) {
  if (argc == 1) return 12.0;
  if (argc > 2) return std::nullopt;
  char* end = nullptr;
  const double seconds = std::strtod(argv[1], &end);
  if (end == argv[1] || *end != '\0' || !(seconds > 0 && seconds <= 600)) return std::nullopt;
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s", kUsage);
    return 0;
  }
  const std::optional<double> parsed = parseSeconds(argc, argv);
  if (!parsed) {
    std::string given;
    for (int i = 1; i < argc; ++i) given += std::string(i > 1 ? " " : "") + "'" + argv[i] + "'";
    std::fprintf(stderr, "bench_case_study_tick: expected one number of seconds, got %s\n%s", given.c_str(), kUsage);
    return 2;
  }
  const double seconds = *parsed;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  sot::testing::CaseStudyOptions hot;
  hot.seconds = seconds;
  sot::testing::CaseStudyOptions cold = hot;
  cold.periodSeconds = 0.005;
  sot::testing::CaseStudyOptions profiled = hot;
  profiled.profile = true;
  const CaseStudyRun hotRun = sot::testing::runCaseStudy(hot);
  const CaseStudyRun coldRun = sot::testing::runCaseStudy(cold);
  const CaseStudyRun profiledRun = sot::testing::runCaseStudy(profiled);
  const ArithmeticRun hotArithmetic = runWithArithmetic(hot);
  const ArithmeticRun coldArithmetic = runWithArithmetic(cold);
  std::vector<std::pair<int, CaseStudyRun>> pinnedRuns;
  if (const std::vector<int> cpus = allowedCpus(); cpus.size() > 1) {
    for (const int cpu : cpus) {
      if (std::optional<CaseStudyRun> run = runPinned(cold, cpu)) pinnedRuns.emplace_back(cpu, std::move(*run));
    }
  }
  std::printf("the case study's control period, input + control + output, us (%.0f s of robot time)\n", seconds);
  std::printf("%-34s %9s %9s %9s %9s %8s %8s\n", "", "p50", "p90", "p99", "max", "periods", ">50us");
  const auto row = [](const char* what, const Percentiles& p) {
    std::printf("%-34s %9.1f %9.1f %9.1f %9.1f %8zu %8zu\n", what, p.p50, p.p90, p.p99, p.max, p.periods, p.overGoal);
  };
  row("walk 2-5 s, hot", phase(hotRun, 2, 5));
  row("walk 2-5 s, cold (5 ms periods)", phase(coldRun, 2, 5));
  // The interaction from 0.3 s after the switch, the stack settled on its new tasks; none in a run
  // too short to reach it.
  const auto interactionOf = [&](const CaseStudyRun& run) {
    return run.switchTime < 0 ? seconds : run.switchTime + 0.3;
  };
  const Percentiles interactionTickHot = phase(hotRun, interactionOf(hotRun), seconds);
  row("interaction, hot", interactionTickHot);
  row("interaction, cold (5 ms periods)", phase(coldRun, interactionOf(coldRun), seconds));
  row("profiled run, whole (hot)", phase(profiledRun, 0, seconds));
  if (!pinnedRuns.empty()) std::printf("the cold run again, the loop pinned to each CPU in turn (one run each)\n");
  for (const auto& [cpu, run] : pinnedRuns) {
    const std::string walk = "walk 2-5 s, cold, CPU " + std::to_string(cpu);
    const std::string interaction = "interaction, cold, CPU " + std::to_string(cpu);
    row(walk.c_str(), phase(run, 2, 5));
    row(interaction.c_str(), phase(run, interactionOf(run), seconds));
  }
  std::printf("reference: the same periods' main arithmetic called directly, no graph (two more runs)\n");
  row("walk 2-5 s, arithmetic, hot", hotArithmetic.phase(2, 5));
  row("walk 2-5 s, arithmetic, cold", coldArithmetic.phase(2, 5));
  const Percentiles interactionHot = hotArithmetic.phase(interactionOf(hotArithmetic.run), seconds);
  row("interaction, arithmetic, hot", interactionHot);
  row("interaction, arithmetic, cold", coldArithmetic.phase(interactionOf(coldArithmetic.run), seconds));
  std::printf("the walk's arithmetic leaves out pg's; the interaction's, what the features and tasks compute.\n");
  if (interactionTickHot.periods > 0 && interactionHot.periods > 0) {
    std::printf(
        "interaction, hot: the tick's p50 is %.2fx its arithmetic's (%.1f us of graph, entities' checks and copies)\n",
        interactionTickHot.p50 / interactionHot.p50, interactionTickHot.p50 - interactionHot.p50);
  } else {
    std::printf("no interaction in %.0f s: the walk ends near 8 s (try 12)\n", seconds);
  }
  std::printf("goal, quoted (issue 16, not measured): p99 <= %.0f us in both phases, cold (>50us: periods over it)\n",
              kGoalMicroseconds);
  std::printf("the five costliest entities of the profiled run (engine.profile, the last 1000 ticks):\n");
  std::istringstream table(profiledRun.profile);
  std::string line;
  for (int shown = 0; shown < 7 && std::getline(table, line); ++shown) std::printf("  %s\n", line.c_str());
  return 0;
}
