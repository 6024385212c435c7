// A Dynamic entity on HRP-2, made through the engine as a script would, and the model library
// loaded separately as the reference.
#pragma once

#include <sot/graph/engine.hh>
#include <sot/model/load_urdf.hh>

#include <gtest/gtest.h>

#include "hrp2_half_sitting.hh"
#include "source_tree.hh"

#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace sot::dynamic::test {

inline std::string hrp2Urdf() { return sot::test::hrp2UrdfPath(); }

using sot::test::halfSitting;

inline graph::Vector randomVector(int size, unsigned seed, double scale) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-scale, scale);
  graph::Vector v(size);
  for (int i = 0; i < size; ++i) v[i] = uniform(generator);
  return v;
}

// Away from half-sitting's symmetries, pitch kept far from ±π/2.
inline graph::Vector randomState(unsigned seed) {
  graph::Vector q = halfSitting() + randomVector(36, seed, 0.4);
  q[4] *= 0.3;
  return q;
}

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

class DynamicTest : public ::testing::Test {
 protected:
  void SetUp() override {
    engine.plugins().load("sot-dynamic");
    dyn = &engine.pool().create("Dynamic", "dyn");
    command("load", {"hrp2"});
  }

  std::string command(const std::string& name, const std::vector<std::string>& args = {}) {
    return dyn->runCommand(name, args);
  }
  template <class T> graph::Output<T>& output(const std::string& name) {
    return dynamic_cast<graph::Output<T>&>(dyn->signal(name));
  }
  graph::Input<graph::Vector>& input(const std::string& name) {
    return dynamic_cast<graph::Input<graph::Vector>&>(dyn->signal(name));
  }
  // How many times `what` was computed, from the entity's `computations` command.
  long computations(const std::string& what) {
    const std::string text = "\n" + command("computations");
    const std::size_t at = text.find("\n" + what + " ");
    if (at == std::string::npos) return -1;
    return std::stol(text.substr(at + what.size() + 2));
  }

  graph::Engine engine;
  graph::Entity* dyn = nullptr;
  const model::Model reference = model::loadUrdf(hrp2Urdf());
};

}  // namespace sot::dynamic::test
