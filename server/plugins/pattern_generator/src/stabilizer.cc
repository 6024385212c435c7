#include <sot/pattern_generator/stabilizer.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/factory.hh>
#include <sot/graph/value_text.hh>

#include <Eigen/Geometry>

#include <algorithm>

namespace sot::pattern_generator {
namespace {

AnkleDampingControl::FootMeasure measureOf(const graph::Vector& wrench, const std::string& what,
                                           const graph::Homogeneous& foot, const graph::Vector& zmp, bool aim) {
  if (wrench.size() != 6)
    throw graph::GraphError(what + ": expected a wrench of 6, got " + std::to_string(wrench.size()));
  AnkleDampingControl::FootMeasure m;
  m.wrench = wrench;
  m.aimAtTarget = aim;
  if (aim) {
    if (zmp.size() < 2) throw graph::GraphError("zmpplan: expected 3 entries, got " + std::to_string(zmp.size()));
    const Eigen::Vector3d offset(zmp[0] - foot(0, 3), zmp[1] - foot(1, 3), 0);
    m.copTarget = (foot.topLeftCorner<3, 3>().transpose() * offset).head<2>();
  }
  return m;
}

}  // namespace

Stabilizer::Stabilizer(const std::string& name) : graph::Entity(name) {
  jointref
      .computeWith([this](graph::Vector& q, graph::Time t) {
        advance(t);
        q = jointrefIN(t);
        if (!on_) return;
        if (q.size() <= kLeftAnkleRoll) {
          throw graph::GraphError(jointrefIN.path() + ": expected the HRP-2 state (36), got " +
                                  std::to_string(q.size()));
        }
        q[kRightAnklePitch] += control_.rotation(0).y();
        q[kRightAnkleRoll] += control_.rotation(0).x();
        q[kLeftAnklePitch] += control_.rotation(1).y();
        q[kLeftAnkleRoll] += control_.rotation(1).x();
      })
      .dependsOn(jointrefIN, forceRLEG, forceLLEG, zmpplan, contactphase, rightfootref, leftfootref);
  ankleoffsets
      .computeWith([this](graph::Vector& v, graph::Time t) {
        advance(t);
        v.resize(4);
        v << control_.rotation(0).y(), control_.rotation(0).x(), control_.rotation(1).y(), control_.rotation(1).x();
      })
      .dependsOn(forceRLEG, forceLLEG, zmpplan, contactphase, rightfootref, leftfootref);

  auto parameter = [this](const char* command, const char* help, double AnkleDampingControl::Parameters::*field,
                          double lowest, bool positive) {
    addCommand(command, {{"VALUE", graph::ArgKind::Number}}, help,
               [this, field, lowest, positive](const graph::CommandArgs& args) {
                 const double v = args.number(0);
                 if (v < lowest || (positive && v <= lowest)) {
                   throw graph::GraphError(args.where() + ": expected " + (positive ? "more than " : "at least ") +
                                           graph::formatNumber(lowest) + ", got " + graph::formatNumber(v));
                 }
                 control_.parameters().*field = v;
                 return std::string();
               });
  };
  parameter("setGain", "k (1/s), 0.3 to 0.5 worked", &AnkleDampingControl::Parameters::gain, 0, false);
  parameter("setDeadBand", "dead band on the centre of pressure (m)", &AnkleDampingControl::Parameters::deadBand, 0,
            false);
  parameter("setLeakTime", "T_leak (s): the angle returns to zero with it", &AnkleDampingControl::Parameters::leakTime,
            0, true);
  parameter("setFilterTime", "low-pass time constant of the wrenches (s)", &AnkleDampingControl::Parameters::filterTime,
            0, false);
  parameter("setWeight", "m·g of the robot (N)", &AnkleDampingControl::Parameters::weight, 0, true);
  parameter("setMaxAngle", "bound on each correction (rad)", &AnkleDampingControl::Parameters::maxAngle, 0, false);
  addCommand("on", {}, "start correcting (from zero corrections)", [this](const graph::CommandArgs&) {
    control_.reset();
    on_ = true;
    lastUpdate_ = std::numeric_limits<graph::Time>::min();
    jointref.invalidate();
    ankleoffsets.invalidate();
    return std::string();
  });
  addCommand("off", {}, "stop correcting: jointref = jointrefIN", [this](const graph::CommandArgs&) {
    on_ = false;
    control_.reset();
    jointref.invalidate();
    ankleoffsets.invalidate();
    return std::string();
  });
  addCommand(
      "parameters", {}, "the current settings",
      [this](const graph::CommandArgs&) {
        const AnkleDampingControl::Parameters& p = control_.parameters();
        return std::string(on_ ? "on" : "off") + ": gain " + graph::formatNumber(p.gain) + " 1/s, dead band " +
               graph::formatNumber(p.deadBand) + " m, leak " + graph::formatNumber(p.leakTime) + " s, filter " +
               graph::formatNumber(p.filterTime) + " s, weight " + graph::formatNumber(p.weight) + " N, max angle " +
               graph::formatNumber(p.maxAngle) + " rad\n";
      },
      graph::Effect::Reads);
}

void Stabilizer::advance(graph::Time t) {
  if (!on_ || t <= lastUpdate_) return;
  const double dt = lastUpdate_ == std::numeric_limits<graph::Time>::min()
                        ? 0.0
                        : std::min(0.05, double(t - lastUpdate_) * engine().dt());
  lastUpdate_ = t;
  const int phase = contactphase(t);
  const bool aimRight = phase == 2, aimLeft = phase == 1;
  const graph::Vector& zmp = zmpplan(t);
  control_.update(dt, measureOf(forceRLEG(t), forceRLEG.path(), rightfootref(t), zmp, aimRight),
                  measureOf(forceLLEG(t), forceLLEG.path(), leftfootref(t), zmp, aimLeft));
}

SOT_ENTITY_CLASS(Stabilizer, "Stabilizer");

}  // namespace sot::pattern_generator
