#pragma once
// What pushes and pulls on the robot besides gravity and contacts: timed external wrenches and
// the persons holding its links by springs. Before each physics step they are evaluated, summed
// per link at the link's COM (world axes), and handed to the multibody; the sums of the last step
// stay available for the wrist sensors.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "robot_body.hh"
#include <sot/simulator/person.hh>
#include <sot/simulator/robot_description.hh>
#include <sot/simulator/scene.hh>

namespace sot::simulator {

// A link of the robot and a point on it, in its URDF frame.
struct LinkPoint {
  int link;
  Eigen::Vector3d point;
};

class ExternalLoads {
 public:
  // The scene's persons and wrenches; throws a SceneError on an unknown frame.
  ExternalLoads(const RobotDescription& robot, const Scene& scene);

  // A wrench (world axes) at the origin of a link or frame, over [start, start + duration).
  void addWrench(const std::string& frame, const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double start,
                 double duration);
  // The person holding `frame`; if nobody does yet, a new one with the given spring, holding from `time`.
  PersonSpring& personHolding(const std::string& frame, double stiffness, double damping, double time);
  // Force the person holding `frame` applied in the last step (zero if nobody holds it).
  Eigen::Vector3d personForce(const std::string& frame) const;
  std::optional<double> personHoldStart(const std::string& frame) const;
  // The persons in scene order: the frame each holds, its hand while it holds it (the spring's
  // anchor), the force of the last step.
  std::size_t personCount() const { return persons_.size(); }
  const std::string& personFrame(std::size_t i) const { return persons_[i].spring.frame(); }
  std::optional<Eigen::Vector3d> personHand(std::size_t i) const;
  const Eigen::Vector3d& personLastForce(std::size_t i) const { return persons_[i].lastForce; }

  // Replaces the multibody's external forces by those at `time`; expired wrenches are dropped.
  void apply(RobotBody& body, double time);
  // Sums of the last apply(), per link, world axes, at the link's COM.
  const Eigen::Vector3d& appliedForce(int link) const { return appliedForce_[link]; }
  const Eigen::Vector3d& appliedTorque(int link) const { return appliedTorque_[link]; }

 private:
  struct TimedWrench {
    LinkPoint at;
    Eigen::Vector3d force, torque;
    double start, end;
  };
  struct Person {
    PersonSpring spring;
    LinkPoint at;
    Eigen::Vector3d lastForce = Eigen::Vector3d::Zero();
  };

  const Person* findPerson(const std::string& frame) const;

  const RobotDescription& robot_;
  std::vector<TimedWrench> wrenches_;
  std::vector<Person> persons_;
  std::vector<Eigen::Vector3d> appliedForce_, appliedTorque_;
};

}  // namespace sot::simulator
