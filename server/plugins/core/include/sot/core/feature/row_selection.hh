// Keeping the rows chosen by selection flags, into a buffer that is reused from tick to tick.
#pragma once

#include <sot/graph/types.hh>

namespace sot::core {

void selectRows(const Vector& full, const Flags& selection, Vector& out);
void selectRows(const Matrix& full, const Flags& selection, Matrix& out);

}  // namespace sot::core
