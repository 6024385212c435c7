// Signals: typed, time-stamped values that entities provide (outputs) and consume (inputs).
//
// An Output has a compute function and the signals it depends on; reading it at time t
// recomputes only when t is newer than its last computation or when something upstream was
// set or re-plugged since. An Input is plugged into one signal of the same type, or holds a
// constant. Declaring a signal is one member line:
//
//   Input<Vector>  errorIN{this, "errorIN", "current value s of the feature"};
//   Output<Vector> error{this, "error", "s - s*"};
//   ...
//   error.computeWith([this](Vector& e, Time t) { e = errorIN(t); }).dependsOn(errorIN);
#pragma once

#include <sot/graph/types.hh>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace sot::graph {

class SignalBase;
class TickProfile;

// The chain of outputs being computed, innermost last: names a cycle when one closes, and bounds
// the depth so that a runaway chain is an error, not a stack overflow. During a profiled tick,
// also the profile that times the computations (set by the engine around the tick). An engine
// has one for its entities (its graph is computed by one thread at a time, under its lock):
// reaching it costs a load, where a thread-local record of a library that may be loaded by
// dlopen costs a call to __tls_get_addr. Entities in no pool share their thread's.
//
// An engine's context also keeps, for each output read from outside any computation (a root:
// what a device or a tracer reads in its tick, a script's get), the outputs its last computation
// computed, in the order they finished: its plan. While the graph's structure stays the same
// (no plug, unplug, dependency, compute function or signal added or removed), the next
// computation of the root first brings its plan up to date in that order, each output one call
// deep since what it reads is fresh already, then computes the root. A chain of 40 then costs
// 40 calls one after the other instead of 80 nested calls, whose returns the processor cannot
// predict past a few tens. The values are those of the lazy pull; an output computed last time
// by a branch not taken now is computed all the same, and an error while replaying drops the
// plan, so that the pull which follows meets the error where it would have.
struct EvaluationContext {
  static constexpr int kMaxDepth = 512;
  int depth = 0;
  TickProfile* profile = nullptr;
  std::array<const SignalBase*, kMaxDepth> signals{};
  bool plans = false;           // an engine's context: roots keep plans
  bool replaying = false;       // a root's plan is being brought up to date
  bool recording = false;       // a root is being computed lazily: the outputs it computes are noted
  std::uint64_t structure = 0;  // counts the changes that can change a plan
  std::vector<SignalBase*> recorded;
};

class SignalBase {
 public:
  enum class Direction { Input, Output };

  SignalBase(Entity* owner, std::string name, SignalType type, Direction direction, std::string help);
  SignalBase(const SignalBase&) = delete;
  SignalBase& operator=(const SignalBase&) = delete;
  // Detaches from every neighbour: inputs plugged here are unplugged and remember why.
  virtual ~SignalBase();

  const std::string& name() const { return name_; }
  Entity& owner() const { return *owner_; }
  std::string path() const;  // "entity.signal"
  SignalType type() const { return type_; }
  bool isInput() const { return direction_ == Direction::Input; }
  const std::string& help() const { return help_; }

  // The signal an input reads from, or nullptr when it holds a constant (or nothing).
  SignalBase* source() const { return source_; }
  // Signals this output is computed from.
  const std::vector<SignalBase*>& dependencies() const { return dependencies_; }
  // Signals that read this one: inputs plugged into it and outputs that depend on it.
  const std::vector<SignalBase*>& dependents() const { return dependents_; }

  // Value at time t, type-erased (for scripts, probes, tracers).
  virtual Value read(Time t) = 0;
  // Sets an input's constant (unplugging it); an error for outputs or a value of another type.
  virtual void assign(const Value& value);
  // Forces evaluation at time t, whatever the cache says.
  virtual void recompute(Time t) = 0;
  // True when reading now would not fail for lack of a value (plugged, set, or computable).
  virtual bool hasValue() const = 0;

  // Plugs this input into `source` (same type, not closing a cycle), or throws and changes nothing.
  void plug(SignalBase& source);
  // Disconnects an input. It keeps, as its constant, the value its source has at the current
  // tick (so `plug dyn.com x.in` then `unplug x.in` freezes the current CoM into x.in); it has
  // no value if the source had none.
  virtual void unplug();

  // The tick of the last computation or publication; min() before any.
  Time lastComputed() const { return lastTime_; }
  // Marks this signal and everything downstream as needing recomputation.
  void invalidate();

