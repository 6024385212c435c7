// A controller plugin that holds HRP-2's half-sitting posture (docs/architecture.md §5): joints it
// does not know keep the angle their encoder read at start().
#include <map>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>

namespace {

using sot::simulator::RobotIo;

const std::map<std::string, double> kHalfSitting{
    {"RLEG_JOINT0", 0.0},       {"RLEG_JOINT1", 0.0},      {"RLEG_JOINT2", -0.453786}, {"RLEG_JOINT3", 0.872665},
    {"RLEG_JOINT4", -0.418879}, {"RLEG_JOINT5", 0.0},      {"LLEG_JOINT0", 0.0},       {"LLEG_JOINT1", 0.0},
    {"LLEG_JOINT2", -0.453786}, {"LLEG_JOINT3", 0.872665}, {"LLEG_JOINT4", -0.418879}, {"LLEG_JOINT5", 0.0},
    {"CHEST_JOINT0", 0.0},      {"CHEST_JOINT1", 0.0},     {"HEAD_JOINT0", 0.0},       {"HEAD_JOINT1", 0.0},
    {"RARM_JOINT0", 0.261799},  {"RARM_JOINT1", -0.17453}, {"RARM_JOINT2", 0.0},       {"RARM_JOINT3", -0.523599},
    {"RARM_JOINT4", 0.0},       {"RARM_JOINT5", 0.0},      {"RARM_JOINT6", 0.1},       {"LARM_JOINT0", 0.261799},
    {"LARM_JOINT1", 0.17453},   {"LARM_JOINT2", 0.0},      {"LARM_JOINT3", -0.523599}, {"LARM_JOINT4", 0.0},
    {"LARM_JOINT5", 0.0},       {"LARM_JOINT6", 0.1}};

class HoldPostureController final : public sot::simulator::Controller {
 public:
  explicit HoldPostureController(RobotIo& io) : io_(io) {}

  void setModelName(const std::string&) override {}
  void setTimeStep(double) override {}
  void initialize() override {}
  void start() override {
    posture_.clear();
    const std::vector<std::string>& names = io_.jointNames();
    for (std::size_t j = 0; j < names.size(); ++j) {
      const auto known = kHalfSitting.find(names[j]);
      posture_.push_back(known != kHalfSitting.end() ? known->second : io_.sensors().jointPositions[j]);
    }
  }
  void input() override {}
  void control() override {}
  void output() override { io_.setJointReferences(posture_); }
  void stop() override {}

 private:
  RobotIo& io_;
  std::vector<double> posture_;
};

}  // namespace

extern "C" sot::simulator::Controller* sot_simulator_create_controller(sot::simulator::RobotIo& io) {
  return new HoldPostureController(io);
}
