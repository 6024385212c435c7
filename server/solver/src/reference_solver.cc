#include "sot/solver/reference_solver.hh"

#include <Eigen/SVD>

#include "weighted_stack.hh"

namespace sot::solver {

struct ReferenceSolver::Workspace {
  WeightedStack stack;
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
  if (workspace_->velocity.size() != dofCount)
    workspace_->velocity = Eigen::VectorXd::Zero(dofCount);
}

int ReferenceSolver::dofCount() const { return workspace_->stack.dofCount(); }
const Eigen::VectorXd& ReferenceSolver::velocity() const { return workspace_->velocity; }
const SolveReport& ReferenceSolver::report() const { return workspace_->report; }

const Eigen::VectorXd& ReferenceSolver::solve(std::span<const TaskLevel> levels, double damping,
                                              const Eigen::MatrixXd* weight) {
  Workspace& ws = *workspace_;
  ws.stack.load(levels, damping, weight);
  ws.report.begin(levels);
  const int n = ws.stack.dofCount();
  Eigen::VectorXd velocity = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd projector = Eigen::MatrixXd::Identity(n, n);
  for (int level = 0; level < ws.stack.levelCount(); ++level) {
    const auto jacobian =
        ws.stack.jacobians().middleRows(ws.stack.rowOffset(level), ws.stack.rowCount(level));
    const auto rate = ws.stack.rates().segment(ws.stack.rowOffset(level), jacobian.rows());
    const Eigen::MatrixXd projected = jacobian * projector;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(projected,
                                                Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    Eigen::VectorXd dampedInverseSigma = Eigen::VectorXd::Zero(sigma.size());
    Eigen::VectorXd exactInverseSigma = Eigen::VectorXd::Zero(sigma.size());
    int rank = 0;
    for (Eigen::Index k = 0; k < sigma.size(); ++k) {
      if (sigma[k] <= ws.stack.rankThreshold(level)) continue;
      dampedInverseSigma[k] = sigma[k] / (sigma[k] * sigma[k] + damping * damping);
      exactInverseSigma[k] = 1 / sigma[k];
      ++rank;
    }
    ws.report.setRank(level, rank);
    const Eigen::MatrixXd dampedInverse =
        svd.matrixV() * dampedInverseSigma.asDiagonal() * svd.matrixU().transpose();
    const Eigen::MatrixXd exactInverse =
        svd.matrixV() * exactInverseSigma.asDiagonal() * svd.matrixU().transpose();
    velocity += dampedInverse * (rate - jacobian * velocity);
    projector -= exactInverse * projected;
  }
  ws.stack.toJointVelocity(velocity);
  ws.velocity = velocity;
  ws.report.finish(levels, ws.velocity);
  return ws.velocity;
}

}  // namespace sot::solver
