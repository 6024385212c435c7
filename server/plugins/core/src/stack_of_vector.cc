#include <sot/core/stack_of_vector.hh>

namespace sot::core {

Stack_of_vector::Stack_of_vector(const std::string& name) : Entity(name) {
  sout.computeWith([this](Vector& out, Time t) {
        const Vector& a = sin1(t);
        const Vector& b = sin2(t);
        out.resize(a.size() + b.size());
        out << a, b;
      })
      .dependsOn(sin1, sin2);
}

}  // namespace sot::core
