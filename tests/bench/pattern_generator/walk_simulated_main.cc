// Figures of the pattern generator's walks in the Bullet simulation (references straight to the
// servos), open loop and with the ankle damping control side by side:
//   bench_walking_simulated [SOURCE_DIR [GAIN FILTER_TIME [WALK...]]]
// (WALK: indices of the walks to run, all by default)
#include "simulated_walk.hh"

#include <cstdio>
#include <cstdlib>

using namespace sot::pattern_generator;
using namespace sot::pattern_generator::bench;

int main(int argc, char** argv) {
  const std::string source = argc > 1 ? argv[1] : SOT_SOURCE_DIR;
  std::vector<SimulatedWalk> walks;
  auto walkOf = [](const char* name, std::vector<RelativeStep> steps) {
    SimulatedWalk w;
    w.name = name;
    w.steps = std::move(steps);
    return w;
  };
  AnkleDampingControl::Parameters stabilizer;
  if (argc > 3) {
    stabilizer.gain = std::atof(argv[2]);
    stabilizer.filterTime = std::atof(argv[3]);
  }
  auto add = [&](SimulatedWalk w) {
    w.stabilizer = stabilizer;
    for (bool stabilized : {false, true}) {
      w.stabilized = stabilized;
      walks.push_back(w);
    }
  };
  add(walkOf("6 x 0.2 m forward", forwardSteps(6, 0.2)));
  add(walkOf("4 x 10 deg turning", turningSteps(4, 10)));
  add(walkOf("4 x 0.1 m sideways", sidewaysSteps(4, 0.1)));
  SimulatedWalk tile = walkOf("6 x 0.2 m, 5 mm tile", forwardSteps(6, 0.2));
  tile.tileHeight = 0.005;
  tile.tileUnder = 3;
  add(tile);
  SimulatedWalk push = walkOf("6 x 0.2 m, 200 N x 0.1 s push", forwardSteps(6, 0.2));
  push.pushForceY = 200;
  push.pushTime = 4.0;
  add(push);
  std::printf("%-32s %-10s %5s %9s %12s %11s %10s %13s %8s\n", "walk", "mode", "fell", "dist (m)", "foot err (m)",
              "yaw err (°)", "tilt (rad)", "ZMP err (m)", "x real");
  std::vector<bool> chosen(walks.size(), argc <= 4);
  for (int i = 4; i < argc; ++i) chosen.at(std::atoi(argv[i])) = true;
  for (std::size_t i = 0; i < walks.size(); ++i) {
    if (!chosen[i]) continue;
    const SimulatedWalk& w = walks[i];
    const WalkOutcome o = runSimulatedWalk(w, source);
    std::printf("%-32s %-10s %5s %9.4f %12.4f %11.3f %10.4f %13.4f %8.2f\n", w.name.c_str(),
                w.stabilized ? "stabilized" : "open loop", o.fell ? "yes" : "no", o.distance, o.footError,
                o.footYawError * 180 / 3.14159265358979, o.maxTilt, o.maxZmpError, o.simulatedSeconds / o.wallSeconds);
    std::fflush(stdout);
  }
  std::printf("stabilizer: gain %g 1/s, filter %g s, dead band %g m, leak %g s\n", stabilizer.gain,
              stabilizer.filterTime, stabilizer.deadBand, stabilizer.leakTime);
  std::printf(
      "reference (docs/walking.md, open loop): 4 x 0.15 m feet within 0.1 mm, tilt 1e-4 rad; "
      "a 5 mm tile fell 7/8, a 200 N push fell; the stabilized spike survived both\n");
  return 0;
}
