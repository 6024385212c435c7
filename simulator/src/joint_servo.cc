#include "joint_servo.hh"

#include <BulletDynamics/ConstraintSolver/btContactSolverInfo.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace sot::simulator {

JointServo::JointServo(btMultiBody* body, int link, btScalar maxImpulse)
    : btMultiBodyConstraint(body, nullptr, link, -1, 1, false, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
  m_maxAppliedImpulse = maxImpulse;
  finalizeMultiDof();
}

void JointServo::setTargets(btScalar position, btScalar positionGain, btScalar velocity, btScalar velocityGain) {
  position_ = position;
  positionGain_ = positionGain;
  velocity_ = velocity;
  velocityGain_ = velocityGain;
}

void JointServo::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
  jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;
}

// Bullet solves a constraint only in the island of its body's colliders.
int JointServo::getIslandIdA() const {
  if (const btMultiBodyLinkCollider* base = m_bodyA->getBaseCollider()) return base->getIslandTag();
  for (int i = 0; i < m_bodyA->getNumLinks(); ++i) {
    if (const btMultiBodyLinkCollider* collider = m_bodyA->getLink(i).m_collider) return collider->getIslandTag();
  }
  return -1;
}

void JointServo::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  const int dofs = m_bodyA->getNumDofs() + 6;
  const int dof = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  row = btMultiBodySolverConstraint();
  const btVector3 zero(0, 0, 0);
  row.m_relpos1CrossNormal = row.m_contactNormal1 = row.m_relpos2CrossNormal = row.m_contactNormal2 = zero;
  row.m_angularComponentA = row.m_angularComponentB = zero;
  row.m_appliedImpulse = row.m_appliedPushImpulse = 0;
  row.m_friction = row.m_cfm = row.m_rhsPenetration = 0;
  row.m_deltaVelBindex = row.m_jacBindex = -1;
  row.m_multiBodyA = m_bodyA;
  row.m_linkA = m_linkA;
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;

  // The solver accumulates each body's velocity change in one block of data.m_deltaVelocities,
  // found through the body's companion id.
  row.m_deltaVelAindex = m_bodyA->getCompanionId();
  if (row.m_deltaVelAindex < 0) {
    row.m_deltaVelAindex = data.m_deltaVelocities.size();
    m_bodyA->setCompanionId(row.m_deltaVelAindex);
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + dofs);
  }
  row.m_jacAindex = data.m_jacobians.size();
  data.m_jacobians.resize(row.m_jacAindex + dofs);
  data.m_deltaVelocitiesUnitImpulse.resize(row.m_jacAindex + dofs);
  btScalar* jacobian = &data.m_jacobians[row.m_jacAindex];
  for (int i = 0; i < dofs; ++i) jacobian[i] = jacobianA(0)[i];
  btScalar* response = &data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
  if (responseComputed_) {
    m_bodyA->calcAccelerationDeltasMultiDof(jacobian, response, data.scratch_r, data.scratch_v);
  } else {
    for (int i = 0; i < dofs; ++i) response[i] = 0;
  }

  // The joint velocity the servo asks for at the end of the step; the solver's right-hand side
  // is the change to it over the row's inverse effective mass. Computed in the order
  // btMultiBodyJointMotor does, so that the trajectories are bitwise the same as with it.
  const btScalar velocity = m_bodyA->getJointVel(m_linkA);
  const btScalar target = positionGain_ * ((position_ - m_bodyA->getJointPos(m_linkA)) / info.m_timeStep) + velocity +
                          velocityGain_ * (velocity_ - velocity);
  row.m_jacDiagABInv = !responseComputed_ ? 1 : response[dof] > SIMD_EPSILON ? 1 / response[dof] : 0;
  row.m_rhs = (target - velocity) * row.m_jacDiagABInv;
  row.m_lowerLimit = -m_maxAppliedImpulse;
  row.m_upperLimit = m_maxAppliedImpulse;
}

}  // namespace sot::simulator
