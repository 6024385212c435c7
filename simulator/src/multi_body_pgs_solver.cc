#include "multi_body_pgs_solver.hh"

#include <BulletDynamics/ConstraintSolver/btContactSolverInfo.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Core>
#include <algorithm>

#include "joint_servo.hh"

namespace sot::simulator {

btScalar MultiBodyPgsSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                                          btPersistentManifold** manifolds, int numManifolds,
                                                          btTypedConstraint** constraints, int numConstraints,
                                                          const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  ownIterations_ = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) &&
                   !(info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) &&
                   m_multiBodyTorsionalFrictionContactConstraints.size() == 0 &&
                   m_multiBodySpinningFrictionContactConstraints.size() == 0;
  if (!ownIterations_) return result;

  servoDofs_.resize(m_multiBodyNonContactConstraints.size());
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i) {
    const btMultiBodySolverConstraint& row = m_multiBodyNonContactConstraints[i];
    const auto* servo = dynamic_cast<const JointServo*>(row.m_orgConstraint);
    servoDofs_[i] = servo ? 6 + row.m_multiBodyA->getLink(row.m_linkA).m_dofOffset : -1;
  }
  bodies_.clear();
  const auto addBodies = [this](const btMultiBodyConstraintArray& rows) {
    for (int i = 0; i < rows.size(); ++i) {
      for (const auto& side : {std::pair{rows[i].m_multiBodyA, rows[i].m_deltaVelAindex},
                               std::pair{rows[i].m_multiBodyB, rows[i].m_deltaVelBindex}}) {
        btMultiBody* body = side.first;
        if (body && std::none_of(bodies_.begin(), bodies_.end(), [&](const Body& b) { return b.body == body; })) {
          bodies_.push_back({body, side.second});
        }
      }
    }
  };
  addBodies(m_multiBodyNonContactConstraints);
  addBodies(m_multiBodyNormalContactConstraints);
  addBodies(m_multiBodyFrictionContactConstraints);
  setupVelocityChanges_.assign(&m_data.m_deltaVelocities[0],
                               &m_data.m_deltaVelocities[0] + m_data.m_deltaVelocities.size());
  return result;
}

btScalar MultiBodyPgsSolver::solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies,
                                                               btPersistentManifold** manifolds, int numManifolds,
                                                               btTypedConstraint** constraints, int numConstraints,
                                                               const btContactSolverInfo& info,
                                                               btIDebugDraw* debugDrawer) {
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlyIterations(
      bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  if (!ownIterations_) return result;
  // What Bullet's rows add to the body's buffer one by one, added once.
  for (const Body& b : bodies_) {
    const int dofs = b.body->getNumDofs() + 6;
    for (int i = 0; i < dofs; ++i) {
      setupVelocityChanges_[b.block + i] = m_data.m_deltaVelocities[b.block + i] - setupVelocityChanges_[b.block + i];
    }
    b.body->applyDeltaVeeMultiDof2(&setupVelocityChanges_[b.block], 1);
  }
  return result;
}

// The solver's row sweep as Bullet 3.24 orders it: joint rows (alternating direction), then
// contact normals, then the friction pairs clipped to their cone.
btScalar MultiBodyPgsSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                                  btPersistentManifold** manifolds, int numManifolds,
                                                  btTypedConstraint** constraints, int numConstraints,
                                                  const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
  if (!ownIterations_) {
    return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, numBodies, manifolds, numManifolds,
                                                             constraints, numConstraints, info, debugDrawer);
  }
  // The rigid-body rows only, on purpose: the multibody rows are swept below, in Bullet's order.
  btScalar residual =
      btSequentialImpulseConstraintSolver::solveSingleIteration(  // NOLINT(bugprone-parent-virtual-call)
          iteration, bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  const int jointRows = m_multiBodyNonContactConstraints.size();
  btScalar jointResidual = 0;
  for (int inner = 0; inner < info.m_numNonContactInnerIterations; ++inner) {
    jointResidual = 0;
    for (int j = 0; j < jointRows; ++j) {
      const int index = iteration & 1 ? j : jointRows - 1 - j;
      btMultiBodySolverConstraint& row = m_multiBodyNonContactConstraints[index];
      const btScalar change = resolve(row, servoDofs_[index]);
      jointResidual = btMax(jointResidual, change * change);
      markVelocitiesChanged(row);
    }
  }
  residual = btMax(residual, jointResidual);
  if (iteration >= info.m_numIterations) return residual;
  for (int j = 0; j < m_multiBodyNormalContactConstraints.size(); ++j) {
    btMultiBodySolverConstraint& row = m_multiBodyNormalContactConstraints[j];
    const btScalar change = resolve(row, -1);
    residual = btMax(residual, change * change);
    markVelocitiesChanged(row);
  }
  for (int j = 0; j + 1 < m_multiBodyFrictionContactConstraints.size(); j += 2) {
    btMultiBodySolverConstraint& first = m_multiBodyFrictionContactConstraints[j];
    btMultiBodySolverConstraint& second = m_multiBodyFrictionContactConstraints[j + 1];
    if (first.m_frictionIndex != second.m_frictionIndex) continue;
    const btScalar normal = m_multiBodyNormalContactConstraints[first.m_frictionIndex].m_appliedImpulse;
    first.m_lowerLimit = -(first.m_friction * normal);
    first.m_upperLimit = first.m_friction * normal;
    second.m_lowerLimit = -(second.m_friction * normal);
    second.m_upperLimit = second.m_friction * normal;
    const btScalar change = resolveFrictionPair(first, second);
    residual = btMax(residual, change * change);
    markVelocitiesChanged(first);
  }
  return residual;
}

