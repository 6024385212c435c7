#include <sot/core/operator/selec_of_vector.hh>

namespace sot::core {

Selec_of_vector::Selec_of_vector(const std::string& name) : Entity(name) {
  sout.computeWith([this](Vector& out, Time t) {
        const Vector& v = sin(t);
        const long end = end_ < 0 ? static_cast<long>(v.size()) : end_;
        if (end > v.size()) {
          throw GraphError(this->name() + ".sout: selecting [" + std::to_string(first_) + ", " + std::to_string(end) +
                           ") of a vector of " + std::to_string(v.size()) + " entries");
        }
        out = v.segment(first_, end - first_);
      })
      .dependsOn(sin);
  addCommand("selec", {{"MIN", ArgKind::Integer}, {"MAX", ArgKind::Integer}},
             "keep the entries MIN to MAX-1", [this](const CommandArgs& args) {
               select(args.integer(0), args.integer(1));
               return std::string();
             });
}

void Selec_of_vector::select(long first, long end) {
  if (first < 0 || end < first) {
    throw GraphError(this->name() + ".selec: expected 0 <= MIN <= MAX, got " + std::to_string(first) + " " +
                     std::to_string(end));
  }
  first_ = first;
  end_ = end;
  sout.invalidate();
}

}  // namespace sot::core
