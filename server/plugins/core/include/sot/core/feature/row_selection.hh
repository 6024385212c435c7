// Keeping the rows chosen by selection flags, into a buffer that is reused from tick to tick.
#pragma once

#include <sot/graph/types.hh>

namespace sot::core {

void selectRows(const graph::Vector& full, const graph::Flags& selection, graph::Vector& out);
void selectRows(const graph::Matrix& full, const graph::Flags& selection, graph::Matrix& out);

}  // namespace sot::core
