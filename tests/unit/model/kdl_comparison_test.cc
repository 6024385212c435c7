// sot_model against KDL (base fixed at the free-flyer's placement, joints only).
#include <gtest/gtest.h>

#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>

#include "hrp2_fixture.hh"
#include "kdl_tree_from_model.hh"
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/inverse_dynamics.hh>
#include <sot/model/joint_space_inertia.hh>

namespace sot::model {
namespace {

using test::hrp2;

class AgainstKdl : public ::testing::TestWithParam<unsigned> {
 protected:
  void SetUp() override {
    q = test::randomConfiguration(GetParam());
    forwardKinematics(model, data, q);
    robot = test::kdlTreeFromModel(model, data.bodyPlacements[0]);
    ASSERT_EQ(robot.tree.getNrOfJoints(), 30u);
    qKdl = toKdl(q);
  }

  // KDL's joint array from a state vector (its joint numbers follow the tree's q_nr).
  KDL::JntArray toKdl(const Eigen::VectorXd& state) const {
    KDL::JntArray out(robot.tree.getNrOfJoints());
    for (std::size_t b = 1; b < model.bodies.size(); ++b) {
      out(qNumber(b)) = state[model.bodies[b].velocityIndex];
    }
    return out;
  }

  unsigned qNumber(std::size_t body) const {
    return GetTreeElementQNr(robot.tree.getSegments().at(robot.segmentOfBody[body]));
  }

  const Model& model = hrp2();
  Data data{model};
  Eigen::VectorXd q;
  test::KdlRobot robot;
  KDL::JntArray qKdl;
};

TEST_P(AgainstKdl, ForwardKinematics) {
  KDL::TreeFkSolverPos_recursive solver(robot.tree);
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    KDL::Frame frame;
    ASSERT_GE(solver.JntToCart(qKdl, frame, robot.segmentOfBody[b]), 0);
    const Eigen::Isometry3d expected = test::fromKdl(frame);
    EXPECT_LT((data.bodyPlacements[b].matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-9)
        << model.bodies[b].name;
  }
}

TEST_P(AgainstKdl, Jacobians) {
  KDL::TreeJntToJacSolver solver(robot.tree);
  Matrix6X J(6, model.nv);
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    KDL::Jacobian expected(robot.tree.getNrOfJoints());
    ASSERT_GE(solver.JntToJac(qKdl, expected, robot.segmentOfBody[b]), 0);
    frameJacobian(model, data, model.frameIndex(model.bodies[b].name), ReferenceFrame::World, J);
    for (std::size_t c = 1; c < model.bodies.size(); ++c) {
      const int column = model.bodies[c].velocityIndex;
      EXPECT_LT((J.col(column) - expected.data.col(qNumber(c))).cwiseAbs().maxCoeff(), 1e-9)
          << model.bodies[b].name << " / " << model.bodies[c].name;
    }
  }
}

TEST_P(AgainstKdl, InverseDynamicsWithTheBaseAtRest) {
  Eigen::VectorXd qdot = test::randomVector(36, GetParam() + 50), qddot = test::randomVector(36, GetParam() + 60, 3.0);
  qdot.head<6>().setZero();
  qddot.head<6>().setZero();
  const Eigen::VectorXd tau = inverseDynamics(model, data, q, qdot, qddot);

  KDL::TreeIdSolver_RNE solver(robot.tree, KDL::Vector(0, 0, -9.81));
  KDL::JntArray expected(robot.tree.getNrOfJoints());
  ASSERT_GE(solver.CartToJnt(qKdl, toKdl(qdot), toKdl(qddot), KDL::WrenchMap(), expected), 0);
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    EXPECT_NEAR(tau[model.bodies[b].velocityIndex], expected(qNumber(b)), 1e-9) << model.bodies[b].name;
  }
}

// KdlCenterOfMass is bench_model's reference: the base being fixed in KDL, its Jacobian is
// sot's on the joint columns.
TEST_P(AgainstKdl, CenterOfMassAndItsJacobian) {
  test::KdlCenterOfMass expected(robot);
  expected.compute(qKdl);
  const Matrix3X& Jcom = centerOfMassJacobian(model, data);
  EXPECT_LT((data.com - expected.com()).cwiseAbs().maxCoeff(), 1e-10);
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    EXPECT_LT((Jcom.col(model.bodies[b].velocityIndex) - expected.jacobian().col(qNumber(b))).cwiseAbs().maxCoeff(),
              1e-10)
        << model.bodies[b].name;
  }
}

// KdlJointSpaceInertia is bench_model's reference: the inertia of the joints does not depend
// on whether the base is free, so it is sot's joint block.
TEST_P(AgainstKdl, JointSpaceInertiaOfTheJoints) {
  const Eigen::MatrixXd& inertia = jointSpaceInertia(model, data, q);
  test::KdlJointSpaceInertia kdlInertia(robot.tree);
  const Eigen::MatrixXd& expected = kdlInertia.compute(qKdl);
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    for (std::size_t c = 1; c < model.bodies.size(); ++c) {
      EXPECT_NEAR(inertia(model.bodies[b].velocityIndex, model.bodies[c].velocityIndex),
                  expected(qNumber(b), qNumber(c)), 1e-10)
          << model.bodies[b].name << " / " << model.bodies[c].name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RandomStates, AgainstKdl, ::testing::Values(21u, 22u, 23u, 24u, 25u));

}  // namespace
}  // namespace sot::model
