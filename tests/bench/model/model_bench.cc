// sot_model on HRP-2 beside KDL doing the same work, in the same run (DESIGN.md §10).
// KDL has no free-flyer: its tree is fixed at the base, so its inertia matrix is 30 × 30
// (built from 30 inverse-dynamics calls, KDL having no tree CRBA) and its RNEA 30 joints.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <kdl/jacobian.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <map>
#include <memory>

#include "hrp2_fixture.hh"
#include "kdl_tree_from_model.hh"
#include "sot/model/center_of_mass.hh"
#include "sot/model/forward_kinematics.hh"
#include "sot/model/frame_jacobian.hh"
#include "sot/model/inverse_dynamics.hh"
#include "sot/model/joint_space_inertia.hh"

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
    idNoGravity = std::make_unique<KDL::TreeIdSolver_RNE>(kdl.tree, KDL::Vector::Zero());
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
  std::unique_ptr<KDL::TreeIdSolver_RNE> id, idNoGravity;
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

// The Dynamic entity runs the kinematics once per tick for all its operational points.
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

// KDL has no CoM: every body's placement and Jacobian at its CoM, weighted by its mass.
void ComAndJacobian_kdl(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jcom(3, f.kdlQ.rows());
  KDL::Frame frame;
  for (auto _ : state) {
    KDL::Vector com = KDL::Vector::Zero();
    Jcom.setZero();
    for (std::size_t b = 0; b < f.model.bodies.size(); ++b) {
      const Body& body = f.model.bodies[b];
      f.fk->JntToCart(f.kdlQ, frame, f.kdl.segmentOfBody[b]);
      const KDL::Vector bodyCom = frame * KDL::Vector(body.com.x(), body.com.y(), body.com.z());
      com += body.mass * bodyCom;
      f.jac->JntToJac(f.kdlQ, f.kdlJacobian, f.kdl.segmentOfBody[b]);
      f.kdlJacobian.changeRefPoint(bodyCom - frame.p);
      Jcom += body.mass * f.kdlJacobian.data.topRows<3>();
    }
    benchmark::DoNotOptimize(com);
    benchmark::DoNotOptimize(Jcom.data());
  }
}

void JointSpaceInertia_sot(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(jointSpaceInertia(f.model, f.data, f.q).data());
}

void JointSpaceInertia_kdl(benchmark::State& state) {
  Fixture& f = fixture();
  const unsigned n = f.kdlQ.rows();
  KDL::JntArray zero(n), unit(n);
  Eigen::MatrixXd A(n, n);
  for (auto _ : state) {
    for (unsigned k = 0; k < n; ++k) {
      unit(k) = 1;
      f.idNoGravity->CartToJnt(f.kdlQ, zero, unit, KDL::WrenchMap(), f.kdlTorques);
      A.col(k) = f.kdlTorques.data;
      unit(k) = 0;
    }
    benchmark::DoNotOptimize(A.data());
  }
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
  // Pinocchio on a 36-DoF humanoid on this machine (given as orientation, not measured here).
  const std::vector<std::pair<std::string, double>> algorithms = {
      {"ForwardKinematics", 1.2}, {"LimbJacobians", 0},      {"LimbJacobiansAfterKinematics", 0},
      {"ComAndJacobian", 1.8},    {"JointSpaceInertia", 2.4}, {"InverseDynamics", 4.0}};
  std::printf("\nCPU time per call on HRP-2 (36 DoF)\n%-28s %10s %10s %10s %15s\n", "algorithm", "sot (us)",
              "KDL (us)", "KDL / sot", "Pinocchio (us)");
  for (const auto& [name, pinocchio] : algorithms) {
    const auto sot = reporter.nanoseconds.find(name + "_sot");
    const bool shared = name == "LimbJacobiansAfterKinematics";
    const auto kdl = reporter.nanoseconds.find(shared ? std::string("LimbJacobians_kdl") : name + "_kdl");
    if (sot == reporter.nanoseconds.end() || kdl == reporter.nanoseconds.end()) continue;
    char reference[16] = "-";
    if (pinocchio > 0) std::snprintf(reference, sizeof reference, "%.1f", pinocchio);
    std::printf("%-28s %10.3f %10.3f %9.1fx %15s\n", name.c_str(), sot->second / 1e3, kdl->second / 1e3,
                kdl->second / sot->second, reference);
  }
  benchmark::Shutdown();
  return 0;
}
