#pragma once
// A dead-beat servo on one revolute joint of a btMultiBody: one velocity row per step whose
// target is the joint velocity that reaches the position target within the step (plus the
// velocity target), its impulse bounded by the effort limit times the step.
//
// It replaces btMultiBodyJointMotor, which Bullet 3.24 builds as a constraint between the
// body and itself: every motor row then carries a second, all-zero Jacobian whose response
// Bullet still computes (an articulated-body pass) and sweeps in every solver iteration,
// nearly half of the solver's work for HRP-2's 30 servos. This row touches the body once.

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace sot::simulator {

class JointServo final : public btMultiBodyConstraint {
 public:
  JointServo(btMultiBody* body, int link, btScalar maxImpulse);

  // Position and velocity targets and their gains, as btMultiBodyJointMotor's
  // setPositionTarget / setVelocityTarget (1 and 1: dead-beat).
  void setTargets(btScalar position, btScalar positionGain, btScalar velocity, btScalar velocityGain);

  // Without its response (M^-1 of a unit torque at the joint, an articulated-body pass per row
  // and step) for a solver that takes the joint-space inverse inertia whole: the row then
  // carries its target velocity change itself (its rhs in m/s over a unit jacDiagABInv).
  void setResponseComputed(bool computed) { responseComputed_ = computed; }

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  btScalar position_ = 0, positionGain_ = 1, velocity_ = 0, velocityGain_ = 1;
  bool responseComputed_ = true;
};

}  // namespace sot::simulator
