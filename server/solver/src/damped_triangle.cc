#include "damped_triangle.hh"

#include <cmath>

namespace sot::solver {
namespace {

// sqrt(a² + b²): the plain formula where it cannot overflow or underflow (every entry of a
// control law), std::hypot (several times slower) elsewhere.
double radiusOf(double a, double b) {
  const double squared = a * a + b * b;
  if (squared > 1e-300 && squared < 1e300) [[likely]]
    return std::sqrt(squared);
  return std::hypot(a, b);
}

}  // namespace

void DampedTriangle::reserve(int maxSize) {
  if (triangle_.rows() < maxSize) {
    triangle_.resize(maxSize, maxSize);
    target_.resize(maxSize);
    dampingRow_.resize(maxSize);
  }
}

void DampedTriangle::solveUpper(const Eigen::Ref<const Eigen::MatrixXd>& upper,
                                const Eigen::Ref<const Eigen::VectorXd>& target, double damping,
                                Eigen::Ref<Eigen::VectorXd> solution) {
  const Eigen::Index size = upper.rows();
  reserve(static_cast<int>(size));
  triangle_.topLeftCorner(size, size) = upper.triangularView<Eigen::Upper>();
  target_.head(size) = target;
  solveLoaded(size, damping);
  solution = target_.head(size);
}

void DampedTriangle::solveLower(const Eigen::Ref<const Eigen::MatrixXd>& lower,
                                const Eigen::Ref<const Eigen::VectorXd>& target, double damping,
                                Eigen::Ref<Eigen::VectorXd> solution) {
  const Eigen::Index size = lower.rows();
  reserve(static_cast<int>(size));
  auto triangle = triangle_.topLeftCorner(size, size);
  triangle = lower.reverse();
  triangle.triangularView<Eigen::StrictlyLower>().setZero();
  target_.head(size) = target.reverse();
  solveLoaded(size, damping);
  solution = target_.head(size).reverse();
}

// On return target_ holds z.
void DampedTriangle::solveLoaded(Eigen::Index size, double damping) {
  auto triangle = triangle_.topLeftCorner(size, size);
  auto rhs = target_.head(size);
  for (Eigen::Index i = 0; i < size && damping > 0; ++i) {
    dampingRow_.segment(i, size - i).setZero();
    dampingRow_[i] = damping;
    double rowTarget = 0;
    for (Eigen::Index j = i; j < size; ++j) {
      const double entry = dampingRow_[j];
      if (entry == 0) continue;
      const double radius = radiusOf(triangle(j, j), entry);
      const double c = triangle(j, j) / radius;
      const double s = entry / radius;
      double* pivotRow = &triangle(j, j);
      double* other = &dampingRow_[j];
      for (Eigen::Index k = 0; k < size - j; ++k) {
        const double top = pivotRow[k];
        pivotRow[k] = c * top + s * other[k];
        other[k] = c * other[k] - s * top;
      }
      const double top = rhs[j];
      rhs[j] = c * top + s * rowTarget;
      rowTarget = c * rowTarget - s * top;
    }
  }
  triangle.triangularView<Eigen::Upper>().solveInPlace(rhs);
}

}  // namespace sot::solver
