#include <sot/core/multiply_of_homogeneous.hh>

namespace sot::core {

Multiply_of_homogeneous::Multiply_of_homogeneous(const std::string& name) : Entity(name) {
  sout.computeWith([this](Homogeneous& out, Time t) { out.noalias() = sin1(t) * sin2(t); }).dependsOn(sin1, sin2);
}

}  // namespace sot::core
