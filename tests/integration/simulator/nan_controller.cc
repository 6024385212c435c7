// A faulty controller for the tests: half-sitting, except a NaN on CHEST_JOINT1 from
// t = 0.1 s and an out-of-limit HEAD_JOINT0 from t = 0.2 s. It says when it is stopped.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>

namespace {

class FaultyController final : public sot::simulator::Controller {
 public:
  explicit FaultyController(sot::simulator::RobotIo& io) : io_(io) {}
  void setModelName(const std::string&) override {}
  void setTimeStep(double) override {}
  void initialize() override {}
  void start() override { posture_ = io_.sensors().jointPositions; }
  void input() override {}
  void control() override {}
  void output() override {
    std::vector<double> reference = posture_;
    const std::vector<std::string>& names = io_.jointNames();
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (names[j] == "CHEST_JOINT1" && io_.sensors().time >= 0.1)
        reference[j] = std::numeric_limits<double>::quiet_NaN();
      if (names[j] == "HEAD_JOINT0" && io_.sensors().time >= 0.2) reference[j] = 10.0;
    }
    io_.setJointReferences(reference);
  }
  void stop() override { std::fprintf(stderr, "faulty controller: stopped at t=%.3f s\n", io_.sensors().time); }

 private:
  sot::simulator::RobotIo& io_;
  std::vector<double> posture_;
};

}  // namespace

extern "C" sot::simulator::Controller* sot_simulator_create_controller(sot::simulator::RobotIo& io) {
  return new FaultyController(io);
}
