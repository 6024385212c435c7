// The same robot as a KDL tree with the base fixed at a given placement, as the independent
// reference of the tests and benchmarks (KDL's root segment is "world"), and the quantities
// KDL has no call for, composed from the calls it has.
#pragma once

#include <Eigen/Core>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <string>
#include <vector>

#include <sot/model/model.hh>

namespace sot::model::test {

struct KdlRobot {
  KDL::Tree tree;
  std::vector<std::string> segmentOfBody;  // KDL segment name of each body
};

// The base is attached by a fixed segment at `basePlacement`; bodies are added in order, so
// KDL's joint number of body i is i − 1.
KdlRobot kdlTreeFromModel(const Model& model, const Eigen::Isometry3d& basePlacement);

KDL::Frame toKdl(const Eigen::Isometry3d& placement);
Eigen::Isometry3d fromKdl(const KDL::Frame& frame);

// The centre of mass and its Jacobian: every body's centre of mass placed by its segment's
// forward kinematics and moved by that segment's Jacobian, weighted by its mass (all read
// from the KDL tree).
class KdlCenterOfMass {
 public:
  explicit KdlCenterOfMass(const KdlRobot& robot);

  // Throws std::runtime_error if KDL fails on a segment.
  void compute(const KDL::JntArray& q);
  const Eigen::Vector3d& com() const { return com_; }
  // 3 × joints, the columns in KDL's joint numbers.
  const Eigen::Matrix3Xd& jacobian() const { return jacobian_; }

 private:
  struct BodySegment {
    std::string name;
    double mass;
    KDL::Vector com;  // in the segment's frame
  };
  std::vector<BodySegment> bodies_;
  double totalMass_ = 0;
  KDL::TreeFkSolverPos_recursive placements_;
  KDL::TreeJntToJacSolver jacobians_;
  KDL::Jacobian bodyJacobian_;
  Eigen::Vector3d com_;
  Eigen::Matrix3Xd jacobian_;
};

// The joint-space inertia matrix, KDL having no composite-rigid-body algorithm for trees:
// column k is the inverse dynamics at rest and without gravity for a unit acceleration of
// joint k. KDL's solver keeps a reference to `tree`, which must outlive this.
class KdlJointSpaceInertia {
 public:
  explicit KdlJointSpaceInertia(const KDL::Tree& tree);

  // joints × joints, in KDL's joint numbers. Throws std::runtime_error if KDL fails.
  const Eigen::MatrixXd& compute(const KDL::JntArray& q);

 private:
  KDL::TreeIdSolver_RNE inverseDynamics_;
  KDL::JntArray atRest_, unitAcceleration_, torques_;
  Eigen::MatrixXd inertia_;
};

}  // namespace sot::model::test
