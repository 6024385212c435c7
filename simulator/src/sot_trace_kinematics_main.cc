// sot-trace-kinematics: the robot as the simulator had it. Reads a sot-simulator log (--log:
// the measured waist pose and joints every control period) and writes, for each row, the world
// placement of chosen frames and the centre of mass, computed with the project's model from
// those measured values. Columns are named as the Tracer names a homogeneous matrix and a
// vector (NAME_r_c, com_k), so a plot or a check can read this file or the tracer's alike.
#include <sot/model/center_of_mass.hh>
#include <sot/model/data.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/load_urdf.hh>
#include <sot/model/model.hh>

#include <boost/program_options.hpp>

#include <charconv>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace po = boost::program_options;

struct NamedFrame {
  std::string column;  // prefix of the output columns
  int frame = 0;       // index in Model::frames
};

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

std::optional<double> parseNumber(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

// Where each state coordinate of the model is found in the log's rows.
std::vector<std::size_t> stateColumns(const sot::model::Model& model, const std::vector<std::string>& header,
                                      const std::string& logPath) {
  auto find = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::runtime_error(logPath + ": no column '" + name + "' (is it a sot-simulator --log of this robot?)");
  };
  std::vector<std::size_t> columns;
  for (const char* base : {"base_x", "base_y", "base_z", "base_roll", "base_pitch", "base_yaw"}) {
    columns.push_back(find(base));
  }
  for (const std::string& joint : model.jointNames) columns.push_back(find(joint));
  return columns;
}

void convert(const std::string& modelPath, const std::string& logPath, const std::vector<std::string>& frameSpecs,
             bool withCom, std::ostream& out) {
  const sot::model::Model model = sot::model::loadUrdf(modelPath);
  sot::model::Data data(model);
  std::vector<NamedFrame> frames;
  for (const std::string& spec : frameSpecs) {
    const std::size_t equals = spec.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == spec.size()) {
      throw std::runtime_error("--frame '" + spec + "': expected NAME=FRAME, e.g. rleg=RLEG_LINK5");
    }
    frames.push_back({spec.substr(0, equals), model.frameIndex(spec.substr(equals + 1))});
  }

  std::ifstream log(logPath);
  if (!log) throw std::runtime_error("cannot read the log '" + logPath + "'");
  std::string line;
  if (!std::getline(log, line)) throw std::runtime_error(logPath + ": empty");
  const std::vector<std::string> header = splitFields(line);
  if (header.empty() || header[0] != "time") throw std::runtime_error(logPath + ": the first column is not 'time'");
  const std::vector<std::size_t> columns = stateColumns(model, header, logPath);

  out << "time";
  for (const NamedFrame& f : frames) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) out << ',' << f.column << '_' << r << '_' << c;
    }
  }
  if (withCom) out << ",com_0,com_1,com_2";
  out << '\n';
  out.precision(9);

  Eigen::VectorXd q(model.nq);
  for (std::size_t lineNumber = 2; std::getline(log, line); ++lineNumber) {
    const std::vector<std::string> fields = splitFields(line);
    if (fields.size() != header.size()) {
      throw std::runtime_error(logPath + ":" + std::to_string(lineNumber) + ": " + std::to_string(fields.size()) +
                               " fields where the header has " + std::to_string(header.size()));
    }
    auto number = [&](std::size_t column) {
      const std::optional<double> value = parseNumber(fields[column]);
      if (!value) {
        throw std::runtime_error(logPath + ":" + std::to_string(lineNumber) + ": '" + fields[column] + "' in column " +
                                 header[column] + " is not a number");
      }
      return *value;
    };
    for (Eigen::Index i = 0; i < model.nq; ++i) q[i] = number(columns[static_cast<std::size_t>(i)]);
    sot::model::forwardKinematics(model, data, q);
    out << fields[0];
    for (const NamedFrame& f : frames) {
      const Eigen::Isometry3d& placement = data.framePlacements[static_cast<std::size_t>(f.frame)];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) out << ',' << placement.matrix()(r, c);
      }
    }
    if (withCom) {
      const Eigen::Vector3d& com = sot::model::centerOfMass(model, data);
      out << ',' << com.x() << ',' << com.y() << ',' << com.z();
    }
    out << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options(
      "sot-trace-kinematics --model URDF --log TRACE.csv [--frame NAME=FRAME]... [--com] [--output FILE]\n"
      "Forward kinematics of a sot-simulator log (--log): for each row, the world placement of each\n"
      "FRAME (any link or frame of the URDF) as columns NAME_r_c (rows 0-2 of the 4x4 matrix) and, with\n"
      "--com, the centre of mass as com_0..com_2, all from the measured waist pose and joints");
  std::string modelPath, logPath, outputPath;
  std::vector<std::string> frames;
  options.add_options()("help,h", "this help")("model", po::value(&modelPath)->required(), "the robot's URDF")(
      "log", po::value(&logPath)->required(), "the simulator's CSV log")(
      "frame", po::value(&frames), "NAME=FRAME, e.g. rleg=RLEG_LINK5 (repeatable)")("com", "also the centre of mass")(
      "output,o", po::value(&outputPath), "write there (default: standard output)");
  po::variables_map arguments;
  try {
    po::store(po::parse_command_line(argc, argv, options), arguments);
    if (arguments.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    po::notify(arguments);
  } catch (const po::error& e) {
    std::cerr << "sot-trace-kinematics: " << e.what() << "\n" << options << '\n';
    return 2;
  }
  try {
    if (outputPath.empty()) {
      convert(modelPath, logPath, frames, arguments.count("com") > 0, std::cout);
    } else {
      std::ofstream out(outputPath);
      if (!out) throw std::runtime_error("cannot write '" + outputPath + "'");
      convert(modelPath, logPath, frames, arguments.count("com") > 0, out);
      if (!out.flush()) throw std::runtime_error("cannot write '" + outputPath + "'");
    }
  } catch (const std::exception& e) {
    std::cerr << "sot-trace-kinematics: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
