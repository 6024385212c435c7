#include <sot/solver/solver_input_error.hh>

namespace sot::solver {

SolverInputError::SolverInputError(Reason reason, int level, const std::string& what)
    : std::invalid_argument(level >= 0 ? "solver: level " + std::to_string(level) + ": " + what : "solver: " + what),
      reason_(reason),
      level_(level) {}

}  // namespace sot::solver
