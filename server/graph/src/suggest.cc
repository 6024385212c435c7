#include <sot/graph/suggest.hh>

#include <algorithm>
#include <cctype>

namespace sot::graph {
namespace {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<std::string> nearestNames(std::string_view wrong, const std::vector<std::string>& candidates,
                                      std::size_t limit) {
  // Close enough to be a typo: a third of the longer name, at least 2 edits. A word longer than
  // any name is no typo of one, and measuring it would cost its length times every name's.
  constexpr std::size_t kLongestTypo = 256;
  if (wrong.size() > kLongestTypo) return {};
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(wrong, c);
    const std::size_t allowed = std::max<std::size_t>(2, std::max(wrong.size(), c.size()) / 3);
    const bool prefix = !wrong.empty() && c.size() > wrong.size() && c.compare(0, wrong.size(), wrong) == 0;
    if (d <= allowed || prefix) scored.emplace_back(prefix ? std::min(d, std::size_t{1}) : d, c);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  // Only the best matches: one more edit than the closest still counts, more does not.
  std::vector<std::string> names;
  for (std::size_t i = 0; i < scored.size() && i < limit && scored[i].first <= scored[0].first + 1; ++i) {
    names.push_back(scored[i].second);
  }
  return names;
}

std::string didYouMean(std::string_view wrong, const std::vector<std::string>& candidates) {
  const std::vector<std::string> near = nearestNames(wrong, candidates);
  if (near.empty()) return "";
  std::string text = " — did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (i > 0) text += i + 1 == near.size() ? " or " : ", ";
    text += "'" + near[i] + "'";
  }
  return text + "?";
}

}  // namespace sot::graph