 protected:
  void addDependency(SignalBase& upstream);
  void removeDependency(SignalBase& upstream);
  EvaluationContext& context() const { return context_ ? *context_ : threadContext(); }
  // The graph's structure changed: every plan of this signal's context is out of date.
  void structureChanged() const { ++context().structure; }
  // Computes this output (stale) as a root: by its plan when it has a current one, else lazily,
  // recording its plan (evaluateNow does the computation).
  void evaluateRoot(EvaluationContext& context, Time t);
  virtual void evaluateNow(EvaluationContext& context, Time t) = 0;
  // An output: computes if stale (for a plan being replayed); `profiled`: with the bookkeeping
  // that times it, during a profiled tick.
  virtual void refresh(Time t, EvaluationContext* profiled) = 0;
  // Bracket a computation: detects a cycle (naming its signals) and runaway depth, and times it
  // for a profiled tick.
  void beginEvaluation(EvaluationContext& context) {
    if (evaluating_ || context.depth == EvaluationContext::kMaxDepth) [[unlikely]] {
      throwEvaluationError(context);
    }
    evaluating_ = true;
    context.signals[context.depth++] = this;
    if (context.profile) [[unlikely]]
      enterProfiled(*context.profile);
  }
  void endEvaluation(EvaluationContext& context) {
    evaluating_ = false;
    --context.depth;
    if (context.profile) [[unlikely]]
      leaveProfiled(*context.profile);
  }
  static EvaluationContext& threadContext();
  void enterProfiled(TickProfile& profile) const;
  static void leaveProfiled(TickProfile& profile);
  void markComputed(Time t) {
    lastTime_ = t;
    freshUntil_ = t;
  }
  // A published value with no compute function to replace it serves every later read.
  void markFreshForEver() { freshUntil_ = kFreshForEver; }
  // Never published and never computed, or changed upstream since: one comparison tells both.
  bool stale(Time t) const { return t > freshUntil_; }
  static constexpr Time kStale = std::numeric_limits<Time>::min();
  static constexpr Time kFreshForEver = std::numeric_limits<Time>::max();
  [[noreturn]] void throwNoValue() const;
  // The error of beginEvaluation: a cycle through this signal, or the chain too deep.
  [[noreturn]] void throwEvaluationError(const EvaluationContext& context) const;
  // The owner's engine time, or the last computation's when the owner is not in a pool.
  Time currentTime() const;
  // Called by plug/unplug so typed inputs can keep their typed source pointer.
  virtual void sourceChanged() {}
  void detachSource();

 private:
  friend class Entity;
  friend class Pool;
  bool isUpstreamOf(const SignalBase& other) const;
  static void eraseFrom(std::vector<SignalBase*>& list, const SignalBase* s);

  // What a computation touches first, beside the vtable pointer: one cache line.
  // The last tick whose reads the value serves: the tick of its computation, kStale while it has
  // none or something upstream was set or re-plugged since, kFreshForEver for a value published
  // to an output with no compute function (it holds until the next publication).
  Time freshUntil_ = kStale;
  Time lastTime_ = std::numeric_limits<Time>::min();
  // The owner's engine's, or nullptr (the thread's) while the owner is in no pool.
  EvaluationContext* context_ = nullptr;
  bool evaluating_ = false;
  Entity* owner_;
  std::string name_;
  SignalType type_;
  Direction direction_;
  std::string help_;
  SignalBase* source_ = nullptr;
  std::string lostSource_;  // why an input lost its source, for the error of a later read
  std::vector<SignalBase*> dependencies_;
  std::vector<SignalBase*> dependents_;
  std::vector<SignalBase*> plan_;  // for a root: the outputs to bring up to date first
  std::uint64_t planStructure_ = kNoPlan;
  static constexpr std::uint64_t kNoPlan = ~std::uint64_t{0};
};

// The typed read path shared by inputs and outputs: what an input plugged into either calls.
template <class T> class TypedSignal : public SignalBase {
 public:
  TypedSignal(Entity* owner, std::string name, Direction direction, std::string help)
      : SignalBase(owner, std::move(name), signalTypeOf<T>(), direction, std::move(help)) {}
  virtual const T& get(Time t) = 0;
  Value read(Time t) override { return Value(get(t)); }
};

