#include "multi_body_lcp_solver.hh"

#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>
#include <BulletDynamics/ConstraintSolver/btContactSolverInfo.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "joint_servo.hh"

namespace sot::simulator {
namespace {

constexpr int kMaxActiveSetIterations = 100;
constexpr int kMaxFrictionRounds = 20;
constexpr int kFallbackSweeps = 100;
constexpr double kFrictionBoundTolerance = 1e-6;  // relative
constexpr double kImpulseFloor = 1e-9;            // N·s
// After this many iterations a single row changes per iteration, which cannot cycle.
constexpr int kBlockPivotingIterations = 12;
constexpr double kVelocityTolerance = 1e-10;  // m/s, rad/s
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

MultiBodyLcpSolver::MultiBodyLcpSolver(const ContactCompliance& compliance) : compliance_(compliance) {}

void MultiBodyLcpSolver::setJointSpaceInverseInertia(const btMultiBody* body, const double* matrix) {
  inverseInertiaBody_ = body;
  inverseInertia_ = matrix;
}

int MultiBodyLcpSolver::bodyIndex(btMultiBody* body) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (bodies_[b].body == body) return static_cast<int>(b);
  }
  bodies_.push_back({body, body == inverseInertiaBody_ ? inverseInertia_ : nullptr});
  return static_cast<int>(bodies_.size()) - 1;
}

btScalar MultiBodyLcpSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                                          btPersistentManifold** manifolds, int numManifolds,
                                                          btTypedConstraint** constraints, int numConstraints,
                                                          const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  report_ = ContactSolveReport{};
  ownSolve_ = collectRows(info);
  return result;
}

// The rows as this solver sees them; false when a row is of a kind it leaves to Bullet.
bool MultiBodyLcpSolver::collectRows(const btContactSolverInfo& info) {
  rows_.clear();
  bodies_.clear();
  if (!(info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) ||
      (info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) ||
      m_multiBodyTorsionalFrictionContactConstraints.size() != 0 ||
      m_multiBodySpinningFrictionContactConstraints.size() != 0 || m_tmpSolverContactConstraintPool.size() != 0 ||
      m_tmpSolverNonContactConstraintPool.size() != 0 ||
      m_multiBodyFrictionContactConstraints.size() != 2 * m_multiBodyNormalContactConstraints.size()) {
    return false;
  }
  erp_ = info.m_erp;
  bool handled = true;
  const auto side = [&](btMultiBodySolverConstraint& constraint, bool first, int unitDof, Side& out) {
    btMultiBody* body = first ? constraint.m_multiBodyA : constraint.m_multiBodyB;
    if (body) {
      const int jacobian = first ? constraint.m_jacAindex : constraint.m_jacBindex;
      out.body = bodyIndex(body);
      out.jacobian = &m_data.m_jacobians[jacobian];
      out.response = &m_data.m_deltaVelocitiesUnitImpulse[jacobian];
      out.unitDof = unitDof;
      return true;
    }
    // A rigid side must be static: it adds nothing to the Delassus matrix.
    const int solverBody = first ? constraint.m_solverBodyIdA : constraint.m_solverBodyIdB;
    if (solverBody >= 0) {
      const btSolverBody& rigid = m_tmpSolverBodyPool[solverBody];
      if (rigid.m_originalBody && !rigid.m_originalBody->isStaticOrKinematicObject()) handled = false;
    }
    return false;
  };
  const auto add = [&](btMultiBodySolverConstraint& constraint, Kind kind, int unitDof) {
    Row& row = rows_.emplace_back();
    row.constraint = &constraint;
    row.kind = kind;
    for (const bool first : {true, false}) {
      if (side(constraint, first, first ? unitDof : -1, row.sides[row.sideCount])) ++row.sideCount;
    }
    row.enabled = constraint.m_jacDiagABInv != 0;
    row.initialImpulse = constraint.m_appliedImpulse;
    row.lower = kind == Kind::kServo ? constraint.m_lowerLimit : kind == Kind::kNormal ? 0.0 : -kInfinity;
    row.upper = kind == Kind::kServo ? constraint.m_upperLimit : kInfinity;
  };
  const int boxRows = m_multiBodyNonContactConstraints.size();
  const int normals = m_multiBodyNormalContactConstraints.size();
  for (int i = 0; i < boxRows; ++i) {
    btMultiBodySolverConstraint& constraint = m_multiBodyNonContactConstraints[i];
    const auto* servo = dynamic_cast<const JointServo*>(constraint.m_orgConstraint);
    add(constraint, Kind::kServo, servo ? 6 + constraint.m_multiBodyA->getLink(constraint.m_linkA).m_dofOffset : -1);
  }
  for (int i = 0; i < normals; ++i) add(m_multiBodyNormalContactConstraints[i], Kind::kNormal, -1);
  for (int i = 0; i < 2 * normals; ++i) {
    btMultiBodySolverConstraint& constraint = m_multiBodyFrictionContactConstraints[i];
    add(constraint, Kind::kFriction, -1);
    Row& row = rows_.back();
    row.normal = boxRows + constraint.m_frictionIndex;
    if (m_multiBodyFrictionContactConstraints[i ^ 1].m_frictionIndex != constraint.m_frictionIndex) return false;
  }
  for (int i = 0; i < normals; ++i) {
    rows_[boxRows + i].normal = boxRows + normals + m_multiBodyNormalContactConstraints[i].m_frictionIndex;
  }
  return handled;
}

