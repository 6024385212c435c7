#include <sot/simulator/scene.hh>

#include <sot/simulator/controller.hh>

#include <sot/model/model_error.hh>
#include <sot/model/model_path.hh>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sot::simulator {
namespace {

class LineReader {
 public:
  LineReader(const std::string& file, int line, std::vector<std::string> words)
      : file_(file), line_(line), words_(std::move(words)) {}

  [[noreturn]] void fail(const std::string& message) const { throw SceneError(file_, line_, message); }

  bool done() const { return next_ >= words_.size(); }

  std::string word(const char* what) {
    if (done()) fail(words_[0] + ": missing " + what);
    return words_[next_++];
  }

  double number(const char* what) {
    const std::string text = word(what);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !std::isfinite(value)) {
      fail(words_[0] + ": " + what + " must be a finite number, got '" + text + "'");
    }
    return value;
  }

  double positive(const char* what) {
    const double value = number(what);
    if (value <= 0.0) fail(words_[0] + ": " + what + " must be positive");
    return value;
  }

  double nonNegative(const char* what) {
    const double value = number(what);
    if (value < 0.0) fail(words_[0] + ": " + what + " must not be negative");
    return value;
  }

  Eigen::Vector3d vector(const char* what) {
    Eigen::Vector3d value;
    for (int i = 0; i < 3; ++i) value[i] = number(what);
    return value;
  }

  void keyword(const char* expected) {
    const std::string got = word(expected);
    if (got != expected) fail(words_[0] + ": expected '" + expected + "', got '" + got + "'");
  }

  void end() const {
    if (!done()) fail(words_[0] + ": unexpected '" + words_[next_] + "'");
  }

 private:
  const std::string& file_;
  int line_;
  std::vector<std::string> words_;
  std::size_t next_ = 1;
};

ScenePerson& personFor(Scene& scene, const std::string& frame, LineReader& reader) {
  for (ScenePerson& person : scene.persons) {
    if (person.frame == frame) return person;
  }
  reader.fail("waypoint: no person holds '" + frame + "' (declare it with 'person' first)");
}

constexpr int kMaxIncludeDepth = 8;

// A path of a scene line: relative ones are relative to the scene file's folder.
std::string pathFrom(const std::filesystem::path& directory, const std::filesystem::path& path) {
  return (path.is_absolute() ? path : directory / path).lexically_normal().string();
}

