#include <sot/simulator/scene.hh>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace sot::simulator {
namespace {

std::string errorOf(const std::string& text, const std::string& path = "/scenes/test.scene") {
  try {
    parseScene(text, path);
  } catch (const SceneError& error) {
    return error.what();
  }
  return "no error";
}

TEST(SceneTest, ReadsEverySetting) {
  const Scene scene = parseScene(
      "# a comment\n"
      "robot ../models/robot.urdf\n"
      "base_position 0.1 0.2 0.7   # trailing comment\n"
      "base_rpy 0 0 1.5\n"
      "posture A 0.5 B -0.25\n"
      "posture C 1\n"
      "solver_iterations 20\n"
      "solver pgs\n"
      "contact_stiffness 1e6\n"
      "force_sensor_filter 50\n"
      "force_sensor_noise 0.5 0.02\n"
      "force_sensor_bias RARM_FORCE_SENSOR 1 2 3 0.1 0.2 0.3\n"
      "imu_noise 0.01 0.02 0.003\n"
      "sensor_seed 7\n"
      "friction 0.8\n"
      "servo_gains 0.5 1\n"
      "ground off\n"
      "foot FOOT 0.2 0.1 0.02 0.01 0 -0.1\n"
      "box tile 1 2 0.05 3 0 0.025\n"
      "person HAND stiffness 500 damping 20 start 2\n"
      "waypoint HAND 1 0.1 0 0\n"
      "waypoint HAND 3 0.1 0.2 0\n"
      "wrench HAND start 1 duration 0.5 force 0 0 -20 torque 0 1 0\n",
      "/scenes/test.scene");
  EXPECT_EQ(scene.robot, "/models/robot.urdf");
  EXPECT_EQ(scene.basePosition, Eigen::Vector3d(0.1, 0.2, 0.7));
  EXPECT_EQ(scene.baseRpy, Eigen::Vector3d(0, 0, 1.5));
  EXPECT_EQ(scene.posture.size(), 3u);
  EXPECT_EQ(scene.posture.at("B"), -0.25);
  EXPECT_EQ(scene.solverIterations, 20);
  EXPECT_EQ(scene.solver, Scene::Solver::kPgs);
  EXPECT_EQ(scene.contactStiffness, 1e6);
  EXPECT_EQ(scene.sensorModel.forceFilterHz, 50);
  EXPECT_EQ(scene.sensorModel.torqueNoise, 0.02);
  EXPECT_EQ(scene.sensorModel.forceBias[2][5], 0.3);
  EXPECT_EQ(scene.sensorModel.forceBias[0][0], 0.0);
  EXPECT_EQ(scene.sensorModel.accelerometerNoise, 0.02);
  EXPECT_EQ(scene.sensorModel.seed, 7u);
  EXPECT_EQ(scene.friction, 0.8);
  EXPECT_EQ(scene.servoPositionGain, 0.5);
  EXPECT_FALSE(scene.ground);
  ASSERT_EQ(scene.feet.size(), 1u);
  EXPECT_EQ(scene.feet[0].center, Eigen::Vector3d(0.01, 0, -0.1));
  ASSERT_EQ(scene.boxes.size(), 1u);
  EXPECT_EQ(scene.boxes[0].size, Eigen::Vector3d(1, 2, 0.05));
  EXPECT_EQ(scene.boxes[0].rpy, Eigen::Vector3d::Zero());
  ASSERT_EQ(scene.persons.size(), 1u);
  EXPECT_EQ(scene.persons[0].stiffness, 500);
  EXPECT_EQ(scene.persons[0].start, 2);
  ASSERT_EQ(scene.persons[0].waypoints.size(), 2u);
  EXPECT_EQ(scene.persons[0].waypoints[1].displacement, Eigen::Vector3d(0.1, 0.2, 0));
  ASSERT_EQ(scene.wrenches.size(), 1u);
  EXPECT_EQ(scene.wrenches[0].torque, Eigen::Vector3d(0, 1, 0));
}

TEST(SceneTest, ErrorsNameTheFileAndTheLine) {
  EXPECT_EQ(errorOf("robot r.urdf\n\nsolver_iteration 20\n"),
            "/scenes/test.scene:3: unknown setting 'solver_iteration'");
  EXPECT_EQ(errorOf("robot r.urdf\nbase_position 0 0\n"), "/scenes/test.scene:2: base_position: missing coordinate");
  EXPECT_EQ(errorOf("robot r.urdf\nfriction abc\n"),
            "/scenes/test.scene:2: friction: friction coefficient must be a finite number, got 'abc'");
  EXPECT_EQ(errorOf("robot r.urdf\nposture A nan\n"),
            "/scenes/test.scene:2: posture: joint angle must be a finite number, got 'nan'");
  EXPECT_EQ(errorOf("robot r.urdf\nsolver_iterations 2.5\n"),
            "/scenes/test.scene:2: solver_iterations: an integer between 1 and 10000 expected");
  EXPECT_EQ(errorOf("robot r.urdf\nground maybe\n"),
            "/scenes/test.scene:2: ground: 'on' or 'off' expected, got 'maybe'");
  EXPECT_EQ(errorOf("robot r.urdf\nwaypoint HAND 1 0 0 0\n"),
            "/scenes/test.scene:2: waypoint: no person holds 'HAND' (declare it with 'person' first)");
  EXPECT_EQ(errorOf("robot r.urdf\nperson H stiffness 1 damping 0 start 0\nwaypoint H 2 0 0 0\nwaypoint H 1 0 0 0\n"),
            "/scenes/test.scene:4: waypoint: times must increase");
  EXPECT_EQ(errorOf("robot r.urdf\nfriction 1 2\n"), "/scenes/test.scene:2: friction: unexpected '2'");
  EXPECT_EQ(errorOf("friction 1\n"), "/scenes/test.scene:1: no 'robot' line");
  EXPECT_EQ(errorOf("robot r.urdf\nsolver exact\n"),
            "/scenes/test.scene:2: solver: 'lcp' or 'pgs' expected, got 'exact'");
  EXPECT_EQ(errorOf("robot r.urdf\nforce_sensor_bias WRIST 0 0 0 0 0 0\n"),
            "/scenes/test.scene:2: force_sensor_bias: no sensor 'WRIST' (RLEG_FORCE_SENSOR, LLEG_FORCE_SENSOR, "
            "RARM_FORCE_SENSOR or LARM_FORCE_SENSOR)");
  EXPECT_EQ(errorOf("robot r.urdf\nforce_sensor_noise -1 0\n"),
            "/scenes/test.scene:2: force_sensor_noise: force noise must not be negative");
  EXPECT_EQ(errorOf("robot r.urdf\nforce_sensor_filter 500\n"),
            "/scenes/test.scene:2: force_sensor_filter: the cutoff must be under 500 Hz");
  EXPECT_EQ(errorOf("robot r.urdf\ncontact_stiffness 0\n"),
            "/scenes/test.scene:2: contact_stiffness: stiffness must be positive");
  EXPECT_EQ(errorOf("robot r.urdf\nperson H stiffness -1 damping 0 start 0\n"),
            "/scenes/test.scene:2: person: stiffness must be positive");
}

TEST(SceneTest, APersonCanWaitForTheRobotToComeAndStop) {
  const Scene scene = parseScene(
      "robot r.urdf\nperson H stiffness 300 damping 30 reach 0.78 -0.34 0.66 0.1 still 1.5\n", "/scenes/test.scene");
  ASSERT_EQ(scene.persons.size(), 1u);
  ASSERT_TRUE(scene.persons[0].reach.has_value());
  EXPECT_EQ(scene.persons[0].reach->point, Eigen::Vector3d(0.78, -0.34, 0.66));
  EXPECT_EQ(scene.persons[0].reach->radius, 0.1);
  EXPECT_EQ(scene.persons[0].reach->still, 1.5);
  EXPECT_EQ(errorOf("robot r.urdf\nperson H stiffness 1 damping 0 begin 0\n"),
            "/scenes/test.scene:2: person: expected 'start' or 'reach', got 'begin'");
  EXPECT_EQ(errorOf("robot r.urdf\nperson H stiffness 1 damping 0 reach 0 0 0 0.1\n"),
            "/scenes/test.scene:2: person: missing still");
  EXPECT_EQ(errorOf("robot r.urdf\nperson H stiffness 1 damping 0 reach 0 0 0 0 still 1\n"),
            "/scenes/test.scene:2: person: reach radius must be positive");
}

TEST(SceneTest, LoadsTheDefaultSceneFromDisk) {
  const std::string path = std::string(std::getenv("SOT_SOURCE_DIR")) + "/simulator/scenes/default.scene";
  const Scene scene = loadScene(path);
  EXPECT_TRUE(std::filesystem::exists(scene.robot)) << scene.robot;
  EXPECT_NEAR(scene.basePosition.z(), 0.6487, 1e-12);
  EXPECT_EQ(scene.posture.size(), 30u);
  EXPECT_NEAR(scene.posture.at("RLEG_JOINT3"), 0.872665, 1e-12);
  EXPECT_EQ(scene.feet.size(), 2u);
}

TEST(SceneTest, EveryShippedSceneLoads) {
  const std::filesystem::path folder = std::filesystem::path(std::getenv("SOT_SOURCE_DIR")) / "simulator/scenes";
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".scene") continue;
    EXPECT_NO_THROW(loadScene(entry.path().string())) << entry.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 2);
  EXPECT_EQ(loadScene((folder / "person.scene").string()).persons.size(), 2u);
}

