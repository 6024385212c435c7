#include <sot/simulator/csv_log.hh>

#include <algorithm>
#include <stdexcept>

namespace sot::simulator {

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& jointNames,
               const std::vector<std::string>& personFrames)
    : file_(path), personFrames_(personFrames) {
  if (!file_) throw std::runtime_error("cannot write the log " + path);
  file_ << "time,base_x,base_y,base_z,base_roll,base_pitch,base_yaw";
  for (const std::string& joint : jointNames) file_ << ',' << joint;
  for (const char* sensor : kForceSensorNames) {
    for (const char* axis : {"fx", "fy", "fz", "tx", "ty", "tz"}) file_ << ',' << sensor << '_' << axis;
  }
  file_ << ",solver_residual,solver_complementarity,solver_factorisations,solver_unconverged";
  for (const std::string& frame : personFrames_) {
    file_ << ",person_" << frame << "_holding";
    for (const char* point : {"hand", "held", "force"}) {
      for (const char* axis : {"x", "y", "z"}) file_ << ",person_" << frame << '_' << point << '_' << axis;
    }
  }
  file_ << '\n';
  file_.precision(9);
}

void CsvLog::write(const SensorState& state, const ContactSolveStatistics& solve,
                   const std::vector<Simulation::PersonReading>& persons) {
  file_ << state.time;
  for (const double value : state.basePose) file_ << ',' << value;
  for (const double value : state.jointPositions) file_ << ',' << value;
  for (const auto& wrench : state.forceSensors) {
    for (const double value : wrench) file_ << ',' << value;
  }
  file_ << ',' << solve.residual << ',' << solve.complementarity << ',' << solve.factorisations << ','
        << solve.unconverged;
  for (const std::string& frame : personFrames_) {
    const auto reading = std::find_if(persons.begin(), persons.end(),
                                      [&](const Simulation::PersonReading& person) { return person.frame == frame; });
    const bool holding = reading != persons.end() && reading->hand;
    file_ << ',' << (holding ? 1 : 0);
    for (const Eigen::Vector3d& point :
         {holding ? *reading->hand : Eigen::Vector3d::Zero(), holding ? reading->held : Eigen::Vector3d::Zero(),
          holding ? reading->force : Eigen::Vector3d::Zero()}) {
      file_ << ',' << point.x() << ',' << point.y() << ',' << point.z();
    }
  }
  file_ << '\n';
}

}  // namespace sot::simulator
