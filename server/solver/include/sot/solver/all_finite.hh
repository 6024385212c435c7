#pragma once
// Eigen's allFinite, vectorised: x − x is 0 for a finite x and NaN otherwise, and a NaN stays in
// the sum. Eigen's tests each entry in turn, a noticeable share of a tick for the 36 × 36
// matrices checked there (the inertia's factor, by the weighted solve and by each force task).

#include <Eigen/Core>

namespace sot::solver {

inline bool allFinite(const Eigen::MatrixXd& matrix) { return (matrix.array() - matrix.array()).sum() == 0; }

}  // namespace sot::solver
