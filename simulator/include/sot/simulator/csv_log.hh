#pragma once
// The --log CSV: time, waist pose, every joint by name, every force sensor's wrench, and how
// well the period's contact solves converged.

#include <fstream>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>
#include <sot/simulator/simulation.hh>

namespace sot::simulator {

class CsvLog {
 public:
  // Throws std::runtime_error if the file cannot be written.
  CsvLog(const std::string& path, const std::vector<std::string>& jointNames);
  void write(const SensorState& state, const ContactSolveStatistics& solve);

 private:
  std::ofstream file_;
};

}  // namespace sot::simulator
