#include <sot/core/operator/matrix_constant.hh>

#include <sot/graph/value_text.hh>

namespace sot::core {

MatrixConstant::MatrixConstant(const std::string& name) : graph::Entity(name) {
  sout.computeWith([this](graph::Matrix& out, graph::Time) { out = value_; });
  addCommand("resize", {{"ROWS", graph::ArgKind::Integer}, {"COLS", graph::ArgKind::Integer}}, "ROWS×COLS zeros",
             [this](const graph::CommandArgs& args) {
               const long rows = args.integer(0);
               const long cols = args.integer(1);
               if (rows < 0 || cols < 0 || rows * cols > 1000000) {
                 throw graph::GraphError(args.where() + ": expected ROWS, COLS >= 0 and at most 1e6 entries");
               }
               setValue(graph::Matrix::Zero(rows, cols));
               return std::string();
             });
  addCommand("fill", {{"X", graph::ArgKind::Number}}, "every entry = X", [this](const graph::CommandArgs& args) {
    setValue(graph::Matrix::Constant(value_.rows(), value_.cols(), args.number(0)));
    return std::string();
  });
  addCommand("eye", {}, "the identity of the current size (ones on the diagonal)", [this](const graph::CommandArgs&) {
    setValue(graph::Matrix::Identity(value_.rows(), value_.cols()));
    return std::string();
  });
  addCommand("set", {{"MATRIX", graph::ArgKind::Rest}}, "the value, e.g. [2,2]((1,0),(0,1))",
             [this](const graph::CommandArgs& args) {
               std::string text;
               for (const std::string& w : args.rest(0)) text += (text.empty() ? "" : " ") + w;
               setValue(std::get<graph::Matrix>(graph::parseValue(graph::SignalType::Matrix, text, nullptr)));
               return std::string();
             });
}

void MatrixConstant::setValue(const graph::Matrix& value) {
  value_ = value;
  sout.invalidate();
}

}  // namespace sot::core
