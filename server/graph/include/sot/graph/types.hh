// Value types carried by signals, and the error type of the engine.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

namespace sot::graph {

// The engine's clock: one tick per control period.
using Time = std::int64_t;

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Homogeneous = Eigen::Matrix4d;

class Entity;

// Selection flags: bit i selects row i. Bits past the written ones take `rest`,
// so the default (no bits written, rest = true) selects everything.
class Flags {
 public:
  static constexpr int kMaxBits = 64;
  Flags() = default;
  static Flags all() { return Flags(); }
  static Flags fromBits(std::string_view bits);  // throws GraphError on a non-0/1 character
  bool operator[](int i) const { return i < count_ ? ((bits_ >> i) & 1u) != 0 : rest_; }
  int count() const { return count_; }
  bool rest() const { return rest_; }
  // Number of selected rows among the first n.
  int selectedAmong(int n) const;
  bool operator==(const Flags&) const = default;

 private:
  std::uint64_t bits_ = 0;
  int count_ = 0;
  bool rest_ = true;
};

// A reference to another entity, e.g. a feature's desired feature (`sdes`).
struct EntityRef {
  Entity* entity = nullptr;
  bool operator==(const EntityRef&) const = default;
};

// The order of this enum is the order of the alternatives of Value.
enum class SignalType { Double, Int, Bool, Vector, Matrix, Homogeneous, Flags, String, EntityRef };

using Value = std::variant<double, int, bool, Vector, Matrix, Homogeneous, Flags, std::string, EntityRef>;

std::string_view typeName(SignalType type);

template <class T> constexpr SignalType signalTypeOf();
template <> constexpr SignalType signalTypeOf<double>() { return SignalType::Double; }
template <> constexpr SignalType signalTypeOf<int>() { return SignalType::Int; }
template <> constexpr SignalType signalTypeOf<bool>() { return SignalType::Bool; }
template <> constexpr SignalType signalTypeOf<Vector>() { return SignalType::Vector; }
template <> constexpr SignalType signalTypeOf<Matrix>() { return SignalType::Matrix; }
template <> constexpr SignalType signalTypeOf<Homogeneous>() { return SignalType::Homogeneous; }
template <> constexpr SignalType signalTypeOf<Flags>() { return SignalType::Flags; }
template <> constexpr SignalType signalTypeOf<std::string>() { return SignalType::String; }
template <> constexpr SignalType signalTypeOf<EntityRef>() { return SignalType::EntityRef; }

// Every failure of the engine: the message says what failed, where, and what was expected.
class GraphError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sot::graph
