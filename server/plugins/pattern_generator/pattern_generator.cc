#include "pattern_generator.hh"

#include <sot/graph/engine.hh>
#include <sot/graph/factory.hh>
#include <sot/graph/suggest.hh>
#include <sot/graph/value_text.hh>
#include <sot/model/load_urdf.hh>

#include <cmath>

namespace sot::pattern_generator {
namespace {

// A number of a parsecmd line with its bounds: "<where> :comheight: expected …".
double boundedNumber(const std::string& where, std::string_view word, double lowest, double highest, bool lowestOpen,
                     const char* unit) {
  const double value = parseNumber(word, where);
  if (value < lowest || (lowestOpen && value == lowest) || value > highest) {
    throw GraphError(where + ": expected " + (lowestOpen ? "more than " : "at least ") + formatNumber(lowest) +
                     " and at most " + formatNumber(highest) + " " + unit + ", got '" + std::string(word) + "'");
  }
  return value;
}

const std::vector<std::string> kParsecmdCommands{
    ":samplingperiod", ":previewcontroltime", ":comheight", ":singlesupporttime", ":doublesupporttime",
    ":stepheight",     ":zmpcorrection",      ":stepseq",   ":stop"};

Homogeneous transformOf(const AnklePose& pose) { return WalkGenerator::ankleTransform(pose).matrix(); }

}  // namespace

PatternGenerator::PatternGenerator(const std::string& name) : Entity(name), modelPath_(SOT_PG_DEFAULT_URDF) {
  comref.computeWith([this](Vector& v, Time t) { v = current(t).com; }).dependsOn(position);
  dcomref.computeWith([this](Vector& v, Time t) { v = current(t).comVelocity; }).dependsOn(position);
  zmpref.computeWith([this](Vector& v, Time t) { v = current(t).zmpReference; }).dependsOn(position);
  leftfootref.computeWith([this](Homogeneous& m, Time t) { m = transformOf(current(t).left); }).dependsOn(position);
  rightfootref.computeWith([this](Homogeneous& m, Time t) { m = transformOf(current(t).right); }).dependsOn(position);
  waistattitude.computeWith([this](Vector& v, Time t) { v = current(t).q.segment<3>(3); }).dependsOn(position);
  waistposition.computeWith([this](Vector& v, Time t) { v = current(t).q.head<3>(); }).dependsOn(position);
  jointref.computeWith([this](Vector& v, Time t) { v = current(t).q; }).dependsOn(position);
  zmpplan.computeWith([this](Vector& v, Time t) { v = current(t).zmpPlan; }).dependsOn(position);
  contactphase.computeWith([this](int& phase, Time t) { phase = static_cast<int>(current(t).phase); })
      .dependsOn(position);
  inprocess.computeWith([this](Vector& v, Time t) {
    v.resize(1);
    v[0] = walkingAt(t) ? 1.0 : 0.0;
  });

  addCommand("parsecmd", {{"COMMAND", ArgKind::Rest}},
             "one walking command: :samplingperiod S, :previewcontroltime S, :comheight M, :singlesupporttime S, "
             ":doublesupporttime S, :stepheight M, :zmpcorrection PASSES, :stepseq DX DY DTHETA..., :stop",
             [this](const CommandArgs& args) { return parseCommand(args.rest(0)); });
  addCommand("addStep", {{"DX", ArgKind::Number}, {"DY", ArgKind::Number}, {"DTHETA", ArgKind::Number}},
             "one more footprint relative to the last one (θ in degrees); starts a walk when standing",
             [this](const CommandArgs& args) {
               const RelativeStep step{args.number(0), args.number(1), args.number(2)};
               addSteps(std::span(&step, 1));
               return std::string();
             });
  addCommand("loadModel", {{"URDF", ArgKind::Text}}, "the robot model for the IK (default: the project's HRP-2)",
             [this](const CommandArgs& args) {
               if (generator_ && walkingAt(engine().time())) throw GraphError(args.where() + ": not while walking");
               auto loaded = std::make_unique<model::Model>(model::loadUrdf(args.text(0)));
               auto generator = std::make_unique<WalkGenerator>(*loaded);
               generator_ = std::move(generator);
               model_ = std::move(loaded);
               modelPath_ = args.text(0);
               invalidateOutputs();
               return std::string();
             });
}

PatternGenerator::~PatternGenerator() = default;

WalkGenerator& PatternGenerator::generator() {
  if (!generator_) {
    try {
      model_ = std::make_unique<model::Model>(model::loadUrdf(modelPath_));
      generator_ = std::make_unique<WalkGenerator>(*model_);
    } catch (const std::exception& e) {
      model_.reset();
      throw GraphError(name() + ": cannot load the robot model (" + e.what() + "); give one with '" + name() +
                       ".loadModel URDF'");
    }
  }
  return *generator_;
}

std::string PatternGenerator::parseCommand(std::span<const std::string> words) {
  const std::string where = name() + ".parsecmd";
  if (words.empty()) throw GraphError(where + ": expected a command such as ':stepseq' (see '" + name() + ".help')");
  const std::string& command = words[0];
  const std::span<const std::string> args = words.subspan(1);
  const std::string at = where + " " + command;
  bool known = false;
  for (const std::string& c : kParsecmdCommands) known = known || c == command;
  if (!known) {
    throw GraphError(where + ": unknown command '" + command + "'" + didYouMean(command, kParsecmdCommands) +
                     " (commands: :samplingperiod :previewcontroltime :comheight :singlesupporttime "
                     ":doublesupporttime :stepheight :zmpcorrection :stepseq :stop)");
  }
  const bool walking = generator_ && walkingAt(engine().time());

  if (command == ":stop") {
    if (!args.empty()) throw GraphError(at + ": takes no argument, got " + std::to_string(args.size()));
    if (!walking) return std::string();
    const double index = sampleIndex(engine().time());
    generator_->stop(static_cast<int>(std::floor(index)));
    invalidateOutputs();
    return std::string();
  }
  if (command == ":stepseq") {
    if (args.empty() || args.size() % 3 != 0) {
      throw GraphError(at + ": expected triples DX DY DTHETA (the support foot first), got " +
                       std::to_string(args.size()) + " number" + (args.size() == 1 ? "" : "s"));
    }
    if (walking) throw GraphError(at + ": already walking; use '" + name() + ".addStep' or ':stop'");
    std::vector<RelativeStep> steps;
    for (std::size_t i = 0; i < args.size(); i += 3) {
      const std::string which = at + " (step " + std::to_string(i / 3 + 1) + ")";
      steps.push_back({parseNumber(args[i], which), parseNumber(args[i + 1], which), parseNumber(args[i + 2], which)});
    }
    startWalk(steps);
    return std::string();
  }

  if (args.size() != 1) throw GraphError(at + ": expected 1 argument, got " + std::to_string(args.size()));
  if (walking) throw GraphError(at + ": cannot change while walking (it applies to walks planned after)");
  WalkParameters& p = parameters_;
  if (command == ":samplingperiod") {
    p.timing.samplingPeriod = boundedNumber(at, args[0], 0, 0.1, true, "s");
  } else if (command == ":previewcontroltime") {
    p.previewTime = boundedNumber(at, args[0], 0, 5, true, "s");
  } else if (command == ":comheight") {
    p.comHeight = boundedNumber(at, args[0], 0, 1.5, true, "m");
  } else if (command == ":singlesupporttime") {
    p.timing.singleSupport = boundedNumber(at, args[0], 0, 10, true, "s");
  } else if (command == ":doublesupporttime") {
    p.timing.doubleSupport = boundedNumber(at, args[0], 0, 10, true, "s");
  } else if (command == ":stepheight") {
    p.timing.stepHeight = boundedNumber(at, args[0], 0, 0.3, false, "m");
  } else if (command == ":zmpcorrection") {
    const long passes = parseInteger(args[0], at);
    if (passes < 0 || passes > 4) {
      throw GraphError(at + ": expected 0 (off) to 4 correction passes, got '" + args[0] + "'");
    }
    p.zmpCorrectionPasses = static_cast<int>(passes);
  }
  return std::string();
}

Vector PatternGenerator::readPosition() {
  const Vector q = position(engine().time());
  WalkGenerator& g = generator();
  if (q.size() != g.model().nq) {
    throw GraphError(position.path() + ": expected the robot state of " + std::to_string(g.model().nq) +
                     " entries, got " + std::to_string(q.size()));
  }
  return q;
}

void PatternGenerator::startWalk(std::span<const RelativeStep> steps) {
  const Vector q = readPosition();
  try {
    generator_->start(q, steps, parameters_);
  } catch (const std::exception& e) {
    throw GraphError(name() + ": walk refused: " + e.what());
  }
  commandTime_ = engine().time();
  walkStart_ = commandTime_ + 1;
  invalidateOutputs();
}

void PatternGenerator::addSteps(std::span<const RelativeStep> steps) {
  const Time now = engine().time();
  if (!generator_ || !walkingAt(now)) {
    // Standing: a walk of this one step, the other foot supporting.
    if (steps.size() != 1 || steps[0].dy == 0) {
      throw GraphError(name() + ".addStep: standing, the step's dy must say which foot moves (positive: left)");
    }
    const Vector q = readPosition();
    Eigen::Isometry3d right, left;
    generator_->ankles(q, right, left);
    const Eigen::Isometry3d& support = steps[0].dy > 0 ? right : left;
    const Eigen::Rotation2Dd waistYaw(q[5]);
    const Eigen::Vector2d relative = waistYaw.inverse() * (support.translation().head<2>() - q.head<2>());
    const RelativeStep first{relative.x(), relative.y(), 0};
    const RelativeStep walk[2] = {first, steps[0]};
    startWalk(walk);
    return;
  }
  try {
    generator_->addSteps(static_cast<int>(std::floor(sampleIndex(now))), steps);
  } catch (const std::exception& e) {
    throw GraphError(name() + ".addStep: " + e.what());
  }
  invalidateOutputs();
}

void PatternGenerator::invalidateOutputs() {
  currentValid_ = false;
  for (SignalBase* s : signals()) {
    if (!s->isInput()) s->invalidate();
  }
}

double PatternGenerator::sampleIndex(Time t) const {
  return double(t - walkStart_) * engine().dt() / generator_->parameters().timing.samplingPeriod;
}

bool PatternGenerator::walkingAt(Time t) const {
  if (!generator_ || !generator_->planned() || t < commandTime_) return false;
  return sampleIndex(t) < generator_->length() - 1;
}

const WalkSample& PatternGenerator::current(Time t) {
  if (currentValid_ && t == currentTime_) return current_;
  WalkGenerator& g = generator();
  try {
    if (!g.planned() || t < walkStart_) {
      const Vector q = position(t);
      if (q.size() != g.model().nq) {
        throw GraphError(position.path() + ": expected the robot state of " + std::to_string(g.model().nq) +
                         " entries, got " + std::to_string(q.size()));
      }
      g.standing(q, current_);
    } else {
      const double period = g.parameters().timing.samplingPeriod;
      const double index = double(t - walkStart_) * engine().dt() / period;
      const int k = static_cast<int>(std::floor(index));
      const double fraction = index - k;
      current_ = g.sample(k);
      if (fraction > 1e-9 && k + 1 < g.length()) {
        next_ = g.sample(k + 1);
        auto blend = [fraction](auto& a, const auto& b) { a += fraction * (b - a); };
        blend(current_.com, next_.com);
        blend(current_.comVelocity, next_.comVelocity);
        blend(current_.zmpReference, next_.zmpReference);
        blend(current_.zmpPlan, next_.zmpPlan);
        blend(current_.q, next_.q);
        blend(current_.right.position, next_.right.position);
        blend(current_.left.position, next_.left.position);
        current_.right.yaw += fraction * (next_.right.yaw - current_.right.yaw);
        current_.left.yaw += fraction * (next_.left.yaw - current_.left.yaw);
        current_.waistYaw = current_.q[5];
      }
    }
  } catch (const GraphError&) {
    throw;
  } catch (const std::exception& e) {
    throw GraphError(name() + ": " + e.what());
  }
  currentTime_ = t;
  currentValid_ = true;
  return current_;
}

SOT_ENTITY_CLASS(PatternGenerator, "PatternGenerator");

}  // namespace sot::pattern_generator
