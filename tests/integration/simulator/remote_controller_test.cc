// The OpenHRP way over a real omniNames: a controller in another process holds the robot
// through CORBA, and the DynamicsSimulator answers a client directly.
#include <gtest/gtest.h>
#include <omniORB4/CORBA.h>
#include <omniORB4/Naming.hh>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../common/corba_processes.hh"
#include "OpenHRP.hh"
#include "csv_table.hh"
#include "source_tree.hh"

namespace sot::simulator {
namespace {

using namespace std::chrono_literals;
using sot::testing::binary;
using sot::testing::ChildProcess;
using sot::testing::NamingService;
using sot::testing::StandardError;
using sot::testing::TemporaryDirectory;
using testing::CsvTable;

// A program of the build, its standard error kept apart from its output.
std::unique_ptr<ChildProcess> start(std::vector<std::string> argv) {
  return std::make_unique<ChildProcess>(std::move(argv), std::vector<std::string>{}, "/dev/null",
                                        StandardError::Separate);
}

class RemoteControllerTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (directory_.path() / name).string(); }

  // The default scene with the right shoulder at 0 instead of half-sitting.
  std::string sceneWithArmDown() const {
    std::ifstream defaults(sot::test::sourceTreePath("simulator/scenes/default.scene"));
    std::ofstream scene(path("arm_down.scene"));
    scene << "robot " << sot::test::hrp2UrdfPath() << "\n";
    for (std::string line; std::getline(defaults, line);) {
      if (line.rfind("robot ", 0) != 0) scene << line << "\n";
    }
    scene << "posture RARM_JOINT0 0\n";
    return path("arm_down.scene");
  }

  TemporaryDirectory directory_;
  NamingService names_;
  std::string naming_ = names_.hostPort();
};

TEST_F(RemoteControllerTest, AControllerInAnotherProcessHoldsTheRobot) {
  auto controller = start({binary("bin/sot-remote-controller"), "--controller",
                           binary("lib/hold_posture_controller.so"), "--naming", naming_, "--name", "sot/test-holder"});
  ASSERT_TRUE(controller->waitForOutput("controller registered as sot/test-holder", 20s)) << controller->errors();

  auto simulator = start({binary("bin/sot-simulator"), "--scene", sceneWithArmDown(), "--naming", naming_,
                          "--remote-controller", "sot/test-holder", "--duration", "1", "--log", path("run.csv")});
  ASSERT_EQ(simulator->wait(120s), 0) << simulator->errors();
  const CsvTable log(path("run.csv"));
  ASSERT_EQ(log.rows.size(), 201u);
  EXPECT_NEAR(log.rows.front()[log.column("RARM_JOINT0")], 0.0, 1e-6);
  EXPECT_NEAR(log.last("RARM_JOINT0"), 0.261799, 1e-3);  // the remote controller's half-sitting
  EXPECT_NEAR(log.last("RLEG_JOINT3"), 0.872665, 1e-3);
  EXPECT_NEAR(log.last("base_z"), 0.6487, 0.005);

  controller->sendSignal(SIGTERM);
  EXPECT_EQ(controller->wait(10s), 0) << controller->errors();
  // Unregistered on shutdown: a new simulator cannot find it any more.
  auto orphan = start({binary("bin/sot-simulator"), "--naming", naming_, "--remote-controller", "sot/test-holder",
                       "--duration", "0.1"});
  EXPECT_EQ(orphan->wait(60s), 1);
  EXPECT_NE(orphan->errors().find("no sot/test-holder in the naming service"), std::string::npos) << orphan->errors();
}

class OrbClient {
 public:
  explicit OrbClient(const std::string& naming) {
    std::vector<std::string> args{"test", "-ORBInitRef", "NameService=corbaname::" + naming};
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    int argc = static_cast<int>(argv.size());
    orb_ = CORBA::ORB_init(argc, argv.data());
    naming_ = CosNaming::NamingContextExt::_narrow(CORBA::Object_var(orb_->resolve_initial_references("NameService")));
  }
  ~OrbClient() { orb_->destroy(); }

