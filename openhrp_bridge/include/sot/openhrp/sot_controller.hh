// The Stack of Tasks as the controller of the simulated robot (OpenHRP's Controller shape).
//
// initialize(): loads the robot model, creates the `OpenHRP` device entity from the robot's
//   current sensors, starts the coshell when a naming service is given, runs the init script.
// start(): the control loop owns the engine from now on (commands wait for the next tick).
// input() / control() / output(): sensors into the device, one tick of the graph, the joint
//   part of the integrated state out as references.
//
// Options (sot-simulator --controller-option KEY=VALUE):
//   script=FILE          init script run at initialize()
//   naming=HOST:PORT     register the coshell in this naming service (default: no coshell)
//   coshell=CTX/NAME     where to bind it (default sot/coshell)
//   timing=FILE          write the per-period durations (µs) at stop()
#pragma once

#include <sot/graph/engine.hh>
#include <sot/openhrp/device.hh>
#include <sot/script/interpreter.hh>
#include <sot/simulator/controller.hh>

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

namespace sot::coshell {
class CoshellServer;
}

namespace sot::openhrp {

// Per-period cost of input+control+output, and the period itself: the time from the start of the
// previous input() (0 for the first), how regularly the loop calls the controller.
struct PeriodTimes {
  std::vector<float> microseconds;  // reserved once: recording does not allocate
  std::vector<float> intervals;     // as many, reserved alike
  double percentile(double p) const;
  std::size_t over(double limitMicroseconds) const;
};

class SotController final : public simulator::Controller {
 public:
  explicit SotController(simulator::RobotIo& io);
  ~SotController() override;

  void setModelName(const std::string& name) override;
  void setTimeStep(double seconds) override;
  void initialize() override;
  void start() override;
  void input() override;
  void control() override;
  void output() override;
  void stop() override;

  graph::Engine& engine() { return engine_; }
  script::Interpreter& interpreter() { return interpreter_; }
  Device& device() { return *device_; }
  const PeriodTimes& periodTimes() const { return times_; }

 private:
  void readSensors();

  simulator::RobotIo& io_;
  graph::Engine engine_;
  script::Interpreter interpreter_{engine_};
  Device* device_ = nullptr;
  std::unique_ptr<coshell::CoshellServer> coshell_;
  std::optional<graph::Engine::LoopOwnership> loop_;
  std::string modelName_ = "HRP2";
  std::vector<double> references_;
  PeriodTimes times_;
  std::chrono::steady_clock::time_point periodStart_;
  float interval_ = 0;
};

}  // namespace sot::openhrp
