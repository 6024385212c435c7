// The error a solver throws on input that cannot give a meaningful velocity.
#pragma once

#include <stdexcept>
#include <string>

namespace sot::solver {

/// Thrown by `solve` when its input cannot give a meaningful velocity. The message names the
/// level (0 = highest priority) and, for a size error, both sizes.
class SolverInputError : public std::invalid_argument {
 public:
  enum class Reason {
    WrongSize,            ///< a Jacobian, rate or weight does not match the others
    NotFinite,            ///< NaN or infinity in a Jacobian, a rate, the weight or the damping
    NotPositiveDefinite,  ///< the weight is not symmetric positive definite
    NegativeDamping,      ///< damping < 0
  };

  /// `level` is -1 when the error is about the weight or the damping rather than one level.
  SolverInputError(Reason reason, int level, const std::string& what);

  Reason reason() const { return reason_; }
  int level() const { return level_; }

 private:
  Reason reason_;
  int level_;
};

}  // namespace sot::solver