  // Retries until the simulator has registered; nil after the timeout, with lastError() saying why.
  OpenHRP::DynamicsSimulator_ptr simulator(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      try {
        return OpenHRP::DynamicsSimulator::_narrow(CORBA::Object_var(naming_->resolve_str("sot/DynamicsSimulator")));
      } catch (const CosNaming::NamingContext::NotFound&) {
        lastError_ = "sot/DynamicsSimulator not registered";
      } catch (const CORBA::SystemException& error) {
        lastError_ = std::string(error._name()) + " (" + error.NP_minorString() + ")";
      }
      std::this_thread::sleep_for(50ms);
    }
    return OpenHRP::DynamicsSimulator::_nil();
  }
  const std::string& lastError() const { return lastError_; }

  bool registered(const char* name) {
    try {
      CORBA::Object_var object = naming_->resolve_str(name);
      return true;
    } catch (const CosNaming::NamingContext::NotFound&) {
      return false;
    }
  }

 private:
  CORBA::ORB_var orb_;
  CosNaming::NamingContextExt_var naming_;
  std::string lastError_;
};

double distance(const OpenHRP::DblSequence& a, const OpenHRP::DblSequence& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

TEST_F(RemoteControllerTest, TheDynamicsSimulatorAnswersAClient) {
  auto simulator = start({binary("bin/sot-simulator"), "--naming", naming_, "--realtime"});
  OrbClient client(naming_);
  OpenHRP::DynamicsSimulator_var dynamics = client.simulator(30s);
  ASSERT_FALSE(CORBA::is_nil(dynamics)) << client.lastError() << "\n" << simulator->errors();

  OpenHRP::StringSequence_var joints = dynamics->getCharacterJointNames("hrp2");
  ASSERT_EQ(joints->length(), 30u);
  EXPECT_STREQ(joints[0].in(), "RLEG_JOINT0");
  EXPECT_STREQ(joints[29].in(), "LARM_JOINT6");
  OpenHRP::StringSequence_var sensors = dynamics->getCharacterSensorNames("hrp2");
  ASSERT_EQ(sensors->length(), 4u);
  EXPECT_STREQ(sensors[2].in(), "RARM_FORCE_SENSOR");
  CORBA::String_var model = dynamics->getCharacterModelPath("hrp2");
  EXPECT_EQ(std::string(model.in()), sot::test::hrp2UrdfPath());

  while (dynamics->currentTime() < 0.5) std::this_thread::sleep_for(50ms);
  OpenHRP::SensorState_var state;
  dynamics->getCharacterSensorState("hrp2", state.out());
  ASSERT_EQ(state->q.length(), 30u);
  ASSERT_EQ(state->force.length(), 4u);
  EXPECT_NEAR(state->q[3], 0.872665, 1e-3);
  EXPECT_NEAR(state->force[0][2] + state->force[1][2], 56.037 * 9.81, 0.02 * 56.037 * 9.81);
  EXPECT_NEAR(state->accel[0][2], 9.81, 0.1);

  OpenHRP::DblSequence_var waist;
  dynamics->getCharacterLinkData("hrp2", "BODY", OpenHRP::ABS_TRANSFORM, waist.out());
  ASSERT_EQ(waist->length(), 12u);
  EXPECT_NEAR(waist[2], 0.6487, 0.005);
  EXPECT_NEAR(waist[3 + 8], 1.0, 1e-4);  // R(2,2): upright

  EXPECT_THROW(dynamics->getCharacterJointNames("hrp3"), OpenHRP::UnknownName);
  OpenHRP::DblSequence tooShort;
  tooShort.length(3);
  EXPECT_THROW(dynamics->setCharacterAllLinkData("hrp2", OpenHRP::JOINT_VALUE, tooShort), OpenHRP::InvalidRequest);
  OpenHRP::DblSequence wrench;
  wrench.length(6);
  for (CORBA::ULong k = 0; k < 6; ++k) wrench[k] = 0.0;
  EXPECT_THROW(dynamics->setExternalWrench("hrp2", "NO_LINK", wrench, 1.0), OpenHRP::UnknownName);
  const OpenHRP::DblArray3 nowhere{std::nan(""), 0.0, 0.0};
  EXPECT_THROW(dynamics->setPersonTarget("RARM_FORCE_SENSOR", nowhere), OpenHRP::InvalidRequest);

  // A 20 N push on the right hand shows on the right wrist sensor. The push lasts longer than any
  // stall of this process on a loaded machine (one of 5 s was seen to outlast a push of 5 s).
  OpenHRP::DblSequence_var before;
  dynamics->getCharacterSensorValues("hrp2", "RARM_FORCE_SENSOR", before.out());
  wrench[1] = -20.0;
  const double pushed = dynamics->currentTime();
  dynamics->setExternalWrench("hrp2", "RARM_LINK6", wrench, 1000.0);
  while (dynamics->currentTime() < pushed + 0.5) std::this_thread::sleep_for(50ms);
  OpenHRP::DblSequence_var during;
  dynamics->getCharacterSensorValues("hrp2", "RARM_FORCE_SENSOR", during.out());
  EXPECT_NEAR(distance(before.in(), during.in()), 20.0, 1.0);

  // A person taking the left wrist from outside: 1000 N/m (the default) over 2 cm upwards.
  OpenHRP::DblSequence_var wrist, leftBefore, leftDuring;
  dynamics->getCharacterLinkData("hrp2", "LARM_FORCE_SENSOR", OpenHRP::ABS_TRANSFORM, wrist.out());
  dynamics->getCharacterSensorValues("hrp2", "LARM_FORCE_SENSOR", leftBefore.out());
  const OpenHRP::DblArray3 above{wrist[0], wrist[1], wrist[2] + 0.02};
  const double held = dynamics->currentTime();
  dynamics->setPersonTarget("LARM_FORCE_SENSOR", above);
  while (dynamics->currentTime() < held + 0.5) std::this_thread::sleep_for(50ms);
  dynamics->getCharacterSensorValues("hrp2", "LARM_FORCE_SENSOR", leftDuring.out());
  EXPECT_NEAR(distance(leftBefore.in(), leftDuring.in()), 20.0, 1.5);
  // What an observer sees of that person: the hand 2 cm above the wrist it holds, pulling up.
  OpenHRP::PersonStateSequence_var persons = dynamics->getPersons();
  ASSERT_EQ(persons->length(), 1u);
  EXPECT_STREQ(persons[0].frame.in(), "LARM_FORCE_SENSOR");
  EXPECT_TRUE(persons[0].holding);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(persons[0].hand[k], above[k]);
  EXPECT_NEAR(persons[0].held[2], wrist[2], 0.02);
  EXPECT_GT(persons[0].force[2], 10.0);
  EXPECT_NEAR(persons[0].force[2], 1000.0 * (above[2] - persons[0].held[2]), 3.0);
  dynamics->setPersonEnabled("LARM_FORCE_SENSOR", false);
  while (dynamics->currentTime() < held + 0.6) std::this_thread::sleep_for(50ms);
  persons = dynamics->getPersons();
  ASSERT_EQ(persons->length(), 1u);
  EXPECT_FALSE(persons[0].holding);

  OpenHRP::WorldState_var world;
  dynamics->getWorldState(world.out());
  ASSERT_EQ(world->characterPositions.length(), 1u);
  EXPECT_STREQ(world->characterPositions[0].characterName.in(), "hrp2");
  ASSERT_EQ(world->characterPositions[0].linkNames.length(), 31u);
  EXPECT_STREQ(world->characterPositions[0].linkNames[0].in(), "BODY");
  EXPECT_NEAR(world->characterPositions[0].linkPositions[0].p[2], 0.6487, 0.005);
  const double beforeStep = dynamics->currentTime();
  dynamics->stepSimulation();
  EXPECT_GE(dynamics->currentTime(), beforeStep + 0.005 - 1e-9);

  simulator->sendSignal(SIGTERM);
  EXPECT_EQ(simulator->wait(20s), 0) << simulator->errors();
  EXPECT_NE(simulator->output().find("stopped by signal"), std::string::npos);
  EXPECT_FALSE(client.registered("sot/DynamicsSimulator"));
}

}  // namespace
}  // namespace sot::simulator
