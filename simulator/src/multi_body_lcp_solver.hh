#pragma once
// A contact and servo solve that converges every physics step, in place of Bullet's projected
// Gauss-Seidel iterations. Bullet builds the rows as usual (servos, contact normals, two
// friction directions per contact point: Jacobians, responses, right-hand sides); this solver
// forms their dense Delassus matrix D = J M^-1 J^T (the contact rows' products from Bullet's
// responses, the servo block from the caller's joint-space inverse inertia), adds the soles'
// compliance on the contact rows, and solves
//
//   (D + R) λ - b = w,  servo rows: |λ| ≤ effort limit × h, w = 0 inside the bounds;
//                       normal rows: λ ≥ 0, w ≥ 0, λ w = 0;
//                       friction rows: |λ| ≤ μ λn each (a pyramid along the ground's axes),
//                       w = 0 inside the bound, w against λ at it,
//
// by active sets: with the friction bounds held, the equalities of the free rows are solved
// exactly (Cholesky), rows that violate a bound or a sign are moved, again, until none does; then
// the friction bounds are taken from the new normal impulses, until they settle. The active set
// starts from the previous step's (the servos' and contact points' last impulses), so that most
// steps need a single factorisation. Where it does not settle, projected Gauss-Seidel sweeps on
// the same system finish the step, and the report says so.
//
// Why R: two soles and thirty position servos over-constrain the robot's 36 velocities, so
// with rigid rows the split of the load between the feet and between a sole's points is not
// determined, and an iterative solve that stops early picks a different split from one step to
// the next. A compliant sole (a spring of the given stiffness per contact point, across and, with
// Bullet's friction anchors, along the ground, damped by the contact ERP) makes the solution
// unique and continuous in the state.
//
// Rows it does not handle (a dynamic rigid body, rolling or spinning friction, one friction
// direction) make it hand the step to Bullet's own iterations.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <utility>
#include <vector>

namespace sot::simulator {

// What one solve achieved, in the units of the rows (m/s, rad/s; impulses in N·s, N·m·s).
struct ContactSolveReport {
  int rows = 0;
  int factorisations = 0;  // Cholesky factorisations (a new set of free rows each)
  bool converged = true;
  double residual = 0;         // largest violation of the solved system's conditions, velocity units
  double complementarity = 0;  // largest |λ w| over the contact normals, N·s·m/s
};

struct ContactCompliance {
  double normalStiffness = 2e6;            // N/m per contact point
  double tangentialRegularisation = 1e-6;  // relative to the row's own inverse mass
};

class MultiBodyLcpSolver final : public btMultiBodyConstraintSolver {
 public:
  explicit MultiBodyLcpSolver(const ContactCompliance& compliance);

  // The last step's solve (rows 0 when there was nothing to solve or Bullet iterated).
  const ContactSolveReport& lastReport() const { return report_; }

  // The joint block of `body`'s inverse inertia, kept up to date by the caller before each step
  // ((ndof + 6)², column-major, Bullet's velocity indices): the Delassus entries between two
  // servo rows are read there, so that the servos need no response of their own
  // (JointServo::setResponseComputed(false)).
  void setJointSpaceInverseInertia(const btMultiBody* body, const double* matrix);

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                        int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies,
                                             btPersistentManifold** manifolds, int numManifolds,
                                             btTypedConstraint** constraints, int numConstraints,
                                             const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;

 private:
  enum class Kind { kServo, kNormal, kFriction };
  enum class State { kFree, kLower, kUpper };
  struct Side {
    int body = -1;  // index in bodies_
    const double* jacobian = nullptr;
    const double* response = nullptr;  // M^-1 J^T
    int unitDof = -1;                  // the one non-zero of a servo's Jacobian, or -1
  };
  struct Row {
    btMultiBodySolverConstraint* constraint = nullptr;
    Kind kind = Kind::kServo;
    Side sides[2];
    int sideCount = 0;
    int normal = -1;  // a friction row: its normal's row; a normal row: the first of its two friction rows
    double lower = 0, upper = 0;
    double initialImpulse = 0;
    bool enabled = true;
  };
  struct Body {
    btMultiBody* body;
    const double* jointInverseInertia = nullptr;
  };

  bool collectRows(const btContactSolverInfo& info);
  void buildSystem(double timeStep);
  void warmStart();
  void solve();
  bool updateFrictionBounds();
  bool solveBoxProblem();
  bool fixed(int row) const;
  std::pair<double, double> liveBounds(int row) const;
  void solveActiveSet();
  bool updateActiveSet(bool onePivot);
  void projectedGaussSeidel();
  void computeVelocityErrors();
  void report();
  void applySolution();
  int bodyIndex(btMultiBody* body);

  ContactCompliance compliance_;
  double erp_ = 0.2;
  bool ownSolve_ = false;
  std::vector<Row> rows_;
  std::vector<Body> bodies_;
  std::vector<double> matrix_;         // D + R, n × n, column-major
  std::vector<double> target_;         // b
  std::vector<double> impulse_;        // λ
  std::vector<double> velocityError_;  // w = (D + R) λ - b
  std::vector<State> state_;
  std::vector<double> lower_, upper_;  // the bounds of the box problem being solved
  std::vector<int> unknowns_, factoredUnknowns_;
  bool factorValid_ = false;
  std::vector<double> reduced_;  // the active rows' matrix, factorised in place
  std::vector<double> reducedRhs_;
  std::vector<double> bodyImpulse_, bodyDelta_;
  const btMultiBody* inverseInertiaBody_ = nullptr;
  const double* inverseInertia_ = nullptr;
  ContactSolveReport report_;
};

}  // namespace sot::simulator
