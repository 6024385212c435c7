#pragma once
// The robot as the simulator had it, for the checks of the case study: the frames and CoM that
// sot-trace-kinematics computes from the simulator's log (measured waist pose and joints), and
// the measures the tests bound. The controller's own model (OpenHRP.state, dyn.*) cannot see a
// foot slide or an arm held back: claims about the robot are checked here.
#include "../../integration/common/corba_processes.hh"
#include "../../integration/simulator/csv_table.hh"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace sot::testing {

using simulator::testing::CsvTable;

// The bounds the case study is held to, also those of scripts/case-study-report's verdict.
inline constexpr double kFeetOnPlanBound = 0.01;  // m, horizontal, once the walk is over
// m, while the person pulls. A standing foot of the simulated robot moves about 0.01 mm (with the
// projected Gauss-Seidel solve used before: up to 1.3 mm); the controller's model shows 0.
inline constexpr double kFeetStillBound = 3e-3;

// The HRP-2 frames the checks look at, as sot-trace-kinematics columns (ankles as dyn's rleg and
// lleg: the bodies of joints 6 and 12; the wrists' force-sensor frames).
inline CsvTable simulatedRobot(const std::string& logPath, const std::filesystem::path& directory) {
  const std::string out = (directory / "robot.csv").string();
  ChildProcess tool({binary("bin/sot-trace-kinematics"), "--model",
                     std::string(std::getenv("SOT_SOURCE_DIR")) + "/models/hrp2/hrp2.urdf", "--log", logPath, "--com",
                     "--frame", "rleg=RLEG_LINK5", "--frame", "lleg=LLEG_LINK5", "--frame", "rwrist=RARM_FORCE_SENSOR",
                     "--frame", "lwrist=LARM_FORCE_SENSOR", "-o", out});
  if (tool.wait(std::chrono::seconds(60)) != 0) throw std::runtime_error("sot-trace-kinematics: " + tool.output());
  return CsvTable(out);
}

// The row nearest to time t (both files have a row per control period, sorted by time).
inline const std::vector<double>& rowAt(const CsvTable& table, double t) {
  if (table.rows.empty()) throw std::runtime_error("no rows");
  const std::size_t time = table.column("time");
  const auto later = std::lower_bound(table.rows.begin(), table.rows.end(), t,
                                      [&](const std::vector<double>& row, double value) { return row[time] < value; });
  if (later == table.rows.begin()) return *later;
  if (later == table.rows.end() || t - (*(later - 1))[time] < (*later)[time] - t) return *(later - 1);
  return *later;
}

// Horizontal distance at time t between FRAME's origin in `table` and REFERENCE's in `plan` (a
// tracer's homogeneous signals, e.g. pg.rightfootref as rlegref).
inline double horizontalGap(const CsvTable& table, const std::string& frame, const CsvTable& plan,
                            const std::string& reference, double t) {
  const std::vector<double>& row = rowAt(table, t);
  const std::vector<double>& planned = rowAt(plan, t);
  return std::hypot(row[table.column(frame + "_0_3")] - planned[plan.column(reference + "_0_3")],
                    row[table.column(frame + "_1_3")] - planned[plan.column(reference + "_1_3")]);
}

// How far FRAME's origin moves from where it is at `from`, at most, until `to`.
inline double largestDisplacement(const CsvTable& table, const std::string& frame, double from, double to) {
  const std::vector<double>& start = rowAt(table, from);
  const std::size_t time = table.column("time");
  const std::size_t position[3] = {table.column(frame + "_0_3"), table.column(frame + "_1_3"),
                                   table.column(frame + "_2_3")};
  double largest = 0;
  for (const auto& row : table.rows) {
    if (row[time] < from || row[time] > to) continue;
    double squared = 0;
    for (const std::size_t c : position) squared += (row[c] - start[c]) * (row[c] - start[c]);
    largest = std::max(largest, std::sqrt(squared));
  }
  return largest;
}

// FRAME's displacement along world axis `axis` (0 = x) between times `from` and `t`.
inline double displacement(const CsvTable& table, const std::string& frame, int axis, double from, double t) {
  const std::size_t c = table.column(frame + "_" + std::to_string(axis) + "_3");
  return rowAt(table, t)[c] - rowAt(table, from)[c];
}

}  // namespace sot::testing
