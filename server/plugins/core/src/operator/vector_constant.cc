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

VectorConstant::VectorConstant(const std::string& name) : graph::Entity(name) {
  sout.computeWith([this](graph::Vector& out, graph::Time) { out = value_; });
  addCommand("resize", {{"N", graph::ArgKind::Integer}}, "N zeros", [this](const graph::CommandArgs& args) {
    const long n = args.integer(0);
    if (n < 0 || n > 1000000) throw graph::GraphError(args.where() + ": N must be in [0, 1e6], got " + args.text(0));
    setValue(graph::Vector::Zero(n));
    return std::string();
  });
  addCommand("fill", {{"X", graph::ArgKind::Number}}, "every entry = X", [this](const graph::CommandArgs& args) {
    setValue(graph::Vector::Constant(value_.size(), args.number(0)));
    return std::string();
  });
  addCommand(
      "set", {{"VECTOR", graph::ArgKind::Rest}}, "the value, e.g. [3](0,0,1)", [this](const graph::CommandArgs& args) {
        setValue(std::get<graph::Vector>(graph::parseValue(graph::SignalType::Vector, joined(args.rest(0)), nullptr)));
        return std::string();
      });
}

void VectorConstant::setValue(const graph::Vector& value) {
  value_ = value;
  sout.invalidate();
}

}  // namespace sot::core
