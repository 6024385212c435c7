// sot_model on HRP-2 beside KDL doing the same work, in the same run (docs/benchmarks.md).
// Every compared pair starts from the joint positions, so both sides include their forward
// kinematics. KDL has no free-flyer: its tree is fixed at the base, so its inertia matrix is
// 30 × 30 and its RNEA 30 joints. Its CoM and inertia matrix are composed from the calls it has
// (kdl_tree_from_model.hh, checked against sot's by tests/unit/model/kdl_comparison_test.cc).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>

#include <cstdio>
#include <kdl/jacobian.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <map>
#include <utility>
#include <memory>

#include "hrp2_fixture.hh"
#include "kdl_tree_from_model.hh"
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/inverse_dynamics.hh>
#include <sot/model/joint_space_inertia.hh>
#include <sot/solver/tree_cholesky.hh>
#include <sot/solver/upper_cholesky.hh>

namespace {

using namespace sot::model;

const char* const kLimbEnds[] = {"RLEG_LINK5", "LLEG_LINK5", "RARM_LINK6", "LARM_LINK6"};

struct Fixture {
  Fixture()
      : model(test::hrp2()),
        data(model),
        q(test::randomConfiguration(1)),
        qdot(test::randomVector(36, 2)),
        qddot(test::randomVector(36, 3)),
        J(6, model.nv) {
    forwardKinematics(model, data, q);
    kdl = test::kdlTreeFromModel(model, data.bodyPlacements[0]);
    const unsigned n = kdl.tree.getNrOfJoints();
    kdlQ = KDL::JntArray(n);
    kdlQdot = KDL::JntArray(n);
    kdlQddot = KDL::JntArray(n);
    kdlTorques = KDL::JntArray(n);
    for (std::size_t b = 1; b < model.bodies.size(); ++b) {
      const unsigned k = GetTreeElementQNr(kdl.tree.getSegments().at(kdl.segmentOfBody[b]));
      kdlQ(k) = q[model.bodies[b].velocityIndex];
      kdlQdot(k) = qdot[model.bodies[b].velocityIndex];
      kdlQddot(k) = qddot[model.bodies[b].velocityIndex];
    }
    fk = std::make_unique<KDL::TreeFkSolverPos_recursive>(kdl.tree);
    jac = std::make_unique<KDL::TreeJntToJacSolver>(kdl.tree);
    id = std::make_unique<KDL::TreeIdSolver_RNE>(kdl.tree, KDL::Vector(0, 0, -9.81));
    kdlCom = std::make_unique<test::KdlCenterOfMass>(kdl);
    kdlInertia = std::make_unique<test::KdlJointSpaceInertia>(kdl.tree);
    kdlJacobian = KDL::Jacobian(n);
    for (const char* end : kLimbEnds) limbEnds.push_back(model.frameIndex(end));
  }

  const Model& model;
  Data data;
  Eigen::VectorXd q, qdot, qddot;
  Matrix6X J;
  std::vector<int> limbEnds;
  test::KdlRobot kdl;
  KDL::JntArray kdlQ, kdlQdot, kdlQddot, kdlTorques;
  KDL::Jacobian kdlJacobian;
  std::unique_ptr<KDL::TreeFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::TreeJntToJacSolver> jac;
  std::unique_ptr<KDL::TreeIdSolver_RNE> id;
  std::unique_ptr<test::KdlCenterOfMass> kdlCom;
  std::unique_ptr<test::KdlJointSpaceInertia> kdlInertia;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void ForwardKinematics_sot(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    forwardKinematics(f.model, f.data, f.q);
    benchmark::DoNotOptimize(f.data.framePlacements.back());
  }
}

void ForwardKinematics_kdl(benchmark::State& state) {
  Fixture& f = fixture();
  KDL::Frame frame;
  for (auto _ : state) {
    for (const std::string& segment : f.kdl.segmentOfBody) {
      f.fk->JntToCart(f.kdlQ, frame, segment);
      benchmark::DoNotOptimize(frame);
    }
  }
}

void LimbJacobians_sot(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    forwardKinematics(f.model, f.data, f.q);
    for (int frame : f.limbEnds) {
      frameJacobian(f.model, f.data, frame, ReferenceFrame::World, f.J);
      benchmark::DoNotOptimize(f.J.data());
    }
  }
}

