#include <sot/pattern_generator/pattern_generator.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/factory.hh>
#include <sot/graph/suggest.hh>
#include <sot/graph/value_text.hh>
#include <sot/model/load_urdf.hh>
#include <sot/model/model_path.hh>

#include <cmath>
#include <functional>

namespace sot::pattern_generator {
namespace {

// A number of a parsecmd line with its bounds: "<where> :comheight: expected …".
double boundedNumber(const std::string& where, std::string_view word, double lowest, double highest, bool lowestOpen,
                     const char* unit) {
  const double value = graph::parseNumber(word, where);
  if (value < lowest || (lowestOpen && value == lowest) || value > highest) {
    throw graph::GraphError(where + ": expected " + (lowestOpen ? "more than " : "at least ") +
                            graph::formatNumber(lowest) + " and at most " + graph::formatNumber(highest) + " " + unit +
                            ", got '" + std::string(word) + "'");
  }
  return value;
}

graph::Homogeneous transformOf(const AnklePose& pose) { return WalkGenerator::ankleTransform(pose).matrix(); }

}  // namespace

// The parsecmd commands: the help line, the list in the error for an unknown command, its "did you
// mean" and the dispatch are all derived from this one table.
struct PatternGenerator::ParsecmdCommand {
  std::string name;       // ":stepheight"
  std::string arguments;  // as the help shows them ("M"); empty for none
  // Runs the command; `at` ("pg.parsecmd :stepheight") prefixes its errors.
  std::function<void(PatternGenerator&, const std::string& at, std::span<const std::string> args)> run;
};

const std::vector<PatternGenerator::ParsecmdCommand>& PatternGenerator::parsecmdCommands() {
  using Args = std::span<const std::string>;
  // A parameter of the walks planned after it: one argument, refused while walking.
  const auto parameter = [](std::function<void(WalkParameters&, const std::string& at, const std::string& word)> set) {
    return [set = std::move(set)](PatternGenerator& pg, const std::string& at, Args args) {
      if (args.size() != 1) throw graph::GraphError(at + ": expected 1 argument, got " + std::to_string(args.size()));
      if (pg.walkingNow())
        throw graph::GraphError(at + ": cannot change while walking (it applies to walks planned after)");
      set(pg.parameters_, at, args[0]);
    };
  };
  // A number within its bounds, stored where `field` says.
  const auto bounded = [parameter](double& (*field)(WalkParameters&), double lowest, double highest, bool lowestOpen,
                                   const char* unit) {
    return parameter([=](WalkParameters& p, const std::string& at, const std::string& word) {
      field(p) = boundedNumber(at, word, lowest, highest, lowestOpen, unit);
    });
  };
  static const std::vector<ParsecmdCommand> commands{
      {":samplingperiod", "S",
       bounded([](WalkParameters& p) -> double& { return p.timing.samplingPeriod; }, 0, 0.1, true, "s")},
      {":previewcontroltime", "S",
       bounded([](WalkParameters& p) -> double& { return p.previewTime; }, 0, 5, true, "s")},
      {":comheight", "M", bounded([](WalkParameters& p) -> double& { return p.comHeight; }, 0, 1.5, true, "m")},
      {":singlesupporttime", "S",
       bounded([](WalkParameters& p) -> double& { return p.timing.singleSupport; }, 0, 10, true, "s")},
      {":doublesupporttime", "S",
       bounded([](WalkParameters& p) -> double& { return p.timing.doubleSupport; }, 0, 10, true, "s")},
      {":stepheight", "M",
       bounded([](WalkParameters& p) -> double& { return p.timing.stepHeight; }, 0, 0.3, false, "m")},
      {":zmpcorrection", "PASSES", parameter([](WalkParameters& p, const std::string& at, const std::string& word) {
         const long passes = graph::parseInteger(word, at);
         if (passes < 0 || passes > 4) {
           throw graph::GraphError(at + ": expected 0 (off) to 4 correction passes, got '" + word + "'");
         }
         p.zmpCorrectionPasses = static_cast<int>(passes);
       })},
      {":stepseq", "DX DY DTHETA...",
       [](PatternGenerator& pg, const std::string& at, Args args) {
         if (args.empty() || args.size() % 3 != 0) {
           throw graph::GraphError(at + ": expected triples DX DY DTHETA (the support foot first), got " +
                                   std::to_string(args.size()) + " number" + (args.size() == 1 ? "" : "s"));
         }
         if (pg.online_) throw graph::GraphError(at + ": on-line walking is on (':velocity off' first)");
         if (pg.walkingNow())
           throw graph::GraphError(at + ": already walking; use '" + pg.name() + ".addStep' or ':stop'");
         std::vector<RelativeStep> steps;
         for (std::size_t i = 0; i < args.size(); i += 3) {
           const std::string which = at + " (step " + std::to_string(i / 3 + 1) + ")";
           steps.push_back({graph::parseNumber(args[i], which), graph::parseNumber(args[i + 1], which),
                            graph::parseNumber(args[i + 2], which)});
         }
         pg.startWalk(steps);
       }},
      {":stop", "",
       [](PatternGenerator& pg, const std::string& at, Args args) {
         if (!args.empty()) throw graph::GraphError(at + ": takes no argument, got " + std::to_string(args.size()));
         pg.stopWalk();
       }},
      {":velocity", "VX VY OMEGA | on | off",
       [](PatternGenerator& pg, const std::string& at, Args args) {
         const bool onOff = args.size() == 1 && (args[0] == "on" || args[0] == "off");
         if (!onOff && args.size() != 3) {
           throw graph::GraphError(at + ": expected VX VY (m/s) OMEGA (degrees/s), 'on' (follow the input " +
                                   pg.velocity.path() + ") or 'off', got " + std::to_string(args.size()) + " argument" +
                                   (args.size() == 1 ? "" : "s"));
         }
         if (onOff && args[0] == "off") {
           pg.stopWalk();
           return;
         }
         if (!pg.online_ && pg.walkingNow()) {
           throw graph::GraphError(at + ": a :stepseq walk is under way (wait for its end or ':stop' it)");
         }
         if (onOff && !pg.velocity.hasValue()) {
           throw graph::GraphError(at + ": " + pg.velocity.path() + " has no value (plug it, or give VX VY OMEGA)");
         }
         if (!onOff) {
           graph::Vector v(3);
           const char* names[3] = {" (VX)", " (VY)", " (OMEGA)"};
           for (int i = 0; i < 3; ++i) {
             v[i] = graph::parseNumber(args[i], at + names[i]);
             if (!std::isfinite(v[i])) throw graph::GraphError(at + names[i] + ": expected a finite number");
           }
           pg.velocity.set(v);
         }
         pg.online_ = true;
       }},
  };
  return commands;
}

PatternGenerator::PatternGenerator(const std::string& name) : graph::Entity(name) {
  comref.computeWith([this](graph::Vector& v, graph::Time t) { v = current(t).com; }).dependsOn(position);
  dcomref.computeWith([this](graph::Vector& v, graph::Time t) { v = current(t).comVelocity; }).dependsOn(position);
  zmpref.computeWith([this](graph::Vector& v, graph::Time t) { v = current(t).zmpReference; }).dependsOn(position);
  leftfootref.computeWith([this](graph::Homogeneous& m, graph::Time t) { m = transformOf(current(t).left); })
      .dependsOn(position);
  rightfootref.computeWith([this](graph::Homogeneous& m, graph::Time t) { m = transformOf(current(t).right); })
      .dependsOn(position);
  waistattitude.computeWith([this](graph::Vector& v, graph::Time t) { v = current(t).q.segment<3>(3); })
      .dependsOn(position);
  waistposition.computeWith([this](graph::Vector& v, graph::Time t) { v = current(t).q.head<3>(); })
      .dependsOn(position);
  jointref.computeWith([this](graph::Vector& v, graph::Time t) { v = current(t).q; }).dependsOn(position);
  zmpplan.computeWith([this](graph::Vector& v, graph::Time t) { v = current(t).zmpPlan; }).dependsOn(position);
  contactphase.computeWith([this](int& phase, graph::Time t) { phase = static_cast<int>(current(t).phase); })
      .dependsOn(position);
  inprocess.computeWith([this](graph::Vector& v, graph::Time t) {
    v.resize(1);
    v[0] = walkingAt(t) ? 1.0 : 0.0;
  });
  // Its size changes at each landing only, so walking on between landings allocates nothing.
  footprints.computeWith([this](graph::Vector& v, graph::Time t) {
    if (!walkingAt(t)) {
      v.resize(0);
      return;
    }
    const GaitSchedule& schedule = generator_->schedule();
    const std::vector<Footprint>& prints = schedule.footprints();
    const double k = sampleIndex(t);
    std::size_t first = 1;
    while (first < prints.size() && schedule.landing(static_cast<int>(first)) < k) ++first;
    v.resize(static_cast<Eigen::Index>(4 * (prints.size() - first)));
    for (std::size_t i = first; i < prints.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(4 * (i - first));
      v.segment<4>(row) << prints[i].position.x(), prints[i].position.y(), prints[i].yaw,
          prints[i].foot == Foot::Right ? 0.0 : 1.0;
    }
  });

  std::string parsecmdHelp;
  for (const ParsecmdCommand& command : parsecmdCommands()) {
    parsecmdHelp += parsecmdHelp.empty() ? "one walking command: " : ", ";
    parsecmdHelp += command.name;
    if (!command.arguments.empty()) parsecmdHelp += " " + command.arguments;
  }
  addCommand("parsecmd", {{"COMMAND", graph::ArgKind::Rest}}, parsecmdHelp,
             [this](const graph::CommandArgs& args) { return parseCommand(args.rest(0)); });
  addCommand("addStep",
             {{"DX", graph::ArgKind::Number}, {"DY", graph::ArgKind::Number}, {"DTHETA", graph::ArgKind::Number}},
             "one more footprint relative to the last one (θ in degrees); starts a walk when standing",
             [this](const graph::CommandArgs& args) {
               if (online_) throw graph::GraphError(args.where() + ": on-line walking is on (':velocity off' first)");
               const RelativeStep step{args.number(0), args.number(1), args.number(2)};
               addSteps(std::span(&step, 1));
               return std::string();
             });
  addCommand("loadModel", {{"URDF", graph::ArgKind::Text}}, "the robot model for the IK (default: the project's HRP-2)",
             [this](const graph::CommandArgs& args) {
               if (generator_ && walkingAt(engine().time()))
                 throw graph::GraphError(args.where() + ": not while walking");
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
      const std::string file = modelPath_.empty() ? model::findModel("hrp2") : modelPath_;
      model_ = std::make_unique<model::Model>(model::loadUrdf(file));
      generator_ = std::make_unique<WalkGenerator>(*model_);
    } catch (const std::exception& e) {
      model_.reset();
      throw graph::GraphError(name() + ": cannot load the robot model (" + e.what() + "); give one with '" + name() +
                              ".loadModel URDF'");
    }
  }
  return *generator_;
}

std::string PatternGenerator::parseCommand(std::span<const std::string> words) {
  const std::string where = name() + ".parsecmd";
  if (words.empty())
    throw graph::GraphError(where + ": expected a command such as ':stepseq' (see '" + name() + ".help')");
  const std::string& requested = words[0];
  std::vector<std::string> names;
  std::string list;
  for (const ParsecmdCommand& command : parsecmdCommands()) {
    if (command.name == requested) {
      command.run(*this, where + " " + requested, words.subspan(1));
      return std::string();
    }
    names.push_back(command.name);
    list += (list.empty() ? "" : " ") + command.name;
  }
  throw graph::GraphError(where + ": unknown command '" + requested + "'" + graph::didYouMean(requested, names) +
                          " (commands: " + list + ")");
}

bool PatternGenerator::walkingNow() const { return generator_ && walkingAt(engine().time()); }

graph::Vector PatternGenerator::readPosition(graph::Time t) {
  const graph::Vector q = position(t);
  WalkGenerator& g = generator();
  if (q.size() != g.model().nq) {
    throw graph::GraphError(position.path() + ": expected the robot state of " + std::to_string(g.model().nq) +
                            " entries, got " + std::to_string(q.size()));
  }
  return q;
}

void PatternGenerator::startWalk(std::span<const RelativeStep> steps) {
  planWalk(readPosition(engine().time()), steps, parameters_);
  invalidateOutputs();
}

void PatternGenerator::planWalk(const graph::Vector& q, std::span<const RelativeStep> steps,
                                const WalkParameters& parameters) {
  try {
    generator_->start(q, steps, parameters);
  } catch (const std::exception& e) {
    throw graph::GraphError(name() + ": walk refused: " + e.what());
  }
  commandTime_ = engine().time();
  walkStart_ = commandTime_ + 1;
  stepsDecided_ = 0;
}

void PatternGenerator::stopWalk() {
  online_ = false;
  if (!walkingNow()) return;
  generator_->stop(static_cast<int>(std::floor(sampleIndex(engine().time()))));
  invalidateOutputs();
}

RelativeStep PatternGenerator::supportTriple(const graph::Vector& q, Foot support) {
  Eigen::Isometry3d right, left;
  generator_->ankles(q, right, left);
  const Eigen::Isometry3d& foot = support == Foot::Right ? right : left;
  const Eigen::Vector2d relative = Eigen::Rotation2Dd(q[5]).inverse() * (foot.translation().head<2>() - q.head<2>());
  return {relative.x(), relative.y(), 0};
}

WalkParameters PatternGenerator::onlineStart() const {
  WalkParameters online = parameters_;
  const GaitTiming& timing = parameters_.timing;
  online.timing.initialHold = std::min(timing.initialHold, kOnlineInitialHold);
  online.timing.initialDoubleSupport =
      std::min(timing.initialDoubleSupport, timing.singleSupport + timing.doubleSupport);
  online.timing.finalHold = std::min(timing.finalHold, kOnlineFinalHold);
  return online;
}

WalkVelocity PatternGenerator::commandedVelocity(graph::Time t) {
  const graph::Vector& v = velocity(t);
  if (v.size() != 3 || !v.allFinite()) {
    throw graph::GraphError(velocity.path() + ": expected 3 finite numbers (vx vy in m/s, omega in degrees/s), got " +
                            graph::formatValue(v));
  }
  return saturate({v[0], v[1], v[2]}, velocityLimits_);
}

void PatternGenerator::steer(graph::Time t) {
  const WalkVelocity v = commandedVelocity(t);
  const bool still = isStill(v, velocityLimits_);
  const GaitTiming& timing = parameters_.timing;
  const double stepPeriod = timing.singleSupport + timing.doubleSupport;
  // Enough steps ahead that the preview never sees the walk end while the velocity asks to go on.
  const int horizon = static_cast<int>(std::ceil(parameters_.previewTime / stepPeriod)) + 1;
  if (!walkingAt(t)) {
    if (!startsWalk(v, velocityLimits_)) return;
    // The foot on the side of the motion (or of the turn) moves first; forward, the left one.
    const bool rightFirst = v.lateral < -1e-9 || (std::abs(v.lateral) <= 1e-9 && v.turnDegrees < 0);
    const Foot support = rightFirst ? Foot::Left : Foot::Right;
    const graph::Vector q = readPosition(t);
    std::vector<RelativeStep> steps{supportTriple(q, support)};
    const std::vector<RelativeStep> ahead = stepsFor(v, support, horizon, stepPeriod, parameters_.limits);
    steps.insert(steps.end(), ahead.begin(), ahead.end());
    planWalk(q, steps, onlineStart());
    decided_ = v;
    decidedAt_ = t;
    return;
  }
  if (t < walkStart_) return;
  WalkGenerator& g = *generator_;
  const int k = static_cast<int>(std::floor(sampleIndex(t)));
  const int begun = g.stepsBegun(k);
  // A swing beginning decides the steps after it; in between, a velocity that has changed decides
  // them again (at most every kRedecideInterval), so that a walk answers within the step under
  // way rather than the next one.
  const bool swingBegan = begun > stepsDecided_;
  const bool changed =
      double(t - decidedAt_) * engine().dt() >= kRedecideInterval &&
      (still != isStill(decided_, velocityLimits_) || std::abs(v.forward - decided_.forward) > kRedecideLinear ||
       std::abs(v.lateral - decided_.lateral) > kRedecideLinear ||
       std::abs(v.turnDegrees - decided_.turnDegrees) > kRedecideTurnDegrees);
  if (!swingBegan && !changed) return;
  // The swing about to begin keeps its footprint: changed so late, the swing leg's motion would
  // move the multibody ZMP within the preview's nearest, heaviest samples. A stop is the
  // exception: that swing then puts the feet side by side, so that the robot stops within a step.
  const int keepWithin =
      swingBegan || still ? 0 : static_cast<int>(std::lround(kRedecideLock / g.parameters().timing.samplingPeriod));
  stepsDecided_ = begun;
  decided_ = v;
  decidedAt_ = t;
  const int kept = g.stepsBegun(k + keepWithin);
  if (kept == g.schedule().stepCount()) return;  // the last step is under way or about to be
  const Foot support = g.schedule().footprints()[kept].foot;
  const std::vector<RelativeStep> ahead =
      still ? std::vector<RelativeStep>() : stepsFor(v, support, horizon, stepPeriod, g.parameters().limits);
  g.replaceSteps(k, ahead, keepWithin);
}

void PatternGenerator::addSteps(std::span<const RelativeStep> steps) {
  const graph::Time now = engine().time();
  if (!generator_ || !walkingAt(now)) {
    // Standing: a walk of this one step, the other foot supporting.
    if (steps.size() != 1 || steps[0].dy == 0) {
      throw graph::GraphError(name() + ".addStep: standing, the step's dy must say which foot moves (positive: left)");
    }
    const graph::Vector q = readPosition(now);
    const RelativeStep walk[2] = {supportTriple(q, steps[0].dy > 0 ? Foot::Right : Foot::Left), steps[0]};
    startWalk(walk);
    return;
  }
  try {
    generator_->addSteps(static_cast<int>(std::floor(sampleIndex(now))), steps);
  } catch (const std::exception& e) {
    throw graph::GraphError(name() + ".addStep: " + e.what());
  }
  invalidateOutputs();
}

void PatternGenerator::invalidateOutputs() {
  currentValid_ = false;
  for (graph::SignalBase* s : signals()) {
    if (!s->isInput()) s->invalidate();
  }
}

double PatternGenerator::sampleIndex(graph::Time t) const {
  return double(t - walkStart_) * engine().dt() / generator_->parameters().timing.samplingPeriod;
}

bool PatternGenerator::walkingAt(graph::Time t) const {
  if (!generator_ || !generator_->planned() || t < commandTime_) return false;
  return sampleIndex(t) < generator_->length() - 1;
}

const WalkSample& PatternGenerator::current(graph::Time t) {
  if (currentValid_ && t == currentTime_) return current_;
  WalkGenerator& g = generator();
  try {
    if (online_) steer(t);
    if (!g.planned() || t < walkStart_) {
      const graph::Vector q = position(t);
      if (q.size() != g.model().nq) {
        throw graph::GraphError(position.path() + ": expected the robot state of " + std::to_string(g.model().nq) +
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
  } catch (const graph::GraphError&) {
    throw;
  } catch (const std::exception& e) {
    throw graph::GraphError(name() + ": " + e.what());
  }
  currentTime_ = t;
  currentValid_ = true;
  return current_;
}

SOT_ENTITY_CLASS(PatternGenerator, "PatternGenerator");

}  // namespace sot::pattern_generator
