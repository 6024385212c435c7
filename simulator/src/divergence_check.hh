#pragma once
// The check after each physics step that Bullet has not blown up: the robot's base pose and
// velocity and its joints' positions and velocities are finite, and no speed is absurd.

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <optional>
#include <string>

#include <sot/simulator/robot_description.hh>

namespace sot::simulator {

// Bounds far above anything the simulated HRP-2 does, measured with Bullet's velocity clamp off
// (robot_body.cc) and no bound: over the case study the joints stay under 2.7 rad/s (their limit
// is 3), the waist under 0.62 m/s; in falls after 0.2 s shoves of 300 to 2000 N at the chest, the
// waist, the head or a hand, a joint reaches 465 rad/s (a hand whipped about its wrist), the
// waist 11 m/s and 31 rad/s, all finite; a blow-up goes on from there to 1e31 rad/s. Without a
// ground, free fall reaches 50 m/s after 5 s.
inline constexpr double kDivergedBaseSpeed = 50.0;          // m/s, the base's centre of mass
inline constexpr double kDivergedBaseAngularSpeed = 100.0;  // rad/s
inline constexpr double kDivergedJointSpeed = 1000.0;       // rad/s

// What diverged first (the base, then the joints in the description's order), with its value:
// "joint RARM_JOINT2 velocity 1.2e+05 rad/s (bound 1000)"; nothing when the state is sound.
// Allocates only when it finds something.
std::optional<std::string> findDivergence(const btMultiBody& body, const RobotDescription& robot);

}  // namespace sot::simulator
