#include <sot/model/model.hh>

#include <algorithm>
#include <numeric>

#include <sot/model/model_error.hh>

namespace sot::model {
namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

template <class Names> std::string unknownName(const std::string& kind, const std::string& name,
                                               const std::string& source, const Names& names) {
  std::string message = "unknown " + kind + " '" + name + "' in " + source;
  const auto closest = std::min_element(names.begin(), names.end(), [&](const auto& a, const auto& b) {
    return editDistance(name, a) < editDistance(name, b);
  });
  if (closest != names.end() && editDistance(name, *closest) <= std::max<std::size_t>(2, name.size() / 3)) {
    message += " — did you mean " + *closest + "?";
  }
  return message;
}

}  // namespace

int Model::jointIndex(const std::string& name) const {
  const auto it = std::find(jointNames.begin(), jointNames.end(), name);
  if (it == jointNames.end()) throw ModelError(unknownName("joint", name, source, jointNames));
  return static_cast<int>(it - jointNames.begin()) + 1;
}

int Model::frameIndex(const std::string& name) const {
  const auto it = std::find_if(frames.begin(), frames.end(), [&](const Frame& f) { return f.name == name; });
  if (it == frames.end()) {
    std::vector<std::string> names;
    for (const Frame& f : frames) names.push_back(f.name);
    throw ModelError(unknownName("frame", name, source, names));
  }
  return static_cast<int>(it - frames.begin());
}

int Model::bodyOfJoint(int rank) const {
  if (rank < 0 || rank >= static_cast<int>(bodyOfRank.size())) {
    throw ModelError("joint rank " + std::to_string(rank) + " out of range in " + source +
                     ": ranks go from 0 (free-flyer) to " + std::to_string(bodyOfRank.size() - 1));
  }
  return bodyOfRank[static_cast<std::size_t>(rank)];
}

int Model::stateIndexOfJoint(int rank) const {
  bodyOfJoint(rank);
  return rank == 0 ? 0 : 5 + rank;
}

void Model::checkStateSize(Eigen::Index size, const char* what) const {
  if (size != nq) {
    throw ModelError(std::string(what) + " has " + std::to_string(size) + " entries, " + source + " expects " +
                     std::to_string(nq) + " (6 free-flyer + " + std::to_string(nq - 6) + " joints)");
  }
}

}  // namespace sot::model