// The Dynamic entity runs the kinematics once per tick for all its operational points. KDL has
// no counterpart: its JntToJac always redoes the chain's kinematics.
void LimbJacobiansAfterKinematics_sot(benchmark::State& state) {
  Fixture& f = fixture();
  forwardKinematics(f.model, f.data, f.q);
  for (auto _ : state) {
    for (int frame : f.limbEnds) {
      frameJacobian(f.model, f.data, frame, ReferenceFrame::World, f.J);
      benchmark::DoNotOptimize(f.J.data());
    }
  }
}

void LimbJacobians_kdl(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    for (const char* end : kLimbEnds) {
      f.jac->JntToJac(f.kdlQ, f.kdlJacobian, end);
      benchmark::DoNotOptimize(f.kdlJacobian.data.data());
    }
  }
}

void ComAndJacobian_sot(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    forwardKinematics(f.model, f.data, f.q);
    benchmark::DoNotOptimize(centerOfMassJacobian(f.model, f.data).data());
  }
}

void ComAndJacobian_kdl(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    f.kdlCom->compute(f.kdlQ);
    benchmark::DoNotOptimize(f.kdlCom->com().data());
    benchmark::DoNotOptimize(f.kdlCom->jacobian().data());
  }
}

void JointSpaceInertia_sot(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(jointSpaceInertia(f.model, f.data, f.q).data());
}

void JointSpaceInertia_kdl(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.kdlInertia->compute(f.kdlQ).data());
}

void InverseDynamics_sot(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(inverseDynamics(f.model, f.data, f.q, f.qdot, f.qddot).data());
}

void InverseDynamics_kdl(benchmark::State& state) {
  Fixture& f = fixture();
  const KDL::WrenchMap noExternalForce;
  for (auto _ : state) {
    f.id->CartToJnt(f.kdlQ, f.kdlQdot, f.kdlQddot, noExternalForce, f.kdlTorques);
    benchmark::DoNotOptimize(f.kdlTorques.data.data());
  }
}

// A's factor, A = U Uᵀ (dyn.inertiaCholesky): by the tree, by the envelope, and densely. `factor`
// maps (A, U) to what keeps its result from being optimised away.
template <typename Factor> void timeInertiaFactor(benchmark::State& state, Factor&& factor) {
  Fixture& f = fixture();
  const Eigen::MatrixXd A = jointSpaceInertia(f.model, f.data, f.q);
  Eigen::MatrixXd upper(A.rows(), A.cols());
  for (auto _ : state) {
    benchmark::DoNotOptimize(factor(A, upper));
    benchmark::ClobberMemory();
  }
}

void InertiaFactor_tree(benchmark::State& state) {
  sot::solver::TreeCholesky cholesky;
  cholesky.setTree(inertiaTree(fixture().model));
  timeInertiaFactor(state, [&](const Eigen::MatrixXd& A, Eigen::MatrixXd& U) { return cholesky.compute(A, U); });
}

void InertiaFactor_envelope(benchmark::State& state) {
  sot::solver::UpperCholesky cholesky;
  timeInertiaFactor(state, [&](const Eigen::MatrixXd& A, Eigen::MatrixXd& U) { return cholesky.compute(A, U); });
}

void InertiaFactor_dense(benchmark::State& state) {
  Eigen::LLT<Eigen::MatrixXd> cholesky(fixture().model.nv);
  timeInertiaFactor(state, [&](const Eigen::MatrixXd& A, Eigen::MatrixXd&) {
    cholesky.compute(A);
    return cholesky.matrixLLT().data();
  });
}

