#pragma once
// The simulation served as OpenHRP::DynamicsSimulator; every call takes the simulation lock.

#include <mutex>

#include "OpenHRP.hh"
#include <sot/simulator/simulation.hh>

namespace sot::simulator::corba {

class DynamicsSimulatorServant final : public POA_OpenHRP::DynamicsSimulator {
 public:
  DynamicsSimulatorServant(Simulation& simulation, std::mutex& mutex);

  OpenHRP::StringSequence* getCharacterSensorNames(const char* characterName) override;
  OpenHRP::StringSequence* getCharacterJointNames(const char* characterName) override;
  char* getCharacterModelPath(const char* characterName) override;
  void getCharacterSensorState(const char* characterName, OpenHRP::SensorState_out state) override;
  void getCharacterSensorValues(const char* characterName, const char* sensorName,
                                OpenHRP::DblSequence_out values) override;
  void getCharacterLinkData(const char* characterName, const char* linkName, OpenHRP::LinkDataType type,
                            OpenHRP::DblSequence_out data) override;
  void getCharacterAllLinkData(const char* characterName, OpenHRP::LinkDataType type,
                               OpenHRP::DblSequence_out data) override;
  void setCharacterAllLinkData(const char* characterName, OpenHRP::LinkDataType type,
                               const OpenHRP::DblSequence& data) override;
  void stepSimulation() override;
  CORBA::Double currentTime() override;
  void getWorldState(OpenHRP::WorldState_out state) override;
  void setExternalWrench(const char* characterName, const char* linkName, const OpenHRP::DblSequence& wrench,
                         CORBA::Double duration) override;
  void setPersonEnabled(const char* frameName, CORBA::Boolean enabled) override;
  void setPersonTarget(const char* frameName, const OpenHRP::DblArray3 anchor) override;
  OpenHRP::PersonStateSequence* getPersons() override;

 private:
  void checkCharacter(const char* characterName) const;
  void checkFrame(const char* name) const;

  Simulation& simulation_;
  std::mutex& mutex_;
};

}  // namespace sot::simulator::corba
