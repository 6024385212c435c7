#include <sot/graph/types.hh>

namespace sot::graph {

Flags Flags::fromBits(std::string_view bits) {
  if (bits.size() > static_cast<std::size_t>(kMaxBits)) {
    throw GraphError("flags: at most " + std::to_string(kMaxBits) + " bits, got " + std::to_string(bits.size()));
  }
  Flags flags;
  flags.rest_ = false;
  flags.count_ = static_cast<int>(bits.size());
  for (std::size_t i = 0; i < bits.size(); ++i) {
    if (bits[i] == '1') {
      flags.bits_ |= std::uint64_t{1} << i;
    } else if (bits[i] != '0') {
      throw GraphError("flags: character " + std::to_string(i + 1) + " is '" + std::string(1, bits[i]) +
                       "'; expected 0 or 1");
    }
  }
  return flags;
}

int Flags::selectedAmong(int n) const {
  int selected = 0;
  for (int i = 0; i < n; ++i) selected += (*this)[i] ? 1 : 0;
  return selected;
}

std::string_view typeName(SignalType type) {
  switch (type) {
    case SignalType::Double: return "double";
    case SignalType::Int: return "int";
    case SignalType::Bool: return "bool";
    case SignalType::Vector: return "vector";
    case SignalType::Matrix: return "matrix";
    case SignalType::Homogeneous: return "homogeneous matrix";
    case SignalType::Flags: return "flags";
    case SignalType::String: return "string";
    case SignalType::EntityRef: return "entity reference";
  }
  return "unknown";
}

}  // namespace sot::graph
