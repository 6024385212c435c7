#pragma once
// The case study's controller on the simulated HRP-2 in one process, driven from the test's
// thread: scripts/case-study.sot loaded, commands run between two ticks as the coshell's are, and
// the persons of the scene holding the wrists. What the walking-with-a-person tests share.
#include <sot/graph/engine.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/signal.hh>
#include <sot/openhrp/sot_controller.hh>
#include <sot/simulator/control_loop.hh>
#include <sot/simulator/scene.hh>
#include <sot/simulator/simulated_robot_io.hh>
#include <sot/simulator/simulation.hh>

#include <chrono>
#include <future>
#include <mutex>
#include <string>

#include "source_tree.hh"

namespace sot::testing {

inline constexpr const char* kWrists[2] = {"RARM_FORCE_SENSOR", "LARM_FORCE_SENSOR"};

// Where `frame` is in the frame of the waist (BODY), on the simulated robot.
inline Eigen::Vector3d inWaist(const simulator::Simulation& simulation, const char* frame) {
  return simulation.framePose("BODY").inverse() * simulation.framePose(frame).translation();
}

struct SotInTheLoop {
  simulator::Simulation simulation;
  simulator::SimulatedRobotIo io;
  openhrp::SotController controller;
  std::mutex mutex;
  simulator::ControlLoop loop;
  graph::Engine& engine;

  explicit SotInTheLoop(const simulator::Scene& scene)
      : simulation(scene),
        io(simulation, {{"script", test::sourceTreePath("scripts/case-study.sot")}}),
        controller(io),
        loop(simulation, mutex, &controller, &io),
        engine(controller.engine()) {
    controller.interpreter().setLoopHoldLimit(std::chrono::milliseconds(100));
    loop.start();
  }
  ~SotInTheLoop() { loop.stop(); }
  // Runs script text between two ticks, the loop going on meanwhile; its errors are thrown.
  std::string runText(const std::string& text) {
    std::future<std::string> done = engine.post([this, text] { return controller.interpreter().runText(text); });
    while (done.wait_for(std::chrono::seconds(0)) != std::future_status::ready) loop.runPeriod();
    return done.get();
  }
  template <class T> const T& read(const std::string& path) {
    return static_cast<graph::Output<T>&>(engine.pool().signal(path))(engine.time());
  }
};

// The case study's scene with its persons taken away (a test adds its own).
inline simulator::Scene sceneWithoutPersons() {
  simulator::Scene scene = simulator::loadScene(test::sourceTreePath("simulator/scenes/case-study.scene"));
  scene.persons.clear();
  return scene;
}

}  // namespace sot::testing
