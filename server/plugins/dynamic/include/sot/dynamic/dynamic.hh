// Dynamic: the robot model as signals (paper §III-B.7). From the state q (position), q̇
// (velocity) and q̈ (acceleration) it provides the centre of mass and its Jacobian, the
// multibody ZMP, the joint-space inertia A(q), the gravity torques g(q), and the placement and
// Jacobian of each operational point made by createOpPoint.
//
// Forward kinematics runs once per tick, in the internal output `kinematics`, which every
// kinematic output (com, Jcom, op points) depends on; the dynamic outputs (zmp, inertia,
// gravity) run the model library's own passes on a second workspace. Nothing is computed that no
// signal reads.
//
// Loading another model keeps the op points: each is resolved again, by the rank or name it was
// made with, in the new model; if one cannot be, the load fails as a whole and the previous model
// stays, as it does for any failing load.
#pragma once

#include <sot/graph/entity.hh>

#include <memory>
#include <string>
#include <vector>

#include <sot/dynamic/operational_point.hh>

namespace sot::dynamic {

class Dynamic final : public graph::Entity {
 public:
  explicit Dynamic(const std::string& name);
  ~Dynamic() override;

  std::string helpText() const override;

 private:
  struct Robot;
  struct Computations {
    long kinematics = 0, com = 0, Jcom = 0, zmp = 0, inertia = 0, gravity = 0;
  };

  std::string load(const std::string& fileOrModel);
  void createOpPoint(const std::string& name, const std::string& target);
  void destroyOpPoint(const std::string& name);
  std::vector<std::unique_ptr<OperationalPoint>>::iterator findOpPoint(const std::string& name);
  std::string describeModel() const;
  std::string listOpPoints() const;
  std::string computationCounts() const;

  const Robot& robot() const;
  // The value of a state input at t, checked against the model: size nq and finite entries.
  const graph::Vector& state(graph::Input<graph::Vector>& input, graph::Time t) const;
  void computeOpPointPlacement(OperationalPoint& point, graph::Homogeneous& placement, graph::Time t);
  void computeOpPointJacobian(OperationalPoint& point, graph::Matrix& jacobian, graph::Time t);

  graph::Input<graph::Vector> position{this, "position",
                                       "state q = [x y z roll pitch yaw, joints] of the waist and joints"};
  graph::Input<graph::Vector> velocity{this, "velocity", "dq/dt (zeros of the model's size after load)"};
  graph::Input<graph::Vector> acceleration{this, "acceleration", "d2q/dt2 (zeros of the model's size after load)"};
  graph::Output<int> kinematics{this, "kinematics",
                                "internal: forward kinematics of position, shared by com, Jcom and the op points "
                                "(value: passes so far)"};
  graph::Output<graph::Vector> com{this, "com", "centre of mass (3, world)"};
  graph::Output<graph::Matrix> Jcom{this, "Jcom", "3 x nv Jacobian of com, d(com)/dt = Jcom.dq"};
  graph::Output<graph::Vector> zmp{
      this, "zmp", "multibody ZMP (3, world, on the ground z = 0) from position, velocity, acceleration"};
  graph::Output<graph::Matrix> inertia{this, "inertia",
                                       "joint-space inertia A(q) (nv x nv), kinetic energy = dq'.A.dq / 2"};
  graph::Output<graph::Matrix> inertiaCholesky{
      this, "inertiaCholesky",
      "upper factor U of inertia (A = U.U', zeros below the diagonal: the Cholesky factor of A in the reversed order "
      "of its joints, which keeps the tree's zeros): one factorisation a tick for the entities that solve with A "
      "(TaskForce, the SOT's weightCholesky)"};
  graph::Output<graph::Vector> lowerJl{this, "lowerJl",
                                       "lower position limit of each state entry (-inf for the free-flyer)"};
  graph::Output<graph::Vector> upperJl{this, "upperJl",
                                       "upper position limit of each state entry (+inf for the free-flyer)"};
  graph::Output<graph::Vector> gravity{this, "gravity",
                                       "gravity torques g(q) (nv): generalised forces that hold the robot still"};

  std::unique_ptr<Robot> robot_;
  std::vector<std::unique_ptr<OperationalPoint>> opPoints_;
  Computations computations_;
};

}  // namespace sot::dynamic
