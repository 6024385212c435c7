#include <sot/core/operator/vector_constant.hh>

#include <sot/graph/value_text.hh>

namespace sot::core {
namespace {

std::string joined(std::span<const std::string> words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

}  // namespace

VectorConstant::VectorConstant(const std::string& name) : Entity(name) {
  sout.computeWith([this](Vector& out, Time) { out = value_; });
  addCommand("resize", {{"N", ArgKind::Integer}}, "N zeros", [this](const CommandArgs& args) {
    const long n = args.integer(0);
    if (n < 0 || n > 1000000) throw GraphError(args.where() + ": N must be in [0, 1e6], got " + args.text(0));
    setValue(Vector::Zero(n));
    return std::string();
  });
  addCommand("fill", {{"X", ArgKind::Number}}, "every entry = X", [this](const CommandArgs& args) {
    setValue(Vector::Constant(value_.size(), args.number(0)));
    return std::string();
  });
  addCommand("set", {{"VECTOR", ArgKind::Rest}}, "the value, e.g. [3](0,0,1)", [this](const CommandArgs& args) {
    setValue(std::get<Vector>(parseValue(SignalType::Vector, joined(args.rest(0)), nullptr)));
    return std::string();
  });
}

void VectorConstant::setValue(const Vector& value) {
  value_ = value;
  sout.invalidate();
}

}  // namespace sot::core
