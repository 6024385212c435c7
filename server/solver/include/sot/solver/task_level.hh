// One priority level of a stack, as the solvers take it: a Jacobian and a desired rate.
#pragma once

#include <Eigen/Core>

namespace sot::solver {

/// One priority level of the stack: the solver asks J·q̇ = ė* at this level, as well as the
/// levels above allow. The references must stay alive during `solve`.
struct TaskLevel {
  Eigen::Ref<const Eigen::MatrixXd> jacobian;     ///< J_i, m_i × n
  Eigen::Ref<const Eigen::VectorXd> desiredRate;  ///< ė*_i, m_i
};

}  // namespace sot::solver
