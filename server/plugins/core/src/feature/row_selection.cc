#include <sot/core/feature/row_selection.hh>

namespace sot::core {

void selectRows(const graph::Vector& full, const graph::Flags& selection, graph::Vector& out) {
  const int n = static_cast<int>(full.size());
  out.resize(selection.selectedAmong(n));
  int row = 0;
  for (int i = 0; i < n; ++i) {
    if (selection[i]) out[row++] = full[i];
  }
}

void selectRows(const graph::Matrix& full, const graph::Flags& selection, graph::Matrix& out) {
  const int n = static_cast<int>(full.rows());
  out.resize(selection.selectedAmong(n), full.cols());
  int row = 0;
  for (int i = 0; i < n; ++i) {
    if (selection[i]) out.row(row++) = full.row(i);
  }
}

}  // namespace sot::core