btScalar MultiBodyLcpSolver::solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int numBodies,
                                                               btPersistentManifold** manifolds, int numManifolds,
                                                               btTypedConstraint** constraints, int numConstraints,
                                                               const btContactSolverInfo& info,
                                                               btIDebugDraw* debugDrawer) {
  if (!ownSolve_) {
    return btMultiBodyConstraintSolver::solveGroupCacheFriendlyIterations(
        bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  }
  if (rows_.empty()) return 0;
  buildSystem(info.m_timeStep);
  warmStart();
  solve();
  applySolution();
  return static_cast<btScalar>(report_.residual);
}

// D + R and b. D_ij sums, over the bodies rows i and j share, row i's Jacobian times row j's
// response; a servo's Jacobian is one unit entry, so its products are one entry of the other
// row's response.
void MultiBodyLcpSolver::buildSystem(double timeStep) {
  const int n = static_cast<int>(rows_.size());
  factorValid_ = false;
  matrix_.resize(static_cast<std::size_t>(n) * n);  // every entry is written below
  target_.resize(n);
  const auto product = [&](const Side& a, const Side& b) {
    if (a.body != b.body) return 0.0;
    const Body& body = bodies_[a.body];
    const int dofs = body.body->getNumDofs() + 6;
    if (a.unitDof >= 0 && b.unitDof >= 0 && body.jointInverseInertia) {
      return body.jointInverseInertia[static_cast<std::size_t>(b.unitDof) * dofs + a.unitDof];
    }
    if (a.unitDof >= 0) return b.response[a.unitDof];
    if (b.unitDof >= 0) return a.response[b.unitDof];
    return Eigen::Map<const Eigen::VectorXd>(a.jacobian, dofs).dot(Eigen::Map<const Eigen::VectorXd>(b.response, dofs));
  };
  for (int j = 0; j < n; ++j) {
    const Row& column = rows_[j];
    for (int i = 0; i <= j; ++i) {
      const Row& row = rows_[i];
      double value = 0;
      for (int s = 0; s < row.sideCount && row.enabled && column.enabled; ++s) {
        for (int t = 0; t < column.sideCount; ++t) value += product(row.sides[s], column.sides[t]);
      }
      matrix_[static_cast<std::size_t>(j) * n + i] = value;
      matrix_[static_cast<std::size_t>(i) * n + j] = value;
    }
  }
  // A contact point's spring k, damped so that the contact ERP is its implicit Euler step:
  // v' = -ERP·depth/h - ERP/(k h²)·λ.
  const double normalCompliance = erp_ / (compliance_.normalStiffness * timeStep * timeStep);
  for (int i = 0; i < n; ++i) {
    const Row& row = rows_[i];
    double& diagonal = matrix_[static_cast<std::size_t>(i) * n + i];
    if (!row.enabled) {
      diagonal = 1;
      target_[i] = 0;
      continue;
    }
    const btMultiBodySolverConstraint& constraint = *row.constraint;
    if (row.kind != Kind::kServo) diagonal += normalCompliance;
    diagonal += constraint.m_cfm / constraint.m_jacDiagABInv;
    target_[i] = constraint.m_rhs / constraint.m_jacDiagABInv;
  }
}

// The previous step's active set: a servo at its torque bound stays there, a contact point
// that pushed last step pushes (and its friction bound starts from what it pushed), a new one is
// tried as pushing.
void MultiBodyLcpSolver::warmStart() {
  const int n = static_cast<int>(rows_.size());
  state_.assign(n, State::kFree);
  impulse_.assign(n, 0.0);
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Row& row = rows_[i];
    const btMultiBodySolverConstraint& constraint = *row.constraint;
    lower_[i] = row.lower;
    upper_[i] = row.upper;
    if (row.kind == Kind::kServo && constraint.m_orgConstraint) {
      const double previous = constraint.m_orgConstraint->getAppliedImpulse(constraint.m_orgDofIndex);
      if (previous >= row.upper) state_[i] = State::kUpper;
      if (previous <= row.lower) state_[i] = State::kLower;
    } else if (row.kind == Kind::kNormal) {
      const auto* point = static_cast<const btManifoldPoint*>(constraint.m_originalContactPoint);
      if (point && point->getLifeTime() > 1) {
        impulse_[i] = std::max(point->m_appliedImpulse, 0.0);
        if (impulse_[i] == 0) state_[i] = State::kLower;
        // A friction row that was at its bound (the point slid along it) starts there.
        const double bound = rows_[row.normal].constraint->m_friction * impulse_[i];
        for (const int f : {row.normal, row.normal + 1}) {
          const double previous = f == row.normal ? point->m_appliedImpulseLateral1 : point->m_appliedImpulseLateral2;
          if (bound > 0 && std::abs(previous) >= bound * (1 - kFrictionBoundTolerance)) {
            state_[f] = previous > 0 ? State::kUpper : State::kLower;
          }
        }
      }
    }
  }
}

