#include <sot/solver/reference_solver.hh>

#include <Eigen/SVD>
#include <vector>

#include "weighted_stack.hh"

namespace sot::solver {
namespace {

// Everything eq. 8–9 needs for one level A = J_i P_{i-1} of m_i rows.
struct LevelWorkspace {
  Eigen::MatrixXd projected;  // A
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  Eigen::VectorXd dampedInverseSigma;
  Eigen::VectorXd exactInverseSigma;
  // V·diag(1/σ) evaluated apart: a product of three factors would make a temporary.
  Eigen::MatrixXd scaledV;
  Eigen::MatrixXd dampedInverse;  // A^+λ
  Eigen::MatrixXd exactInverse;   // A^+
  Eigen::VectorXd residual;       // ė*_i − J_i q̇_{i-1}
};

}  // namespace

struct ReferenceSolver::Workspace {
  WeightedStack stack;
  std::vector<LevelWorkspace> levels;
  Eigen::MatrixXd projector;  // P_i
  Eigen::VectorXd velocity;
  SolveReport report;
};

ReferenceSolver::ReferenceSolver() : workspace_(std::make_unique<Workspace>()) {}
ReferenceSolver::~ReferenceSolver() = default;
ReferenceSolver::ReferenceSolver(ReferenceSolver&&) noexcept = default;
ReferenceSolver& ReferenceSolver::operator=(ReferenceSolver&&) noexcept = default;

void ReferenceSolver::reserve(int dofCount, int maxRowsPerLevel, int maxLevels) {
  workspace_->stack.reserve(dofCount, maxRowsPerLevel, maxLevels);
  workspace_->report.reserve(maxRowsPerLevel, maxLevels);
  if (workspace_->levels.size() < static_cast<std::size_t>(maxLevels)) workspace_->levels.resize(maxLevels);
  workspace_->projector.resize(dofCount, dofCount);
  if (workspace_->velocity.size() != dofCount) workspace_->velocity = Eigen::VectorXd::Zero(dofCount);
}

int ReferenceSolver::dofCount() const { return workspace_->stack.dofCount(); }
const Eigen::VectorXd& ReferenceSolver::velocity() const { return workspace_->velocity; }
const SolveReport& ReferenceSolver::report() const { return workspace_->report; }

const Eigen::VectorXd& ReferenceSolver::solve(std::span<const TaskLevel> levels, double damping,
                                              const Eigen::MatrixXd* weight) {
  Workspace& ws = *workspace_;
  ws.stack.load(levels, damping, weight);
  ws.report.begin(levels);
  if (ws.levels.size() < levels.size()) ws.levels.resize(levels.size());
  const int n = ws.stack.dofCount();
  Eigen::VectorXd& velocity = ws.velocity;
  velocity.setZero(n);
  ws.projector.setIdentity(n, n);
  for (int level = 0; level < ws.stack.levelCount(); ++level) {
    LevelWorkspace& lw = ws.levels[level];
    const auto jacobian = ws.stack.jacobians().middleRows(ws.stack.rowOffset(level), ws.stack.rowCount(level));
    const auto rate = ws.stack.rates().segment(ws.stack.rowOffset(level), jacobian.rows());
    lw.projected.noalias() = jacobian * ws.projector;
    lw.svd.compute(lw.projected, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& sigma = lw.svd.singularValues();
    lw.dampedInverseSigma.setZero(sigma.size());
    lw.exactInverseSigma.setZero(sigma.size());
    int rank = 0;
    for (Eigen::Index k = 0; k < sigma.size(); ++k) {
      if (sigma[k] <= ws.stack.rankThreshold(level)) continue;
      lw.dampedInverseSigma[k] = sigma[k] / (sigma[k] * sigma[k] + damping * damping);
      lw.exactInverseSigma[k] = 1 / sigma[k];
      ++rank;
    }
    ws.report.setRank(level, rank);
    lw.scaledV.noalias() = lw.svd.matrixV() * lw.dampedInverseSigma.asDiagonal();
    lw.dampedInverse.noalias() = lw.scaledV * lw.svd.matrixU().transpose();
    lw.scaledV.noalias() = lw.svd.matrixV() * lw.exactInverseSigma.asDiagonal();
    lw.exactInverse.noalias() = lw.scaledV * lw.svd.matrixU().transpose();
    lw.residual = rate;
    lw.residual.noalias() -= jacobian * velocity;
    velocity.noalias() += lw.dampedInverse * lw.residual;
    ws.projector.noalias() -= lw.exactInverse * lw.projected;
  }
  ws.stack.toJointVelocity(velocity);
  ws.report.finish(levels, velocity);
  return velocity;
}

}  // namespace sot::solver
