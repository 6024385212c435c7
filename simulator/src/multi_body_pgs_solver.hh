#pragma once
// Bullet 3.24's multibody projected Gauss-Seidel solver, iterated with less work per row and
// the same arithmetic (the trajectories are bitwise Bullet's):
// * a JointServo row's Jacobian is one unit entry, so the velocity change along it is one
//   entry of the body's accumulated velocity change rather than a product over all its dofs;
// * Bullet accumulates each row's velocity change twice, in the solver's block and in the
//   body's own buffer (read only after the iterations): here the body's buffer receives the
//   block's total once, after the iterations.
// Scenes that use rows this does not know (rolling or spinning friction, one friction
// direction, pyramid friction) are iterated by Bullet's own code.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

namespace sot::simulator {

class MultiBodyPgsSolver final : public btMultiBodyConstraintSolver {
 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                        int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifolds, int numManifolds, btTypedConstraint** constraints,
                                int numConstraints, const btContactSolverInfo& info,
                                btIDebugDraw* debugDrawer) override;
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies,
                                             btPersistentManifold** manifolds, int numManifolds,
                                             btTypedConstraint** constraints, int numConstraints,
                                             const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;

 private:
  btScalar impulseChange(const btMultiBodySolverConstraint& row, int servoDof);
  btScalar velocityChangeAlong(const btMultiBody* body, int jacobianIndex, int deltaIndex, int solverBodyId,
                               const btVector3& normal, const btVector3& relposCrossNormal);
  void apply(const btMultiBodySolverConstraint& row, btScalar impulse);
  btScalar resolve(btMultiBodySolverConstraint& row, int servoDof);
  btScalar resolveFrictionPair(btMultiBodySolverConstraint& first, btMultiBodySolverConstraint& second);
  void markVelocitiesChanged(const btMultiBodySolverConstraint& row);

  bool ownIterations_ = false;
  std::vector<int> servoDofs_;  // per non-contact row: the servo's dof in the velocity vector, or -1
  struct Body {
    btMultiBody* body;
    int block;  // its offset in m_data.m_deltaVelocities
  };
  std::vector<Body> bodies_;
  std::vector<btScalar> setupVelocityChanges_;  // m_data.m_deltaVelocities before the iterations
};

}  // namespace sot::simulator