// One side of a row: the velocity change along it that the impulses applied so far have made, on
// a multibody (its Jacobian against its velocity changes) or a rigid solver body.
btScalar MultiBodyPgsSolver::velocityChangeAlong(const btMultiBody* body, int jacobianIndex, int deltaIndex,
                                                 int solverBodyId, const btVector3& normal,
                                                 const btVector3& relposCrossNormal) {
  btScalar along = 0;
  if (body) {
    const int dofs = body->getNumDofs() + 6;
    for (int i = 0; i < dofs; ++i)
      along += m_data.m_jacobians[jacobianIndex + i] * m_data.m_deltaVelocities[deltaIndex + i];
  } else if (solverBodyId >= 0) {
    btSolverBody& solverBody = m_tmpSolverBodyPool[solverBodyId];
    along = normal.dot(solverBody.internalGetDeltaLinearVelocity()) +
            relposCrossNormal.dot(solverBody.internalGetDeltaAngularVelocity());
  }
  return along;
}

// The impulse change the row asks for, given the velocity change along it that the impulses
// applied so far have made.
btScalar MultiBodyPgsSolver::impulseChange(const btMultiBodySolverConstraint& row, int servoDof) {
  const btScalar alongA =
      row.m_multiBodyA && servoDof >= 0
          ? m_data.m_deltaVelocities[row.m_deltaVelAindex + servoDof]
          : velocityChangeAlong(row.m_multiBodyA, row.m_jacAindex, row.m_deltaVelAindex, row.m_solverBodyIdA,
                                row.m_contactNormal1, row.m_relpos1CrossNormal);
  const btScalar alongB = velocityChangeAlong(row.m_multiBodyB, row.m_jacBindex, row.m_deltaVelBindex,
                                              row.m_solverBodyIdB, row.m_contactNormal2, row.m_relpos2CrossNormal);
  btScalar change = row.m_rhs - btScalar(row.m_appliedImpulse) * row.m_cfm;
  change -= alongA * row.m_jacDiagABInv;
  change -= alongB * row.m_jacDiagABInv;
  return change;
}