TEST(SceneTest, ARobotGivenByNameIsFoundOnTheModelPath) {
  const std::string source = std::getenv("SOT_SOURCE_DIR");
  ::unsetenv("SOT_MODEL_PATH");
  EXPECT_EQ(parseScene("robot hrp2\n", "/scenes/test.scene").robot, source + "/models/hrp2/hrp2.urdf");
  const std::string unknown = errorOf("robot nobody\n");
  EXPECT_TRUE(unknown.starts_with("/scenes/test.scene:1: no model named 'nobody': tried ")) << unknown;
  EXPECT_NE(unknown.find(source + "/models/nobody/nobody.urdf"), std::string::npos) << unknown;
}

TEST(SceneTest, AMissingFileIsAnErrorNamingIt) {
  try {
    loadScene("/nonexistent/none.scene");
    FAIL();
  } catch (const SceneError& error) {
    EXPECT_EQ(std::string(error.what()), "/nonexistent/none.scene:0: cannot open the scene file");
  }
}

TEST(SceneTest, AnIncludedSceneIsReadWhereItsLineIs) {
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("sot-scene-include-" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory / "base");
  std::ofstream(directory / "base" / "base.scene") << "robot robot.urdf\nfriction 0.5\n"
                                                      "person H stiffness 100 damping 1 start 2\nwaypoint H 1 0 0 0\n";
  std::ofstream(directory / "loop.scene") << "include loop.scene\n";
  const std::string path = (directory / "more.scene").string();
  const Scene scene = parseScene("include base/base.scene\nfriction 0.9\nwaypoint H 2 0.1 0 0\n", path);
  EXPECT_EQ(scene.path, path);
  EXPECT_EQ(scene.robot, (directory / "base" / "robot.urdf").string());  // relative to the included file
  EXPECT_EQ(scene.friction, 0.9);                                        // the later line wins
  ASSERT_EQ(scene.persons.size(), 1u);
  ASSERT_EQ(scene.persons[0].waypoints.size(), 2u);  // one from each file
  EXPECT_EQ(scene.persons[0].waypoints[1].time, 2);
  EXPECT_EQ(errorOf("include missing.scene\n", path),
            path + ":1: cannot open the scene file '" + (directory / "missing.scene").string() + "'");
  const std::string loop = (directory / "loop.scene").string();
  EXPECT_EQ(errorOf("include loop.scene\n", path), loop + ":1: include: more than 8 levels (a loop?)");
  std::filesystem::remove_all(directory);
}

}  // namespace
}  // namespace sot::simulator
