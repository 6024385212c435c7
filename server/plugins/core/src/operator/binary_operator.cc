#include <sot/core/operator/binary_operator.hh>

namespace sot::core {
namespace {

// Throws "NAME.sout: sin1 has A entries, sin2 has B" unless the sizes agree.
void checkSameSize(const std::string& entity, Eigen::Index first, Eigen::Index second) {
  if (first != second) {
    throw graph::GraphError(entity + ".sout: sin1 has " + std::to_string(first) + " entries, sin2 has " +
                            std::to_string(second));
  }
}

}  // namespace

void VectorSum::compute(const std::string& entity, const graph::Vector& first, const graph::Vector& second,
                        graph::Vector& out) {
  checkSameSize(entity, first.size(), second.size());
  out = first + second;
}

void VectorDifference::compute(const std::string& entity, const graph::Vector& first, const graph::Vector& second,
                               graph::Vector& out) {
  checkSameSize(entity, first.size(), second.size());
  out = first - second;
}

void MatrixVectorProduct::compute(const std::string& entity, const graph::Matrix& matrix, const graph::Vector& vector,
                                  graph::Vector& out) {
  if (matrix.cols() != vector.size()) {
    throw graph::GraphError(entity + ".sout: sin1 has " + std::to_string(matrix.cols()) + " columns, sin2 " +
                            std::to_string(vector.size()) + " entries");
  }
  out.resize(matrix.rows());
  out.noalias() = matrix * vector;
}

void HomogeneousProduct::compute(const std::string&, const graph::Homogeneous& left, const graph::Homogeneous& right,
                                 graph::Homogeneous& out) {
  out.noalias() = left * right;
}

void VectorStack::compute(const std::string&, const graph::Vector& upper, const graph::Vector& lower,
                          graph::Vector& out) {
  out.resize(upper.size() + lower.size());
  out << upper, lower;
}

template <class Operation> BinaryOperator<Operation>::BinaryOperator(const std::string& name) : graph::Entity(name) {
  sout.computeWith([this](typename Operation::Result& out, graph::Time t) {
        // Named first so that sin1 is always read before sin2.
        const typename Operation::First& first = sin1(t);
        const typename Operation::Second& second = sin2(t);
        Operation::compute(this->name(), first, second, out);
      })
      .dependsOn(sin1, sin2);
}

template class BinaryOperator<VectorSum>;
template class BinaryOperator<VectorDifference>;
template class BinaryOperator<MatrixVectorProduct>;
template class BinaryOperator<HomogeneousProduct>;
template class BinaryOperator<VectorStack>;

}  // namespace sot::core