BENCHMARK(InertiaFactor_tree);
BENCHMARK(InertiaFactor_envelope);
BENCHMARK(InertiaFactor_dense);
BENCHMARK(ForwardKinematics_sot);
BENCHMARK(ForwardKinematics_kdl);
BENCHMARK(LimbJacobians_sot);
BENCHMARK(LimbJacobiansAfterKinematics_sot);
BENCHMARK(LimbJacobians_kdl);
BENCHMARK(ComAndJacobian_sot);
BENCHMARK(ComAndJacobian_kdl);
BENCHMARK(JointSpaceInertia_sot);
BENCHMARK(JointSpaceInertia_kdl);
BENCHMARK(InverseDynamics_sot);
BENCHMARK(InverseDynamics_kdl);

// Keeps each run's CPU time per iteration for the summary (CPU rather than wall time: the
// build machine is shared, and a preempted iteration would count the other processes).
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration) nanoseconds[run.benchmark_name()] = run.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> nanoseconds;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  struct Row {
    const char* label;
    std::string sot, kdl;  // benchmark names; no KDL name: KDL has no such call
  };
  const Row rows[] = {
      {"FK: every body's placement", "ForwardKinematics_sot", "ForwardKinematics_kdl"},
      {"4 limb Jacobians, FK included", "LimbJacobians_sot", "LimbJacobians_kdl"},
      {"4 limb Jacobians after FK (KDL has none)", "LimbJacobiansAfterKinematics_sot", ""},
      {"CoM + Jcom, FK included", "ComAndJacobian_sot", "ComAndJacobian_kdl"},
      {"inertia matrix, FK included", "JointSpaceInertia_sot", "JointSpaceInertia_kdl"},
      {"RNEA, FK included", "InverseDynamics_sot", "InverseDynamics_kdl"},
  };
  std::printf(
      "\nCPU time per call on HRP-2, measured in this run: sot with the free flyer (36 DoF),\n"
      "KDL with the base fixed (30 joints; inertia matrix from 30 RNEA calls, KDL having no CRBA)\n"
      "%-40s %10s %10s %10s\n",
      "what is timed", "sot (us)", "KDL (us)", "KDL / sot");
  for (const Row& row : rows) {
    const auto sot = reporter.nanoseconds.find(row.sot);
    if (sot == reporter.nanoseconds.end()) continue;
    const auto kdl = reporter.nanoseconds.find(row.kdl);
    if (kdl == reporter.nanoseconds.end()) {
      std::printf("%-40s %10.3f %10s %10s\n", row.label, sot->second / 1e3, "-", "-");
    } else {
      std::printf("%-40s %10.3f %10.3f %9.1fx\n", row.label, sot->second / 1e3, kdl->second / 1e3,
                  kdl->second / sot->second);
    }
  }
  const auto factor = [&](const char* name) {
    const auto found = reporter.nanoseconds.find(name);
    return found == reporter.nanoseconds.end() ? 0.0 : found->second / 1e3;
  };
  const double tree = factor("InertiaFactor_tree");
  if (tree > 0) {
    std::printf("the factor of the inertia matrix, A = U U' (36 x 36), measured in this run:\n");
    std::printf("%-40s %10.3f\n", "  by the tree (dyn.inertiaCholesky)", tree);
    for (const auto& [label, name] : {std::pair{"  by the envelope (UpperCholesky)", "InertiaFactor_envelope"},
                                      std::pair{"  dense (Eigen's LLT)", "InertiaFactor_dense"}}) {
      const double other = factor(name);
      if (other > 0) std::printf("%-40s %10.3f %9.1fx the tree's\n", label, other, other / tree);
    }
  }
  std::printf(
      "goal, quoted (not measured here): Pinocchio 3.7 on this kind of machine (same URDF, -O3):\n"
      "  FK 1.14 us, CoM + Jcom 2.05, CRBA 2.53, RNEA 3.90\n");
  benchmark::Shutdown();
  return 0;
}
