#pragma once
// The RobotIo of a controller served over CORBA: sensors fetched from the simulator's
// DynamicsSimulator at input(), references sent to it at output().

#include <map>
#include <string>
#include <vector>

#include "OpenHRP.hh"
#include <sot/simulator/controller.hh>

namespace sot::simulator::corba {

class RemoteRobotIo final : public RobotIo {
 public:
  explicit RemoteRobotIo(std::map<std::string, std::string> options);

  void attach(OpenHRP::DynamicsSimulator_ptr simulator);
  // Fetches the joint names and the model path of `character`.
  void setCharacter(const std::string& character);
  void fetchSensors();
  void sendReferences();

  const SensorState& sensors() const override { return sensors_; }
  void setJointReferences(const std::vector<double>& positions) override;
  const std::vector<std::string>& jointNames() const override { return jointNames_; }
  std::string modelPath() const override { return modelPath_; }
  const std::map<std::string, std::string>& options() const override { return options_; }

 private:
  OpenHRP::DynamicsSimulator_var simulator_;
  std::string character_;
  std::map<std::string, std::string> options_;
  std::vector<std::string> jointNames_;
  std::string modelPath_;
  SensorState sensors_;
  OpenHRP::DblSequence pending_;
  bool hasPending_ = false;
};

}  // namespace sot::simulator::corba
