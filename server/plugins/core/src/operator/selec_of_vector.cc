#include <sot/core/operator/selec_of_vector.hh>

namespace sot::core {

Selec_of_vector::Selec_of_vector(const std::string& name) : graph::Entity(name) {
  sout.computeWith([this](graph::Vector& out, graph::Time t) {
        const graph::Vector& v = sin(t);
        const long end = end_ < 0 ? static_cast<long>(v.size()) : end_;
        if (end > v.size()) {
          throw graph::GraphError(this->name() + ".sout: selecting [" + std::to_string(first_) + ", " +
                                  std::to_string(end) + ") of a vector of " + std::to_string(v.size()) + " entries");
        }
        out = v.segment(first_, end - first_);
      })
      .dependsOn(sin);
  addCommand("selec", {{"MIN", graph::ArgKind::Integer}, {"MAX", graph::ArgKind::Integer}},
             "keep the entries MIN to MAX-1", [this](const graph::CommandArgs& args) {
               select(args.integer(0), args.integer(1));
               return std::string();
             });
}

void Selec_of_vector::select(long first, long end) {
  if (first < 0 || end < first) {
    throw graph::GraphError(this->name() + ".selec: expected 0 <= MIN <= MAX, got " + std::to_string(first) + " " +
                            std::to_string(end));
  }
  first_ = first;
  end_ = end;
  sout.invalidate();
}

}  // namespace sot::core
