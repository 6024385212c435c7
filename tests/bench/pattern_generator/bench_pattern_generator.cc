// Cost per control tick of the walking pattern generator: preview control, whole-body IK
// (closed-form legs inside a quasi-Newton loop on the waist), the multibody ZMP of the result,
// and a whole walk sample by sample, beside a plain Newton IK on the model's Jacobians solving
// the same references in the same run. The earlier prototype's preview + IK per tick
// (docs/walking.md) was not measured here: the summary quotes it as a goal.
#include <sot/pattern_generator/velocity_steps.hh>
#include <sot/pattern_generator/walk_generator.hh>

#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/load_urdf.hh>
#include <sot/model/model_path.hh>
#include <sot/model/zmp.hh>

#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <cstdio>
#include <map>
#include <string>

namespace sot::pattern_generator {
namespace {

Eigen::VectorXd halfSitting() {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(36);
  const double leg[6] = {0, 0, -0.453786, 0.872665, -0.418879, 0};
  const double arm[7] = {0.261799, -0.17453, 0, -0.523599, 0, 0, 0.1};
  for (int i = 0; i < 6; ++i) q[6 + i] = q[12 + i] = leg[i];
  for (int i = 0; i < 7; ++i) q[22 + i] = q[29 + i] = arm[i];
  q[30] = 0.17453;
  q[2] = 0.6487;
  return q;
}

std::vector<RelativeStep> sixSteps() {
  std::vector<RelativeStep> steps{{0, -0.095, 0}};
  for (int i = 0; i < 6; ++i) steps.push_back({0.2, i % 2 == 0 ? 0.19 : -0.19, 0});
  return steps;
}

const model::Model& hrp2() {
  static const model::Model model = model::loadUrdf(model::findModel("hrp2"));
  return model;
}

// The references of a 6 × 0.2 m walk, and the whole-body states that realise them.
struct Walk {
  std::vector<Eigen::Vector3d> com;
  std::vector<AnklePose> right, left;
  std::vector<Eigen::VectorXd> q;
};

const Walk& referenceWalk() {
  static const Walk walk = [] {
    WalkGenerator generator(hrp2());
    generator.start(halfSitting(), sixSteps(), WalkParameters{});
    Walk w;
    for (int k = 0; k < generator.length(); ++k) {
      const WalkSample& s = generator.sample(k);
      w.com.push_back(s.com);
      w.right.push_back(s.right);
      w.left.push_back(s.left);
      w.q.push_back(s.q);
    }
    return w;
  }();
  return walk;
}

void BM_PreviewControlBothAxes(benchmark::State& state) {
  const PreviewController controller(PreviewController::Parameters{});
  PreviewController::AxisState x, y;
  std::vector<double> reference(321);
  for (int j = 0; j <= 320; ++j) reference[j] = 0.001 * j;
  for (auto _ : state) {
    controller.step(x, [&](int j) { return reference[j]; });
    controller.step(y, [&](int j) { return -reference[j]; });
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(y);
  }
}
BENCHMARK(BM_PreviewControlBothAxes);

void BM_WholeBodyIk(benchmark::State& state) {
  const Walk& walk = referenceWalk();
  WholeBodyIk ik(hrp2());
  ik.setPosture(halfSitting());
  Eigen::VectorXd q = walk.q[0];
  std::size_t k = 0;
  long iterations = 0;
  for (auto _ : state) {
    if (k > 0) q.head<3>() += walk.com[k] - walk.com[k - 1];  // the generator's warm start
    const WholeBodyIk::Result r =
        ik.solve(walk.com[k], 0.5 * (walk.right[k].yaw + walk.left[k].yaw),
                 WalkGenerator::ankleTransform(walk.right[k]), WalkGenerator::ankleTransform(walk.left[k]), q);
    iterations += r.iterations;
    k = (k + 1) % walk.com.size();
    if (k == 0) q = walk.q[0];
  }
  state.counters["waist_iterations"] = benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_WholeBodyIk);

// Reference: Newton's method on the 15 unknowns (waist position, 12 leg joints) for the 15
// equations (two ankle poses, the CoM), with the model's frame and CoM Jacobians.
void BM_NewtonIkReference(benchmark::State& state) {
  const model::Model& model = hrp2();
  model::Data data(model);
  const Walk& walk = referenceWalk();
  const int rightFrame = model.frameIndex("RLEG_LINK5"), leftFrame = model.frameIndex("LLEG_LINK5");
  model::Matrix6X J(6, model.nv);
  Eigen::Matrix<double, 15, 15> A;
  Eigen::Matrix<double, 15, 1> e;
  int columns[15] = {0, 1, 2};
  for (int i = 0; i < 12; ++i) columns[3 + i] = 6 + i;
  Eigen::VectorXd q = walk.q[0];
  std::size_t k = 0;
  long iterations = 0;
  for (auto _ : state) {
    q.segment<3>(3) << 0, 0, walk.q[k][5];
    for (int iteration = 0; iteration < 20; ++iteration) {
      model::forwardKinematics(model, data, q);
      const model::Matrix3X& Jcom = model::centerOfMassJacobian(model, data);
      int row = 0;
      for (const auto& [frame, target] : {std::pair{rightFrame, &walk.right[k]}, std::pair{leftFrame, &walk.left[k]}}) {
        const Eigen::Isometry3d goal = WalkGenerator::ankleTransform(*target);
        const Eigen::Isometry3d& now = data.framePlacements[frame];
        e.segment<3>(row) = goal.translation() - now.translation();
        const Eigen::AngleAxisd turn(goal.linear() * now.linear().transpose());
        e.segment<3>(row + 3) = turn.angle() * turn.axis();
        model::frameJacobian(model, data, frame, model::ReferenceFrame::World, J);
        for (int c = 0; c < 15; ++c) A.block<6, 1>(row, c) = J.col(columns[c]);
        row += 6;
      }
      e.tail<3>() = walk.com[k] - data.com;
      for (int c = 0; c < 15; ++c) A.block<3, 1>(12, c) = Jcom.col(columns[c]);
      ++iterations;
      if (e.norm() < 1e-9) break;
      const Eigen::Matrix<double, 15, 1> step = A.partialPivLu().solve(e);
      for (int c = 0; c < 15; ++c) q[columns[c]] += step[c];
    }
    k = (k + 1) % walk.com.size();
    if (k == 0) q = walk.q[0];
  }
  state.counters["newton_iterations"] = benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_NewtonIkReference);

void BM_MultibodyZmp(benchmark::State& state) {
  const model::Model& model = hrp2();
  model::Data data(model);
  const Walk& walk = referenceWalk();
  const double T = 0.005;
  std::size_t k = 1;
  for (auto _ : state) {
    const Eigen::VectorXd v = (walk.q[k + 1] - walk.q[k - 1]) / (2 * T);
    const Eigen::VectorXd a = (walk.q[k + 1] - 2 * walk.q[k] + walk.q[k - 1]) / (T * T);
    benchmark::DoNotOptimize(model::zmp(model, data, walk.q[k], v, a));
    k = k + 2 < walk.q.size() ? k + 1 : 1;
  }
}
BENCHMARK(BM_MultibodyZmp);

// A whole walk, per tick: every sample of every pass (preview, IK, multibody ZMP).
void BM_WalkPerTick(benchmark::State& state) {
  WalkGenerator generator(hrp2());
  WalkParameters parameters;
  parameters.zmpCorrectionPasses = static_cast<int>(state.range(0));
  long samples = 0;
  for (auto _ : state) {
    generator.start(halfSitting(), sixSteps(), parameters);
    for (int k = 0; k < generator.length(); ++k) benchmark::DoNotOptimize(generator.sample(k).q.data());
    samples += generator.length();
  }
  state.counters["ticks"] = benchmark::Counter(double(samples), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_WalkPerTick)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

// The same number of ticks walked on line (`:velocity`): the steps not begun chosen again from
// the velocity at each swing's start (0.2 m/s forward, then 10 °/s of turn added, alternately),
// three steps ahead; the walk's length grows as it goes, as an on-line walk's does.
void BM_OnlineWalkPerTick(benchmark::State& state) {
  WalkGenerator generator(hrp2());
  const WalkParameters parameters;
  const double stepPeriod = parameters.timing.singleSupport + parameters.timing.doubleSupport;
  generator.start(halfSitting(), sixSteps(), parameters);
  const int ticks = generator.length();
  const WalkVelocity velocities[2] = {{0.2, 0, 0}, {0.2, 0, 10}};
  long samples = 0;
  for (auto _ : state) {
    std::vector<RelativeStep> steps{sixSteps()[0]};
    const std::vector<RelativeStep> ahead = stepsFor(velocities[0], Foot::Right, 3, stepPeriod, parameters.limits);
    steps.insert(steps.end(), ahead.begin(), ahead.end());
    generator.start(halfSitting(), steps, parameters);
    int decided = 0;
    for (int k = 0; k < ticks; ++k) {
      const int begun = generator.stepsBegun(k);
      if (begun > decided) {
        decided = begun;
        const Foot support = generator.schedule().footprints()[begun].foot;
        generator.replaceSteps(k, stepsFor(velocities[begun % 2], support, 3, stepPeriod, parameters.limits));
      }
      benchmark::DoNotOptimize(generator.sample(k).q.data());
    }
    samples += ticks;
  }
  state.counters["ticks"] = benchmark::Counter(double(samples), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_OnlineWalkPerTick)->Unit(benchmark::kMillisecond);

// Keeps each run's CPU time per iteration (µs) and its counters for the summary.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  struct Figures {
    double cpuMicroseconds;
    benchmark::UserCounters counters;
  };

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      const double microseconds = run.GetAdjustedCPUTime() * 1e6 / benchmark::GetTimeUnitMultiplier(run.time_unit);
      figures[run.benchmark_name()] = {microseconds, run.counters};
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, Figures> figures;
};

void printSummary(const std::map<std::string, RecordingReporter::Figures>& figures) {
  const auto figure = [&](const std::string& name) {
    const auto found = figures.find(name);
    return found == figures.end() ? nullptr : &found->second;
  };
  const auto* preview = figure("BM_PreviewControlBothAxes");
  const auto* ik = figure("BM_WholeBodyIk");
  const auto* newton = figure("BM_NewtonIkReference");
  const auto* zmp = figure("BM_MultibodyZmp");
  std::printf("\nCPU time per control tick, measured in this run\n");
  if (preview) std::printf("  %-36s %8.2f us\n", "preview control, x and y", preview->cpuMicroseconds);
  if (ik) {
    std::printf("  %-36s %8.2f us  (%.2f waist iterations)\n", "whole-body IK", ik->cpuMicroseconds,
                double(ik->counters.at("waist_iterations")));
  }
  if (preview && ik) {
    std::printf("  %-36s %8.2f us\n", "preview + whole-body IK", preview->cpuMicroseconds + ik->cpuMicroseconds);
  }
  if (newton && ik) {
    std::printf("  %-36s %8.2f us  (%.2f iterations), %.1fx the whole-body IK\n", "Newton IK, same references",
                newton->cpuMicroseconds, double(newton->counters.at("newton_iterations")),
                newton->cpuMicroseconds / ik->cpuMicroseconds);
  }
  if (zmp) std::printf("  %-36s %8.2f us\n", "multibody ZMP", zmp->cpuMicroseconds);
  for (const std::string passes : {"0", "2"}) {
    const auto* walk = figure("BM_WalkPerTick/" + passes);
    if (!walk) continue;
    const double ticks = walk->counters.at("ticks");
    const std::string label = "whole walk, " + passes + " ZMP correction passes";
    std::printf("  %-36s %8.2f us per tick (%.0f ticks)\n", label.c_str(), walk->cpuMicroseconds / ticks, ticks);
  }
  const auto* planned = figure("BM_WalkPerTick/0");
  if (const auto* online = figure("BM_OnlineWalkPerTick"); online && planned) {
    const double perTick = online->cpuMicroseconds / online->counters.at("ticks");
    std::printf("  %-36s %8.2f us per tick, %.2fx the planned walk's\n", "on-line walk (:velocity), 0 passes", perTick,
                perTick / (planned->cpuMicroseconds / planned->counters.at("ticks")));
  }
  std::printf(
      "goal, quoted (not measured here): preview + whole-body IK about 25 us per tick, measured by an\n"
      "  earlier prototype on this kind of machine (docs/walking.md)\n");
}

}  // namespace
}  // namespace sot::pattern_generator

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  sot::pattern_generator::RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  sot::pattern_generator::printSummary(reporter.figures);
  benchmark::Shutdown();
  return 0;
}
