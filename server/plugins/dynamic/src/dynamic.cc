#include <sot/dynamic/dynamic.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/factory.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/suggest.hh>
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/inverse_dynamics.hh>
#include <sot/model/joint_space_inertia.hh>
#include <sot/model/load_urdf.hh>
#include <sot/model/model_error.hh>
#include <sot/model/model_path.hh>
#include <sot/model/zmp.hh>
#include <sot/solver/tree_cholesky.hh>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sot::dynamic {

// The model and its two workspaces: one for the shared forward kinematics and what reads it
// (the op points, the CoM, the inertia), one for the algorithms that run their own kinematic
// pass (the ZMP and gravity, by the Newton-Euler passes); and the factorisation of its inertia,
// which follows the model's tree.
struct Dynamic::Robot {
  explicit Robot(model::Model loaded) : model(std::move(loaded)), kinematics(model), dynamics(model) {
    inertiaFactor.setTree(model::inertiaTree(model));
  }
  model::Model model;
  model::Data kinematics;
  model::Data dynamics;
  solver::TreeCholesky inertiaFactor;
};

namespace {

std::string coordinateName(const model::Model& model, Eigen::Index i) {
  static const char* const base[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  if (i < 6) return base[i];
  return model.jointNames[static_cast<std::size_t>(i - 6)];
}

std::string describeNonFinite(double x) {
  if (std::isnan(x)) return "NaN";
  return x > 0 ? "+inf" : "-inf";
}

std::string formatMass(double kilograms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f kg", kilograms);
  return text;
}

}  // namespace

Dynamic::Dynamic(const std::string& name) : graph::Entity(name) {
  kinematics
      .computeWith([this](int& passes, graph::Time t) {
        const graph::Vector& q = state(position, t);
        model::forwardKinematics(robot_->model, robot_->kinematics, q);
        passes = static_cast<int>(++computations_.kinematics);
      })
      .dependsOn(position);
  com.computeWith([this](graph::Vector& c, graph::Time t) {
       kinematics(t);
       c = model::centerOfMass(robot_->model, robot_->kinematics);
       ++computations_.com;
     })
      .dependsOn(kinematics);
  Jcom.computeWith([this](graph::Matrix& J, graph::Time t) {
        kinematics(t);
        J = model::centerOfMassJacobian(robot_->model, robot_->kinematics);
        ++computations_.Jcom;
      })
      .dependsOn(kinematics);
  zmp.computeWith([this](graph::Vector& p, graph::Time t) {
       const graph::Vector& q = state(position, t);
       const graph::Vector& v = state(velocity, t);
       const graph::Vector& a = state(acceleration, t);
       try {
         p = model::zmp(robot_->model, robot_->dynamics, q, v, a);
       } catch (const model::ModelError& e) {
         throw graph::GraphError(zmp.path() + ": " + e.what());
       }
       ++computations_.zmp;
     })
      .dependsOn(position, velocity, acceleration);
  inertia
      .computeWith([this](graph::Matrix& A, graph::Time t) {
        kinematics(t);  // the placements at this tick's position, shared with the op points
        model::jointSpaceInertiaAfterKinematics(robot_->model, robot_->kinematics, A);
        ++computations_.inertia;
      })
      .dependsOn(kinematics);
  inertiaCholesky
      .computeWith([this](graph::Matrix& U, graph::Time t) {
        const graph::Matrix& A = inertia(t);
        if (!robot().inertiaFactor.compute(A, U)) {
          throw graph::GraphError(inertiaCholesky.path() + ": A is not positive definite");
        }
      })
      .dependsOn(inertia);
  gravity
      .computeWith([this](graph::Vector& g, graph::Time t) {
        g = model::gravityTorques(robot_->model, robot_->dynamics, state(position, t));
        ++computations_.gravity;
      })
      .dependsOn(position);

  lowerJl.computeWith([this](graph::Vector& limits, graph::Time) { limits = robot().model.lowerPositionLimits; });
  upperJl.computeWith([this](graph::Vector& limits, graph::Time) { limits = robot().model.upperPositionLimits; });

  addCommand("load", {{"FILE|MODEL"}},
             "load a URDF file, or a model by name (hrp2: MODEL/MODEL.urdf in $SOT_MODEL_PATH, the source "
             "tree, then the install prefix); op points are kept, a failing load keeps the previous model",
             [this](const graph::CommandArgs& args) { return load(args.text(0)); });
  addCommand("createOpPoint", {{"NAME"}, {"RANK|JOINT|FRAME"}},
             "make signals NAME (4x4 world placement) and JNAME (6 x nv Jacobian in NAME's own frame) of the body "
             "moved by joint RANK (free-flyer = 0; HRP-2: 6, 12 = ankles) or JOINT, or of the model's FRAME",
             [this](const graph::CommandArgs& args) {
               createOpPoint(args.text(0), args.text(1));
               return std::string();
             });
  addCommand("destroyOpPoint", {{"NAME"}}, "remove signals NAME and JNAME (inputs plugged into them are unplugged)",
             [this](const graph::CommandArgs& args) {
               destroyOpPoint(args.text(0));
               return std::string();
             });
  addCommand(
      "opPoints", {}, "list the op points: name, what was asked, frame",
      [this](const graph::CommandArgs&) { return listOpPoints(); }, graph::Effect::Describes);
  addCommand(
      "model", {}, "describe the loaded model: file, state size, joints, frames, mass",
      [this](const graph::CommandArgs&) { return describeModel(); }, graph::Effect::Describes);
  addCommand(
      "computations", {}, "how many times each output was computed (forward kinematics included)",
      [this](const graph::CommandArgs&) { return computationCounts(); }, graph::Effect::Reads);
}

Dynamic::~Dynamic() {
  for (const auto& point : opPoints_) {
    removeDynamicSignal("J" + point->name);
    removeDynamicSignal(point->name);
  }
}

std::string Dynamic::helpText() const {
  return graph::Entity::helpText() +
         "Frames: com and zmp are in world coordinates, Jcom gives d(com)/dt in world coordinates. Each op point\n"
         "NAME is the world placement of its frame; JNAME is expressed in the op point's OWN (local) frame:\n"
         "rows 1-3 the velocity of its origin, rows 4-6 its angular velocity, both in its own axes, = JNAME.dq.\n"
         "dq is the derivative of the state [x y z roll pitch yaw, joints] (rpy rates, not angular velocity).\n";
}

const Dynamic::Robot& Dynamic::robot() const {
  if (!robot_) {
    throw graph::GraphError("entity '" + name() + "' has no model: load one with '" + name() + ".load FILE.urdf' or '" +
                            name() + ".load hrp2'");
  }
  return *robot_;
}

const graph::Vector& Dynamic::state(graph::Input<graph::Vector>& input, graph::Time t) const {
  const model::Model& model = robot().model;
  const graph::Vector& value = input(t);
  if (value.size() != model.nq) {
    try {
      model.checkStateSize(value.size(), input.path().c_str());
    } catch (const model::ModelError& e) {
      throw graph::GraphError(e.what());
    }
  }
  if (!value.allFinite()) {
    Eigen::Index i = 0;
    while (std::isfinite(value[i])) ++i;
    throw graph::GraphError(input.path() + "[" + std::to_string(i) + "] (" + coordinateName(model, i) + ") is " +
                            describeNonFinite(value[i]) + ": every entry of the state must be finite");
  }
  return value;
}

std::string Dynamic::load(const std::string& fileOrModel) {
  const std::string where = name() + ".load: ";
  // Reading and parsing a model takes milliseconds (6 ms for HRP-2's), longer than a control
  // period, and a new model changes every task's Jacobians at once under a moving robot: a
  // client loads it before the loop runs (an init script), not while it ticks.
  if (inPool() && engine().loopOwned() && engine().caller() != graph::Caller::Local) {
    throw graph::GraphError(where +
                            "refused while a control loop ticks: a model is loaded by the init script, "
                            "before the robot is controlled");
  }
  std::unique_ptr<Robot> loaded;
  try {
    // A model by name comes from the model directories, which the process chose; a file is the client's.
    const bool byName = model::isModelName(fileOrModel);
    if (!byName && inPool()) engine().checkRead(fileOrModel, name() + ".load");
    const std::string file = byName ? model::findModel(fileOrModel) : fileOrModel;
    loaded = std::make_unique<Robot>(model::loadUrdf(file));
  } catch (const std::exception& e) {
    throw graph::GraphError(where + e.what() + (robot_ ? "; the previous model is kept" : ""));
  }
  std::vector<int> frames;
  for (const auto& point : opPoints_) {
    try {
      frames.push_back(resolveOperationalPoint(loaded->model, point->target));
    } catch (const graph::GraphError& e) {
      throw graph::GraphError(where + "op point '" + point->name + "' (" + point->target +
                              ") has no place in the new model: " + e.what() +
                              (robot_ ? "; the previous model is kept" : ""));
    }
  }
  robot_ = std::move(loaded);
  const int nv = robot_->model.nv;
  for (std::size_t i = 0; i < opPoints_.size(); ++i) {
    opPoints_[i]->frame = frames[i];
    opPoints_[i]->jacobianBuffer.setZero(6, nv);
  }
  for (graph::Input<graph::Vector>* input : {&velocity, &acceleration}) {
    if (!input->isPlugged() && (!input->hasValue() || (*input)(0).size() != robot_->model.nq)) {
      input->set(graph::Vector::Zero(robot_->model.nq));
    }
  }
  position.invalidate();
  lowerJl.invalidate();
  upperJl.invalidate();
  return std::string();
}

void Dynamic::createOpPoint(const std::string& pointName, const std::string& target) {
  const std::string where = name() + ".createOpPoint: ";
  const std::string jacobianName = "J" + pointName;
  if (!graph::isValidEntityName(pointName)) {
    throw graph::GraphError(where + "invalid op point name '" + pointName +
                            "' (a letter or '_', then letters, digits, '_' or '-')");
  }
  if (const auto existing = findOpPoint(pointName); existing != opPoints_.end()) {
    throw graph::GraphError(where + "op point '" + pointName + "' already exists (" + (*existing)->target +
                            "); destroyOpPoint it first");
  }
  for (const std::string& signalName : {pointName, jacobianName}) {
    if (findSignal(signalName))
      throw graph::GraphError(where + "'" + name() + "' already has a signal '" + signalName + "'");
  }
  int frame = 0;
  try {
    frame = resolveOperationalPoint(robot().model, target);
  } catch (const graph::GraphError& e) {
    throw graph::GraphError(where + e.what());
  }

  auto point = std::make_unique<OperationalPoint>();
  OperationalPoint& p = *point;
  p.name = pointName;
  p.target = target;
  p.frame = frame;
  p.jacobianBuffer.setZero(6, robot_->model.nv);
  p.placement = &addDynamicSignal(std::make_unique<graph::Output<graph::Homogeneous>>(
      this, pointName, "world placement (4x4) of op point " + pointName + " (" + target + ")"));
  p.jacobian = &addDynamicSignal(std::make_unique<graph::Output<graph::Matrix>>(
      this, jacobianName,
      "6 x nv Jacobian of " + pointName + " in its OWN frame: [v of its origin; angular velocity], both in " +
          pointName + "'s axes, = " + jacobianName + ".dq"));
  p.placement->computeWith([this, &p](graph::Homogeneous& T, graph::Time t) { computeOpPointPlacement(p, T, t); })
      .dependsOn(kinematics);
  p.jacobian->computeWith([this, &p](graph::Matrix& J, graph::Time t) { computeOpPointJacobian(p, J, t); })
      .dependsOn(kinematics);
  opPoints_.push_back(std::move(point));
}

void Dynamic::computeOpPointPlacement(OperationalPoint& point, graph::Homogeneous& placement, graph::Time t) {
  kinematics(t);
  placement = robot_->kinematics.framePlacements[static_cast<std::size_t>(point.frame)].matrix();
  ++point.placementComputations;
}

void Dynamic::computeOpPointJacobian(OperationalPoint& point, graph::Matrix& jacobian, graph::Time t) {
  kinematics(t);
  model::frameJacobian(robot_->model, robot_->kinematics, point.frame, model::ReferenceFrame::Local,
                       point.jacobianBuffer);
  jacobian = point.jacobianBuffer;
  ++point.jacobianComputations;
}

std::vector<std::unique_ptr<OperationalPoint>>::iterator Dynamic::findOpPoint(const std::string& pointName) {
  return std::find_if(opPoints_.begin(), opPoints_.end(), [&](const auto& p) { return p->name == pointName; });
}

void Dynamic::destroyOpPoint(const std::string& pointName) {
  const auto it = findOpPoint(pointName);
  if (it == opPoints_.end()) {
    std::vector<std::string> names;
    for (const auto& p : opPoints_) names.push_back(p->name);
    throw graph::GraphError(name() + ".destroyOpPoint: no op point '" + pointName + "'" +
                            graph::didYouMean(pointName, names) + (names.empty() ? " (there is none)" : ""));
  }
  removeDynamicSignal("J" + pointName);
  removeDynamicSignal(pointName);
  opPoints_.erase(it);
}

std::string Dynamic::describeModel() const {
  if (!robot_) return "no model loaded\n";
  const model::Model& model = robot_->model;
  return model.source + ": state " + std::to_string(model.nq) + " (6 free-flyer + " +
         std::to_string(model.jointNames.size()) + " joints), " + std::to_string(model.bodies.size()) + " bodies, " +
         std::to_string(model.frames.size()) + " frames, " + formatMass(model.totalMass) + "\n";
}

std::string Dynamic::listOpPoints() const {
  std::string text;
  for (const auto& p : opPoints_) {
    text += p->name + " (" + p->target + "): frame " + robot_->model.frames[static_cast<std::size_t>(p->frame)].name +
            ", signals " + p->name + " and J" + p->name + "\n";
  }
  return text;
}

std::string Dynamic::computationCounts() const {
  std::string text = "kinematics " + std::to_string(computations_.kinematics) + "\ncom " +
                     std::to_string(computations_.com) + "\nJcom " + std::to_string(computations_.Jcom) + "\nzmp " +
                     std::to_string(computations_.zmp) + "\ninertia " + std::to_string(computations_.inertia) +
                     "\ngravity " + std::to_string(computations_.gravity) + "\n";
  for (const auto& p : opPoints_) {
    text += p->name + " " + std::to_string(p->placementComputations) + "\nJ" + p->name + " " +
            std::to_string(p->jacobianComputations) + "\n";
  }
  return text;
}

SOT_ENTITY_CLASS(Dynamic, "Dynamic");

}  // namespace sot::dynamic
