// "did you mean" for unknown names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sot::graph {

// The candidates nearest to `wrong` (edit distance), best first, at most `limit`.
std::vector<std::string> nearestNames(std::string_view wrong, const std::vector<std::string>& candidates,
                                      std::size_t limit = 3);
// " — did you mean 'a' or 'b'?" or an empty string when nothing is close.
std::string didYouMean(std::string_view wrong, const std::vector<std::string>& candidates);

}  // namespace sot::graph
