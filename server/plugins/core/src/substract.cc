#include <sot/core/substract.hh>
#include <sot/core/operator_checks.hh>

namespace sot::core {

Substract::Substract(const std::string& name) : Entity(name) {
  sout.computeWith([this](Vector& out, Time t) {
        const Vector& a = sin1(t);
        const Vector& b = sin2(t);
        checkSameSize(this->name(), a.size(), b.size());
        out = a - b;
      })
      .dependsOn(sin1, sin2);
}

}  // namespace sot::core
