// The operators of two inputs, sout = OPERATION(sin1, sin2): one entity class template, each
// operation a tag naming the signals' types and help texts. register.cc registers each under
// dynamic-graph's class name ("Add", "Substract", ...). The template is instantiated once, in
// binary_operator.cc.
#pragma once

#include <sot/graph/entity.hh>

#include <string>

namespace sot::core {

// Registered as "Add": sout = sin1 + sin2 (vectors of the same size).
struct VectorSum {
  using First = graph::Vector;
  using Second = graph::Vector;
  using Result = graph::Vector;
  static constexpr const char* kFirstHelp = "first term";
  static constexpr const char* kSecondHelp = "second term";
  static constexpr const char* kResultHelp = "sin1 + sin2";
  static void compute(const std::string& entity, const graph::Vector& first, const graph::Vector& second,
                      graph::Vector& out);
};

// Registered as "Substract" (dynamic-graph's spelling): sout = sin1 − sin2 (vectors of the same size).
struct VectorDifference {
  using First = graph::Vector;
  using Second = graph::Vector;
  using Result = graph::Vector;
  static constexpr const char* kFirstHelp = "the vector to subtract from";
  static constexpr const char* kSecondHelp = "the vector subtracted";
  static constexpr const char* kResultHelp = "sin1 - sin2";
  static void compute(const std::string& entity, const graph::Vector& first, const graph::Vector& second,
                      graph::Vector& out);
};

// Registered as "Multiply_matrix_vector": sout = sin1 · sin2, a matrix times a vector.
struct MatrixVectorProduct {
  using First = graph::Matrix;
  using Second = graph::Vector;
  using Result = graph::Vector;
  static constexpr const char* kFirstHelp = "the matrix";
  static constexpr const char* kSecondHelp = "the vector";
  static constexpr const char* kResultHelp = "sin1 · sin2";
  static void compute(const std::string& entity, const graph::Matrix& matrix, const graph::Vector& vector,
                      graph::Vector& out);
};

// Registered as "Multiply_of_homogeneous": sout = sin1 · sin2, the composition of two rigid
// transformations (the pose of a frame given in another frame's coordinates).
struct HomogeneousProduct {
  using First = graph::Homogeneous;
  using Second = graph::Homogeneous;
  using Result = graph::Homogeneous;
  static constexpr const char* kFirstHelp = "the left transformation";
  static constexpr const char* kSecondHelp = "the right transformation";
  static constexpr const char* kResultHelp = "sin1 · sin2";
  static void compute(const std::string& entity, const graph::Homogeneous& left, const graph::Homogeneous& right,
                      graph::Homogeneous& out);
};

// Registered as "Stack_of_vector": sout = [sin1; sin2].
struct VectorStack {
  using First = graph::Vector;
  using Second = graph::Vector;
  using Result = graph::Vector;
  static constexpr const char* kFirstHelp = "the upper part";
  static constexpr const char* kSecondHelp = "the lower part";
  static constexpr const char* kResultHelp = "[sin1; sin2]";
  static void compute(const std::string& entity, const graph::Vector& upper, const graph::Vector& lower,
                      graph::Vector& out);
};

template <class Operation> class BinaryOperator : public graph::Entity {
 public:
  explicit BinaryOperator(const std::string& name);

  graph::Input<typename Operation::First> sin1{this, "sin1", Operation::kFirstHelp};
  graph::Input<typename Operation::Second> sin2{this, "sin2", Operation::kSecondHelp};
  graph::Output<typename Operation::Result> sout{this, "sout", Operation::kResultHelp};
};

extern template class BinaryOperator<VectorSum>;
extern template class BinaryOperator<VectorDifference>;
extern template class BinaryOperator<MatrixVectorProduct>;
extern template class BinaryOperator<HomogeneousProduct>;
extern template class BinaryOperator<VectorStack>;

}  // namespace sot::core
