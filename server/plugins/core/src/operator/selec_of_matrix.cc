#include <sot/core/operator/selec_of_matrix.hh>

namespace sot::core {

Selec_of_matrix::Selec_of_matrix(const std::string& name) : graph::Entity(name) {
  sout.computeWith([this](graph::Matrix& out, graph::Time t) {
        const graph::Matrix& m = sin(t);
        const long rowEnd = rowEnd_ < 0 ? static_cast<long>(m.rows()) : rowEnd_;
        const long colEnd = colEnd_ < 0 ? static_cast<long>(m.cols()) : colEnd_;
        if (rowEnd > m.rows() || colEnd > m.cols()) {
          throw graph::GraphError(this->name() + ".sout: selecting rows [" + std::to_string(rowFirst_) + ", " +
                                  std::to_string(rowEnd) + ") and columns [" + std::to_string(colFirst_) + ", " +
                                  std::to_string(colEnd) + ") of a " + std::to_string(m.rows()) + "×" +
                                  std::to_string(m.cols()) + " matrix");
        }
        out = m.block(rowFirst_, colFirst_, rowEnd - rowFirst_, colEnd - colFirst_);
      })
      .dependsOn(sin);
  addCommand("selec",
             {{"ROWMIN", graph::ArgKind::Integer},
              {"ROWMAX", graph::ArgKind::Integer},
              {"COLMIN", graph::ArgKind::Integer},
              {"COLMAX", graph::ArgKind::Integer}},
             "keep rows ROWMIN to ROWMAX-1 and columns COLMIN to COLMAX-1", [this](const graph::CommandArgs& args) {
               select(args.integer(0), args.integer(1), args.integer(2), args.integer(3));
               return std::string();
             });
}

void Selec_of_matrix::select(long rowFirst, long rowEnd, long colFirst, long colEnd) {
  if (rowFirst < 0 || rowEnd < rowFirst || colFirst < 0 || colEnd < colFirst) {
    throw graph::GraphError(this->name() + ".selec: expected 0 <= ROWMIN <= ROWMAX and 0 <= COLMIN <= COLMAX, got " +
                            std::to_string(rowFirst) + " " + std::to_string(rowEnd) + " " + std::to_string(colFirst) +
                            " " + std::to_string(colEnd));
  }
  rowFirst_ = rowFirst;
  rowEnd_ = rowEnd;
  colFirst_ = colFirst;
  colEnd_ = colEnd;
  sout.invalidate();
}

}  // namespace sot::core
