#include <sot/dynamic/operational_point.hh>

#include <sot/graph/suggest.hh>
#include <sot/model/model_error.hh>

#include <algorithm>
#include <charconv>

namespace sot::dynamic {
namespace {

int frameOfBody(const model::Model& model, int body) {
  return model.frameIndex(model.bodies[static_cast<std::size_t>(body)].name);
}

bool isFrameName(const model::Model& model, const std::string& name) {
  return std::any_of(model.frames.begin(), model.frames.end(), [&](const model::Frame& f) { return f.name == name; });
}

}  // namespace

int resolveOperationalPoint(const model::Model& model, const std::string& target) {
  try {
    int rank = 0;
    const char* end = target.data() + target.size();
    const auto [stop, error] = std::from_chars(target.data(), end, rank);
    if (!target.empty() && error == std::errc() && stop == end) return frameOfBody(model, model.bodyOfJoint(rank));
    if (std::find(model.jointNames.begin(), model.jointNames.end(), target) != model.jointNames.end()) {
      return frameOfBody(model, model.bodyOfJoint(model.jointIndex(target)));
    }
    if (isFrameName(model, target)) return model.frameIndex(target);
  } catch (const model::ModelError& e) {
    throw graph::GraphError(e.what());
  }
  std::vector<std::string> names = model.jointNames;
  for (const model::Frame& f : model.frames) names.push_back(f.name);
  throw graph::GraphError("unknown joint or frame '" + target + "' in " + model.source +
                          graph::didYouMean(target, names) + " (give a joint rank from 0 to " +
                          std::to_string(model.jointNames.size()) + ", a joint name or a frame name)");
}

}  // namespace sot::dynamic
