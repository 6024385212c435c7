#include <sot/simulator/csv_log.hh>

#include <stdexcept>

namespace sot::simulator {

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& jointNames) : file_(path) {
  if (!file_) throw std::runtime_error("cannot write the log " + path);
  file_ << "time,base_x,base_y,base_z,base_roll,base_pitch,base_yaw";
  for (const std::string& joint : jointNames) file_ << ',' << joint;
  for (const char* sensor : kForceSensorNames) {
    for (const char* axis : {"fx", "fy", "fz", "tx", "ty", "tz"}) file_ << ',' << sensor << '_' << axis;
  }
  file_ << ",solver_residual,solver_complementarity,solver_factorisations,solver_unconverged\n";
  file_.precision(9);
}

void CsvLog::write(const SensorState& state, const ContactSolveStatistics& solve) {
  file_ << state.time;
  for (const double value : state.basePose) file_ << ',' << value;
  for (const double value : state.jointPositions) file_ << ',' << value;
  for (const auto& wrench : state.forceSensors) {
    for (const double value : wrench) file_ << ',' << value;
  }
  file_ << ',' << solve.residual << ',' << solve.complementarity << ',' << solve.factorisations << ','
        << solve.unconverged << '\n';
}

}  // namespace sot::simulator
