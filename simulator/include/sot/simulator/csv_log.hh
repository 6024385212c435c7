#pragma once
// The --log CSV: time, waist pose, every joint by name, every force sensor's wrench.

#include <fstream>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>

namespace sot::simulator {

class CsvLog {
 public:
  // Throws std::runtime_error if the file cannot be written.
  CsvLog(const std::string& path, const std::vector<std::string>& jointNames);
  void write(const SensorState& state);

 private:
  std::ofstream file_;
};

}  // namespace sot::simulator
