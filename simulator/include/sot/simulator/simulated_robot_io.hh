#pragma once
// The RobotIo a controller in the simulator's process sees: the simulation's sensors, and
// references kept until the control loop hands them over after output().

#include <map>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>
#include <sot/simulator/simulation.hh>

namespace sot::simulator {

class SimulatedRobotIo final : public RobotIo {
 public:
  SimulatedRobotIo(Simulation& simulation, std::map<std::string, std::string> options);

  const SensorState& sensors() const override;
  void setJointReferences(const std::vector<double>& positions) override;
  const std::vector<std::string>& jointNames() const override;
  std::string modelPath() const override;
  const std::map<std::string, std::string>& options() const override;

  // Passes the references written since the last call to the simulation (if any).
  void commitReferences();

 private:
  Simulation& simulation_;
  std::map<std::string, std::string> options_;
  std::vector<double> pending_;
  bool hasPending_ = false;
};

}  // namespace sot::simulator