void MultiBodyPgsSolver::apply(const btMultiBodySolverConstraint& row, btScalar impulse) {
  // Element by element as Bullet's applyDeltaVee, but vectorised.
  const auto add = [&](const btMultiBody* body, int jacobian, int block) {
    const int dofs = body->getNumDofs() + 6;
    Eigen::Map<Eigen::VectorXd>(&m_data.m_deltaVelocities[block], dofs) +=
        Eigen::Map<const Eigen::VectorXd>(&m_data.m_deltaVelocitiesUnitImpulse[jacobian], dofs) * impulse;
  };
  if (row.m_multiBodyA) {
    add(row.m_multiBodyA, row.m_jacAindex, row.m_deltaVelAindex);
  } else if (row.m_solverBodyIdA >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[row.m_solverBodyIdA];
    body.internalApplyImpulse(row.m_contactNormal1 * body.internalGetInvMass(), row.m_angularComponentA, impulse);
  }
  if (row.m_multiBodyB) {
    add(row.m_multiBodyB, row.m_jacBindex, row.m_deltaVelBindex);
  } else if (row.m_solverBodyIdB >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[row.m_solverBodyIdB];
    body.internalApplyImpulse(row.m_contactNormal2 * body.internalGetInvMass(), row.m_angularComponentB, impulse);
  }
}

btScalar MultiBodyPgsSolver::resolve(btMultiBodySolverConstraint& row, int servoDof) {
  btScalar change = impulseChange(row, servoDof);
  const btScalar sum = btScalar(row.m_appliedImpulse) + change;
  if (sum < row.m_lowerLimit) {
    change = row.m_lowerLimit - row.m_appliedImpulse;
    row.m_appliedImpulse = row.m_lowerLimit;
  } else if (sum > row.m_upperLimit) {
    change = row.m_upperLimit - row.m_appliedImpulse;
    row.m_appliedImpulse = row.m_upperLimit;
  } else {
    row.m_appliedImpulse = sum;
  }
  apply(row, change);
  return change / row.m_jacDiagABInv;
}

// Both friction directions of a contact, their impulse clipped to the circle of radius
// friction times normal impulse (the limits set before) along the direction it points to.
btScalar MultiBodyPgsSolver::resolveFrictionPair(btMultiBodySolverConstraint& first,
                                                 btMultiBodySolverConstraint& second) {
  btScalar changeSecond = impulseChange(second, -1);
  const btScalar sumSecond = btScalar(second.m_appliedImpulse) + changeSecond;
  btScalar changeFirst = impulseChange(first, -1);
  const btScalar sumFirst = btScalar(first.m_appliedImpulse) + changeFirst;
  const auto clip = [](btMultiBodySolverConstraint& row, btScalar sum, btScalar bound, btScalar& change) {
    if (sum < -bound) {
      change = -bound - row.m_appliedImpulse;
      row.m_appliedImpulse = -bound;
    } else if (sum > bound) {
      change = bound - row.m_appliedImpulse;
      row.m_appliedImpulse = bound;
    } else {
      row.m_appliedImpulse = sum;
    }
  };
  if (sumFirst * sumFirst + sumSecond * sumSecond >= first.m_lowerLimit * second.m_lowerLimit) {
    const btScalar angle = btAtan2(sumFirst, sumSecond);
    clip(first, sumFirst, btFabs(first.m_lowerLimit * btSin(angle)), changeFirst);
    clip(second, sumSecond, btFabs(second.m_lowerLimit * btCos(angle)), changeSecond);
  } else {
    first.m_appliedImpulse = sumFirst;
    second.m_appliedImpulse = sumSecond;
  }
  apply(first, changeFirst);
  apply(second, changeSecond);
  return changeFirst / first.m_jacDiagABInv + changeSecond / second.m_jacDiagABInv;
}

void MultiBodyPgsSolver::markVelocitiesChanged(const btMultiBodySolverConstraint& row) {
  if (row.m_multiBodyA) row.m_multiBodyA->setPosUpdated(false);
  if (row.m_multiBodyB) row.m_multiBodyB->setPosUpdated(false);
}

}  // namespace sot::simulator