// `from`:`line` is the include line that names it; empty for the scene itself.
std::string readSceneFile(const std::string& path, const std::string& from, int line) {
  std::ifstream file(path);
  if (!file) {
    if (from.empty()) throw SceneError(path, 0, "cannot open the scene file");
    throw SceneError(from, line, "cannot open the scene file '" + path + "'");
  }
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

// Reads `text` into `scene`: an included file's lines go where its `include` line is. Returns
// the number of lines read.
int parseInto(Scene& scene, const std::string& text, const std::string& path, int depth) {
  const std::filesystem::path directory = std::filesystem::path(path).parent_path();
  std::istringstream lines(text);
  std::string line;
  int lineNumber = 0;
  while (std::getline(lines, line)) {
    ++lineNumber;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream stream(line);
    std::vector<std::string> words;
    for (std::string word; stream >> word;) words.push_back(word);
    if (words.empty()) continue;
    LineReader reader(path, lineNumber, words);
    const std::string& key = words[0];
    if (key == "include") {
      const std::string included = pathFrom(directory, reader.word("scene file"));
      reader.end();
      if (depth >= kMaxIncludeDepth)
        reader.fail("include: more than " + std::to_string(kMaxIncludeDepth) + " levels (a loop?)");
      parseInto(scene, readSceneFile(included, path, lineNumber), included, depth + 1);
      continue;
    }
    if (key == "robot") {
      const std::string word = reader.word("URDF path or model name");
      if (model::isModelName(word)) {
        try {
          scene.robot = model::findModel(word);
        } catch (const model::ModelError& error) {
          throw SceneError(path, lineNumber, error.what());
        }
      } else {
        scene.robot = pathFrom(directory, word);
      }
    } else if (key == "base_position") {
      scene.basePosition = reader.vector("coordinate");
    } else if (key == "base_rpy") {
      scene.baseRpy = reader.vector("angle");
    } else if (key == "posture") {
      if (reader.done()) reader.fail("posture: missing joint name");
      while (!reader.done()) {
        const std::string joint = reader.word("joint name");
        scene.posture[joint] = reader.number("joint angle");
        scene.postureLines[joint] = lineNumber;
      }
    } else if (key == "solver_iterations") {
      const double iterations = reader.positive("iteration count");
      if (iterations != std::floor(iterations) || iterations > 10000) {
        reader.fail("solver_iterations: an integer between 1 and 10000 expected");
      }
      scene.solverIterations = static_cast<int>(iterations);
    } else if (key == "solver") {
      const std::string value = reader.word("lcp or pgs");
      if (value != "lcp" && value != "pgs") reader.fail("solver: 'lcp' or 'pgs' expected, got '" + value + "'");
      scene.solver = value == "lcp" ? Scene::Solver::kLcp : Scene::Solver::kPgs;
    } else if (key == "contact_stiffness") {
      scene.contactStiffness = reader.positive("stiffness");
    } else if (key == "force_sensor_filter") {
      scene.sensorModel.forceFilterHz = reader.positive("cutoff frequency");
      if (scene.sensorModel.forceFilterHz >= 500) reader.fail("force_sensor_filter: the cutoff must be under 500 Hz");
    } else if (key == "force_sensor_noise") {
      scene.sensorModel.forceNoise = reader.nonNegative("force noise");
      scene.sensorModel.torqueNoise = reader.nonNegative("torque noise");
    } else if (key == "force_sensor_bias") {
      const std::string sensor = reader.word("sensor name");
      const auto found = std::find_if(kForceSensorNames.begin(), kForceSensorNames.end(),
                                      [&](const char* name) { return sensor == name; });
      if (found == kForceSensorNames.end()) {
        reader.fail("force_sensor_bias: no sensor '" + sensor +
                    "' (RLEG_FORCE_SENSOR, LLEG_FORCE_SENSOR, "
                    "RARM_FORCE_SENSOR or LARM_FORCE_SENSOR)");
      }
      auto& bias = scene.sensorModel.forceBias[found - kForceSensorNames.begin()];
      for (double& value : bias) value = reader.number("bias");
    } else if (key == "imu_noise") {
      scene.sensorModel.gyroNoise = reader.nonNegative("gyro noise");
      scene.sensorModel.accelerometerNoise = reader.nonNegative("accelerometer noise");
      scene.sensorModel.attitudeNoise = reader.nonNegative("attitude noise");
    } else if (key == "sensor_seed") {
      const double seed = reader.nonNegative("seed");
      if (seed != std::floor(seed) || seed > 1e15) reader.fail("sensor_seed: a whole number expected");
      scene.sensorModel.seed = static_cast<std::uint64_t>(seed);
    } else if (key == "friction") {
      scene.friction = reader.positive("friction coefficient");
    } else if (key == "servo_gains") {
      scene.servoPositionGain = reader.positive("position gain");
      scene.servoVelocityGain = reader.positive("velocity gain");
    } else if (key == "ground") {
      const std::string value = reader.word("on or off");
      if (value != "on" && value != "off") reader.fail("ground: 'on' or 'off' expected, got '" + value + "'");
      scene.ground = value == "on";
    } else if (key == "foot") {
      SceneFoot foot;
      foot.line = lineNumber;
      foot.link = reader.word("link name");
      for (int i = 0; i < 3; ++i) foot.size[i] = reader.positive("box size");
      foot.center = reader.vector("box centre");
      scene.feet.push_back(foot);
    } else if (key == "box") {
      SceneBox box;
      box.name = reader.word("box name");
      for (int i = 0; i < 3; ++i) box.size[i] = reader.positive("box size");
      box.position = reader.vector("box position");
      if (!reader.done()) box.rpy = reader.vector("box orientation");
      scene.boxes.push_back(box);
    } else if (key == "person") {
      ScenePerson person;
      person.line = lineNumber;
      person.frame = reader.word("frame name");
      reader.keyword("stiffness");
      person.stiffness = reader.positive("stiffness");
      reader.keyword("damping");
      person.damping = reader.number("damping");
      const std::string when = reader.word("'start' or 'reach'");
      if (when == "start") {
        person.start = reader.number("start time");
      } else if (when == "reach") {
        SceneReach reach;
        reach.point = reader.vector("reach point");
        reach.radius = reader.positive("reach radius");
        reader.keyword("still");
        reach.still = reader.number("still time");
        if (reach.still < 0.0) reader.fail("person: the still time must be >= 0");
        person.reach = reach;
      } else {
        reader.fail("person: expected 'start' or 'reach', got '" + when + "'");
      }
      for (const ScenePerson& other : scene.persons) {
        if (other.frame == person.frame) reader.fail("person: '" + person.frame + "' is already held");
      }
      scene.persons.push_back(person);
    } else if (key == "waypoint") {
      ScenePerson& person = personFor(scene, reader.word("frame name"), reader);
      SceneWaypoint waypoint;
      waypoint.time = reader.number("time");
      if (!person.waypoints.empty() && waypoint.time <= person.waypoints.back().time) {
        reader.fail("waypoint: times must increase");
      }
      waypoint.displacement = reader.vector("displacement");
      person.waypoints.push_back(waypoint);
    } else if (key == "wrench") {
      SceneWrench wrench;
      wrench.line = lineNumber;
      wrench.frame = reader.word("frame name");
      reader.keyword("start");
      wrench.start = reader.number("start time");
      reader.keyword("duration");
      wrench.duration = reader.positive("duration");
      reader.keyword("force");
      wrench.force = reader.vector("force");
      if (!reader.done()) {
        reader.keyword("torque");
        wrench.torque = reader.vector("torque");
      }
      scene.wrenches.push_back(wrench);
    } else {
      reader.fail("unknown setting '" + key + "'");
    }
    reader.end();
  }
  return lineNumber;
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& path) {
  Scene scene;
  scene.path = path;
  const int lines = parseInto(scene, text, path, 0);
  if (scene.robot.empty()) throw SceneError(path, lines, "no 'robot' line");
  return scene;
}

Scene loadScene(const std::string& path) { return parseScene(readSceneFile(path, "", 0), path); }

}  // namespace sot::simulator