// Staggered: the friction bounds μ λn are held while the rest is solved exactly, then taken
// from the new normal impulses, until they no longer move.
void MultiBodyLcpSolver::solve() {
  report_.rows = static_cast<int>(rows_.size());
  report_.converged = false;
  for (int outer = 0; outer < kMaxFrictionRounds && !report_.converged; ++outer) {
    const bool boundsMoved = updateFrictionBounds();
    if (outer > 0 && !boundsMoved) {
      report_.converged = true;
      break;
    }
    if (!solveBoxProblem()) break;
  }
  if (!report_.converged) {
    projectedGaussSeidel();
    updateFrictionBounds();
  }
  report();
}

// μ λn for the friction rows (0 under a normal that does not push); true if the solution no
// longer fits them: a row at its bound whose bound moved, a sticking row now outside its bound,
// a row that is held at 0 or let go.
bool MultiBodyLcpSolver::updateFrictionBounds() {
  bool moved = false;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (rows_[i].kind != Kind::kFriction || !rows_[i].enabled) continue;
    const double bound = liveBounds(static_cast<int>(i)).second;
    const double tolerance = kFrictionBoundTolerance * (bound + kImpulseFloor);
    const bool wasHeld = upper_[i] == 0, held = bound == 0;
    if (wasHeld != held) {
      moved = true;
    } else if (state_[i] == State::kFree) {
      moved = moved || std::abs(impulse_[i]) > bound + tolerance;
    } else {
      moved = moved || std::abs(bound - upper_[i]) > tolerance;
    }
    lower_[i] = -bound;
    upper_[i] = bound;
  }
  return moved;
}

// The box-constrained problem with the bounds as they are: (D + R) is positive definite, so the
// active-set iterations end (block pivoting first, then one row at a time, least index first:
// that cannot cycle). False if they did not end within their count.
bool MultiBodyLcpSolver::solveBoxProblem() {
  for (int iteration = 0; iteration < kMaxActiveSetIterations; ++iteration) {
    solveActiveSet();
    computeVelocityErrors();
    if (!updateActiveSet(iteration >= kBlockPivotingIterations)) return true;
  }
  return false;
}

