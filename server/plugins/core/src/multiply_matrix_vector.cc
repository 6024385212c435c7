#include <sot/core/multiply_matrix_vector.hh>

namespace sot::core {

Multiply_matrix_vector::Multiply_matrix_vector(const std::string& name) : Entity(name) {
  sout.computeWith([this](Vector& out, Time t) {
        const Matrix& m = sin1(t);
        const Vector& v = sin2(t);
        if (m.cols() != v.size()) {
          throw GraphError(this->name() + ".sout: sin1 has " + std::to_string(m.cols()) + " columns, sin2 " +
                           std::to_string(v.size()) + " entries");
        }
        out.resize(m.rows());
        out.noalias() = m * v;
      })
      .dependsOn(sin1, sin2);
}

}  // namespace sot::core
