#include <sot/graph/engine.hh>
#include <sot/graph/entity.hh>
#include <sot/graph/signal.hh>
#include <sot/graph/tick_profile.hh>

#include <algorithm>
#include <unordered_set>

namespace sot::graph {
namespace {

// For entities in no pool. Constant-initialised: an access needs no guard of an initialisation.
constinit thread_local EvaluationContext unpooledEvaluation{};

}  // namespace

SignalBase::SignalBase(Entity* owner, std::string name, SignalType type, Direction direction, std::string help)
    : owner_(owner), name_(std::move(name)), type_(type), direction_(direction), help_(std::move(help)) {
  owner_->registerSignal(this);
  context_ = owner_->evaluationContext();
  structureChanged();
}

SignalBase::~SignalBase() {
  structureChanged();
  detachSource();
  for (SignalBase* up : dependencies_) eraseFrom(up->dependents_, this);
  const std::string gone = path();
  for (SignalBase* down : dependents_) {
    eraseFrom(down->dependencies_, this);
    if (down->source_ == this) {
      down->source_ = nullptr;
      down->lostSource_ = "it was plugged into " + gone + ", which no longer exists";
      down->sourceChanged();
      down->invalidate();
    }
  }
  owner_->unregisterSignal(this);
}

Time SignalBase::currentTime() const { return owner_->inPool() ? owner_->engine().time() : lastTime_; }

std::string SignalBase::path() const { return owner_->name() + "." + name_; }

void SignalBase::assign(const Value&) {
  throw GraphError(path() + " is an output signal: it cannot be set (set an input instead)");
}

void throwTypeMismatch(const SignalBase& target, const Value& value) {
  throw GraphError("cannot set " + target.path() + ": it holds a " + std::string(typeName(target.type())) + ", not a " +
                   std::string(typeName(static_cast<SignalType>(value.index()))));
}

void SignalBase::plug(SignalBase& source) {
  if (!isInput()) {
    throw GraphError("cannot plug into " + path() + ": it is an output signal (plug an output into an input)");
  }
  if (&source == this) throw GraphError("cannot plug " + path() + " into itself");
  if (source.type() != type()) {
    throw GraphError("cannot plug " + source.path() + " (" + std::string(typeName(source.type())) + ") into " + path() +
                     " (" + std::string(typeName(type())) + "): the types differ");
  }
  if (isUpstreamOf(source)) {
    throw GraphError("cannot plug " + source.path() + " into " + path() + ": " + source.path() + " is computed from " +
                     path() + ", so the plug would close a cycle");
  }
  detachSource();
  structureChanged();
  source_ = &source;
  source.dependents_.push_back(this);
  lostSource_.clear();
  sourceChanged();
  invalidate();
}

void SignalBase::unplug() {
  if (!isInput()) throw GraphError("cannot unplug " + path() + ": it is an output signal");
  detachSource();
  lostSource_.clear();
  invalidate();
}

void SignalBase::detachSource() {
  if (!source_) return;
  structureChanged();
  eraseFrom(source_->dependents_, this);
  source_ = nullptr;
  sourceChanged();
}

bool SignalBase::isUpstreamOf(const SignalBase& other) const {
  std::vector<const SignalBase*> todo{&other};
  std::unordered_set<const SignalBase*> seen;
  while (!todo.empty()) {
    const SignalBase* s = todo.back();
    todo.pop_back();
    if (s == this) return true;
    if (!seen.insert(s).second) continue;
    if (s->source_) todo.push_back(s->source_);
    for (const SignalBase* up : s->dependencies_) todo.push_back(up);
  }
  return false;
}

void SignalBase::invalidate() {
  freshUntil_ = kStale;
  // Iterative walk so that long chains cannot overflow the stack.
  std::vector<SignalBase*> todo(dependents_.begin(), dependents_.end());
  std::unordered_set<SignalBase*> seen{this};
  while (!todo.empty()) {
    SignalBase* s = todo.back();
    todo.pop_back();
    if (!seen.insert(s).second) continue;
    s->freshUntil_ = kStale;
    for (SignalBase* d : s->dependents_) todo.push_back(d);
  }
}

void SignalBase::addDependency(SignalBase& upstream) {
  if (std::find(dependencies_.begin(), dependencies_.end(), &upstream) != dependencies_.end()) return;
  structureChanged();
  dependencies_.push_back(&upstream);
  upstream.dependents_.push_back(this);
  invalidate();
}

void SignalBase::removeDependency(SignalBase& upstream) {
  structureChanged();
  eraseFrom(dependencies_, &upstream);
  eraseFrom(upstream.dependents_, this);
  invalidate();
}

void SignalBase::eraseFrom(std::vector<SignalBase*>& list, const SignalBase* s) {
  list.erase(std::remove(list.begin(), list.end(), s), list.end());
}

EvaluationContext& SignalBase::threadContext() { return unpooledEvaluation; }

void SignalBase::evaluateRoot(EvaluationContext& context, Time t) {
  if (planStructure_ == context.structure) {
    context.replaying = true;
    EvaluationContext* const profiled = context.profile ? &context : nullptr;
    try {
      for (SignalBase* output : plan_) output->refresh(t, profiled);
    } catch (...) {
      planStructure_ = kNoPlan;
    }
    context.replaying = false;
    evaluateNow(context, t);
    return;
  }
  const std::uint64_t structure = context.structure;
  context.recorded.clear();
  context.recording = true;
  struct StopRecording {
    EvaluationContext& context;
    ~StopRecording() { context.recording = false; }
  } stop{context};
  evaluateNow(context, t);
  // The root finished last; a computation that changed the structure leaves no plan.
  plan_.assign(context.recorded.begin(), context.recorded.end() - 1);
  planStructure_ = structure == context.structure ? structure : kNoPlan;
}

void SignalBase::enterProfiled(TickProfile& profile) const { profile.enter(*owner_); }

void SignalBase::leaveProfiled(TickProfile& profile) { profile.leave(); }

void SignalBase::throwEvaluationError(const EvaluationContext& context) const {
  const SignalBase* const* chain = context.signals.data();
  const int depth = context.depth;
  if (evaluating_) {
    std::string cycle;
    int from = depth - 1;
    while (from > 0 && chain[from] != this) --from;
    for (int i = from; i < depth; ++i) cycle += chain[i]->path() + " -> ";
    cycle += path();
    throw GraphError("dependency cycle: " + cycle);
  }
  throw GraphError("evaluating " + path() + ": more than " + std::to_string(EvaluationContext::kMaxDepth) +
                   " signals deep; the chain starts at " + chain[0]->path());
}

void SignalBase::throwNoValue() const {
  std::string message = path() + " has no value: ";
  if (isInput()) {
    message += lostSource_.empty() ? "it is not plugged and was never set" : lostSource_;
  } else {
    message += "it is computed by nobody and nothing was published to it yet";
  }
  throw GraphError(message);
}

}  // namespace sot::graph