bool MultiBodyLcpSolver::fixed(int i) const { return !rows_[i].enabled || lower_[i] == upper_[i]; }

// Rows at a bound at their bound, the free ones from the equalities w = 0 of the active set.
void MultiBodyLcpSolver::solveActiveSet() {
  const int n = static_cast<int>(rows_.size());
  unknowns_.clear();
  for (int i = 0; i < n; ++i) {
    if (fixed(i)) {
      impulse_[i] = rows_[i].enabled ? lower_[i] : 0.0;
    } else if (state_[i] == State::kFree) {
      unknowns_.push_back(i);
    } else {
      impulse_[i] = state_[i] == State::kLower ? lower_[i] : upper_[i];
    }
  }
  const int m = static_cast<int>(unknowns_.size());
  if (m == 0) return;
  const auto at = [&](int i, int j) { return matrix_[static_cast<std::size_t>(j) * n + i]; };
  // The same free rows as the last factorisation of this step (only bounds moved): its factor
  // serves again.
  const bool refactor = !factorValid_ || unknowns_ != factoredUnknowns_;
  reduced_.resize(static_cast<std::size_t>(m) * m);
  reducedRhs_.resize(m);
  for (const int i : unknowns_) impulse_[i] = 0;
  for (int a = 0; a < m; ++a) {
    const int i = unknowns_[a];
    double rhs = target_[i];
    for (int j = 0; j < n; ++j) rhs -= at(i, j) * impulse_[j];
    reducedRhs_[a] = rhs;
    if (refactor) {
      for (int b = 0; b < m; ++b) reduced_[static_cast<std::size_t>(b) * m + a] = at(i, unknowns_[b]);
    }
  }
  Eigen::Map<Eigen::MatrixXd> reduced(reduced_.data(), m, m);
  Eigen::Map<Eigen::VectorXd> solution(reducedRhs_.data(), m);
  if (refactor) {
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> factorisation(reduced);
    ++report_.factorisations;
    factoredUnknowns_ = unknowns_;
    factorValid_ = true;
  }
  // L Lᵀ x = rhs, L in the lower triangle.
  reduced.triangularView<Eigen::Lower>().solveInPlace(solution);
  reduced.triangularView<Eigen::Lower>().transpose().solveInPlace(solution);
  for (int a = 0; a < m; ++a) impulse_[unknowns_[a]] = solution[a];
}

void MultiBodyLcpSolver::computeVelocityErrors() {
  const int n = static_cast<int>(rows_.size());
  velocityError_.resize(n);
  Eigen::Map<Eigen::VectorXd> errors(velocityError_.data(), n);
  errors.noalias() =
      Eigen::Map<const Eigen::MatrixXd>(matrix_.data(), n, n) * Eigen::Map<const Eigen::VectorXd>(impulse_.data(), n);
  errors -= Eigen::Map<const Eigen::VectorXd>(target_.data(), n);
}

// Moves the rows that violate a condition (all of them, or only the first); true if any moved.
bool MultiBodyLcpSolver::updateActiveSet(bool onePivot) {
  const int n = static_cast<int>(rows_.size());
  bool changed = false;
  for (int i = 0; i < n && !(onePivot && changed); ++i) {
    if (fixed(i)) continue;
    const double lambda = impulse_[i], w = velocityError_[i];
    const State before = state_[i];
    if (before == State::kFree && lambda > upper_[i]) {
      state_[i] = State::kUpper;
    } else if (before == State::kFree && lambda < lower_[i]) {
      state_[i] = State::kLower;
    } else if ((before == State::kLower && w < -kVelocityTolerance) ||
               (before == State::kUpper && w > kVelocityTolerance)) {
      state_[i] = State::kFree;
    }
    changed = changed || state_[i] != before;
  }
  return changed;
}

