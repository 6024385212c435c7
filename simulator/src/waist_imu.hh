#pragma once
// The IMU at the waist (attitude, angular velocity and specific force in the waist frame) and
// the waist's ground-truth world pose for the log.

#include "robot_body.hh"
#include <sot/simulator/controller.hh>

namespace sot::simulator {

// The waist's velocities are those of its origin, differentiated over the last physics step.
void sampleWaistImu(const RobotBody& body, SensorState& sensors);

}  // namespace sot::simulator
