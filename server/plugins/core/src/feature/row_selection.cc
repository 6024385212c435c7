#include <sot/core/feature/row_selection.hh>
#include <sot/solver/copy_rows.hh>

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
  // By runs of selected rows: a run's copy goes down each column, where a row copy would stride
  // across the columns of both matrices.
  int row = 0;
  for (int i = 0; i < n;) {
    if (!selection[i]) {
      ++i;
      continue;
    }
    int end = i + 1;
    while (end < n && selection[end]) ++end;
    solver::copyRows(full, i, out, row, end - i);
    row += end - i;
    i = end;
  }
}

}  // namespace sot::core
