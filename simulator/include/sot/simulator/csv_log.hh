#pragma once
// The --log CSV: time, waist pose, every joint by name, every force sensor's wrench, how well
// the period's contact solves converged, then for each person of the scene (by held frame F)
// person_F_holding, its hand, the held point and its force (world): what sot-viewer replays.

#include <fstream>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>
#include <sot/simulator/simulation.hh>

namespace sot::simulator {

class CsvLog {
 public:
  // Throws std::runtime_error if the file cannot be written.
  CsvLog(const std::string& path, const std::vector<std::string>& jointNames,
         const std::vector<std::string>& personFrames = {});
  // `persons` as Simulation::persons() fills them; a logged frame missing there is written as not held.
  void write(const SensorState& state, const ContactSolveStatistics& solve,
             const std::vector<Simulation::PersonReading>& persons = {});

 private:
  std::ofstream file_;
  std::vector<std::string> personFrames_;
};

}  // namespace sot::simulator
