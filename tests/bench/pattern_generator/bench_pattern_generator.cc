// Cost per control tick of the walking pattern generator: preview control, whole-body IK
// (closed-form legs inside a quasi-Newton loop on the waist), the multibody ZMP of the result,
// and a whole walk sample by sample. References printed beside them: the prototype's 25 µs per
// tick for preview + IK (WALKING-NOTES.md) and a plain Newton IK on the model's Jacobians,
// solving the same references in the same binary.
#include "walk_generator.hh"

#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/load_urdf.hh>
#include <sot/model/zmp.hh>

#include <benchmark/benchmark.h>

#include <Eigen/LU>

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
  static const model::Model model = model::loadUrdf(SOT_HRP2_URDF);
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

void addReference(benchmark::State& state) {
  state.counters["prototype_us"] = 25.0;  // WALKING-NOTES.md: preview + IK per tick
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
        ik.solve(walk.com[k], 0.5 * (walk.right[k].yaw + walk.left[k].yaw), WalkGenerator::ankleTransform(walk.right[k]),
                 WalkGenerator::ankleTransform(walk.left[k]), q);
    iterations += r.iterations;
    k = (k + 1) % walk.com.size();
    if (k == 0) q = walk.q[0];
  }
  state.counters["waist_iterations"] = benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
  addReference(state);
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
  addReference(state);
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
  // Seconds per sample, scaled to microseconds.
  state.counters["us_per_tick"] =
      benchmark::Counter(double(samples) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  addReference(state);
}
BENCHMARK(BM_WalkPerTick)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sot::pattern_generator

BENCHMARK_MAIN();