template <class T> class Output final : public TypedSignal<T> {
 public:
  using ComputeFn = std::function<void(T& value, Time t)>;

  Output(Entity* owner, std::string name, std::string help)
      : TypedSignal<T>(owner, std::move(name), SignalBase::Direction::Output, std::move(help)) {}

  Output& computeWith(ComputeFn fn) {
    compute_ = std::move(fn);
    this->structureChanged();
    this->invalidate();
    return *this;
  }
  template <class... Signals> Output& dependsOn(Signals&... upstream) {
    (this->addDependency(upstream), ...);
    return *this;
  }
  // Dependencies that change at run time (a task's features, a stack's tasks).
  void addDependencyOn(SignalBase& upstream) { this->addDependency(upstream); }
  void removeDependencyOn(SignalBase& upstream) { this->removeDependency(upstream); }

  const T& operator()(Time t) {
    if (!this->stale(t)) [[likely]]
      return value_;
    if (compute_) evaluate(t);
    if (!computed_) this->throwNoValue();
    return value_;
  }
  const T& get(Time t) override { return (*this)(t); }

  // For outputs without a compute function (a device's sensors): the value of tick t.
  void publish(const T& value, Time t) {
    value_ = value;
    computed_ = true;
    const bool sameTick = t == this->lastComputed();
    this->markComputed(t);
    if (!compute_) this->markFreshForEver();
    if (sameTick) {
      for (SignalBase* d : this->dependents()) d->invalidate();
    }
  }

  void recompute(Time t) override {
    if (compute_) evaluate(t);
  }
  bool hasValue() const override { return compute_ != nullptr || computed_; }
  // The last computed value, without evaluating.
  const T& cached() const { return value_; }

 private:
  void evaluate(Time t) {
    EvaluationContext& context = this->context();
    if (context.depth == 0 && context.plans && !context.replaying) {
      this->evaluateRoot(context, t);
    } else {
      evaluateNow(context, t);
    }
  }
  void evaluateNow(EvaluationContext& context, Time t) override {
    this->beginEvaluation(context);  // before End: a computation it refuses has nothing to end
    struct End {
      Output* self;
      EvaluationContext& context;
      ~End() { self->endEvaluation(context); }
    } end{this, context};
    computeValue(t);
    if (context.recording) [[unlikely]]
      context.recorded.push_back(this);
  }
  void refresh(Time t, EvaluationContext* profiled) override {
    if (!this->stale(t)) return;
    if (profiled) [[unlikely]] {
      evaluateNow(*profiled, t);
      return;
    }
    // A plan replayed: its order was recorded without a cycle under the same structure, and a
    // computation that throws drops the plan, the root then evaluated again lazily with the chain
    // of signals for the message. So none of evaluateNow's bookkeeping, in the hot path.
    computeValue(t);
  }
  void computeValue(Time t) {
    compute_(value_, t);
    computed_ = true;
    this->markComputed(t);
  }

  bool computed_ = false;
  ComputeFn compute_;
  T value_{};
};

template <class T> class Input final : public TypedSignal<T> {
 public:
  Input(Entity* owner, std::string name, std::string help)
      : TypedSignal<T>(owner, std::move(name), SignalBase::Direction::Input, std::move(help)) {}
  Input(Entity* owner, std::string name, std::string help, T defaultValue)
      : TypedSignal<T>(owner, std::move(name), SignalBase::Direction::Input, std::move(help)),
        value_(std::move(defaultValue)),
        hasConstant_(true) {}

  const T& operator()(Time t) {
    if (sourceOutput_) return (*sourceOutput_)(t);
    if (typedSource_) return typedSource_->get(t);
    if (!hasConstant_) this->throwNoValue();
    return value_;
  }
  const T& get(Time t) override { return (*this)(t); }

  // Holds `value` from now on (unplugging the input if it was plugged).
  void set(const T& value) {
    this->detachSource();
    value_ = value;
    hasConstant_ = true;
    this->invalidate();
  }
  void assign(const Value& value) override;
  bool isPlugged() const { return typedSource_ != nullptr; }
  void unplug() override {
    if (typedSource_ && typedSource_->hasValue()) {
      try {
        value_ = typedSource_->get(this->currentTime());
        hasConstant_ = true;
      } catch (const GraphError&) {
        hasConstant_ = false;
      }
    } else if (typedSource_) {
      hasConstant_ = false;
    }
    SignalBase::unplug();
  }
  void recompute(Time t) override {
    if (typedSource_) typedSource_->recompute(t);
  }
  bool hasValue() const override { return typedSource_ ? typedSource_->hasValue() : hasConstant_; }

 private:
  // An input computes nothing: it is never a root nor in a plan.
  void evaluateNow(EvaluationContext&, Time) override {}
  void refresh(Time, EvaluationContext*) override {}
  void sourceChanged() override {
    typedSource_ = static_cast<TypedSignal<T>*>(this->source());
    sourceOutput_ = typedSource_ && !typedSource_->isInput() ? static_cast<Output<T>*>(typedSource_) : nullptr;
  }

  TypedSignal<T>* typedSource_ = nullptr;
  Output<T>* sourceOutput_ = nullptr;  // typedSource_ when it is an output: read without a virtual call
  T value_{};
  bool hasConstant_ = false;
};

// Throws the error of assigning a value of the wrong type to `target`.
[[noreturn]] void throwTypeMismatch(const SignalBase& target, const Value& value);

template <class T> void Input<T>::assign(const Value& value) {
  const T* typed = std::get_if<T>(&value);
  if (!typed) throwTypeMismatch(*this, value);
  set(*typed);
}

}  // namespace sot::graph