// A row's bounds as its impulses stand: a friction row's follow its normal's impulse.
std::pair<double, double> MultiBodyLcpSolver::liveBounds(int i) const {
  const Row& row = rows_[i];
  if (!row.enabled) return {0.0, 0.0};
  if (row.kind != Kind::kFriction) return {row.lower, row.upper};
  const double bound = row.constraint->m_friction * std::max(impulse_[row.normal], 0.0);
  return {-bound, bound};
}

// Where the active set did not settle: Gauss-Seidel sweeps on the same system from its last
// iterate, each row clipped to its bounds, which stays bounded and lowers the error.
void MultiBodyLcpSolver::projectedGaussSeidel() {
  const int n = static_cast<int>(rows_.size());
  const auto column = [&](int j) {
    return Eigen::Map<const Eigen::VectorXd>(&matrix_[static_cast<std::size_t>(j) * n], n);
  };
  for (int i = 0; i < n; ++i) {
    const auto [lower, upper] = liveBounds(i);
    impulse_[i] = std::clamp(impulse_[i], lower, upper);
  }
  computeVelocityErrors();
  Eigen::Map<Eigen::VectorXd> errors(velocityError_.data(), n);
  for (int sweep = 0; sweep < kFallbackSweeps; ++sweep) {
    for (int i = 0; i < n; ++i) {
      if (!rows_[i].enabled) continue;
      const auto [lower, upper] = liveBounds(i);
      const double next =
          std::clamp(impulse_[i] - velocityError_[i] / matrix_[static_cast<std::size_t>(i) * n + i], lower, upper);
      const double change = next - impulse_[i];
      if (change == 0) continue;
      impulse_[i] = next;
      errors += column(i) * change;
    }
  }
}

// The conditions of each row, read from where its impulse is: inside its bounds w = 0, at the
// lower bound w ≥ 0, at the upper one w ≤ 0.
void MultiBodyLcpSolver::report() {
  const int n = static_cast<int>(rows_.size());
  double residual = 0, complementarity = 0;
  for (int i = 0; i < n; ++i) {
    if (!rows_[i].enabled) continue;
    const double lambda = impulse_[i], w = velocityError_[i];
    // A friction bound settles to kFrictionBoundTolerance: an impulse at it is within that.
    const double slack = kFrictionBoundTolerance * (std::abs(lambda) + kImpulseFloor);
    double violation = std::abs(w);
    if (lambda <= lower_[i] + slack) violation = std::max(0.0, -w);
    if (lambda >= upper_[i] - slack) violation = std::min(violation, std::max(0.0, w));
    if (rows_[i].kind == Kind::kNormal) complementarity = std::max(complementarity, std::abs(lambda * w));
    residual = std::max(residual, violation);
  }
  report_.residual = residual;
  report_.complementarity = complementarity;
}

// Each body's velocity change, M⁻¹ Σ J_jᵀ (λ_j - λ_j at setup): one articulated-body pass for
// the generalised impulse of all the rows.
void MultiBodyLcpSolver::applySolution() {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    btMultiBody* body = bodies_[b].body;
    const int dofs = body->getNumDofs() + 6;
    bodyImpulse_.assign(dofs, 0.0);
    bodyDelta_.assign(dofs, 0.0);
    Eigen::Map<Eigen::VectorXd> impulse(bodyImpulse_.data(), dofs);
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const Row& row = rows_[i];
      const double change = impulse_[i] - row.initialImpulse;
      if (change == 0) continue;
      for (int s = 0; s < row.sideCount; ++s) {
        const Side& side = row.sides[s];
        if (side.body != static_cast<int>(b)) continue;
        if (side.unitDof >= 0) {
          impulse[side.unitDof] += change;
        } else {
          impulse += Eigen::Map<const Eigen::VectorXd>(side.jacobian, dofs) * change;
        }
      }
    }
    body->calcAccelerationDeltasMultiDof(bodyImpulse_.data(), bodyDelta_.data(), m_data.scratch_r, m_data.scratch_v);
    body->applyDeltaVeeMultiDof2(bodyDelta_.data(), 1);
    body->setPosUpdated(false);
  }
  for (std::size_t i = 0; i < rows_.size(); ++i) rows_[i].constraint->m_appliedImpulse = impulse_[i];
}

}  // namespace sot::simulator
