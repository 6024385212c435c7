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

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace sot::graph {

class TickProfile;

// This thread's depth of nested computations and, during a profiled tick, the profile that
// times them (set by the engine around the tick).
struct EvaluationCursor {
  int depth = 0;
  TickProfile* profile = nullptr;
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
  // Bracket a computation: detects a cycle (naming its signals) and runaway depth, and times it
  // for a profiled tick. begin returns this thread's cursor, which end updates: one
  // thread-local look-up per computation, not two.
  EvaluationCursor& beginEvaluation();
  void endEvaluation(EvaluationCursor& cursor) {
    evaluating_ = false;
    --cursor.depth;
    if (cursor.profile) [[unlikely]]
      leaveProfiled(*cursor.profile);
  }
  static void leaveProfiled(TickProfile& profile);
  void markComputed(Time t) {
    lastTime_ = t;
    dirty_ = false;
  }
  bool stale(Time t) const { return dirty_ || t > lastTime_; }
  [[noreturn]] void throwNoValue() const;
  // The error of beginEvaluation: a cycle through this signal, or `chain` too deep.
  [[noreturn]] void throwEvaluationError(const SignalBase* const* chain, int depth) const;
  // The owner's engine time, or the last computation's when the owner is not in a pool.
  Time currentTime() const;
  // Called by plug/unplug so typed inputs can keep their typed source pointer.
  virtual void sourceChanged() {}
  void detachSource();

 private:
  friend class Entity;
  bool isUpstreamOf(const SignalBase& other) const;
  static void eraseFrom(std::vector<SignalBase*>& list, const SignalBase* s);

  Entity* owner_;
  std::string name_;
  SignalType type_;
  Direction direction_;
  std::string help_;
  SignalBase* source_ = nullptr;
  std::string lostSource_;  // why an input lost its source, for the error of a later read
  std::vector<SignalBase*> dependencies_;
  std::vector<SignalBase*> dependents_;
  Time lastTime_ = std::numeric_limits<Time>::min();
  bool dirty_ = true;
  bool evaluating_ = false;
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
    if (compute_ && (this->stale(t) || !computed_)) evaluate(t);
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
    struct End {
      Output* self;
      EvaluationCursor& cursor;
      ~End() { self->endEvaluation(cursor); }
    } end{this, this->beginEvaluation()};
    compute_(value_, t);
    computed_ = true;
    this->markComputed(t);
  }

  ComputeFn compute_;
  T value_{};
  bool computed_ = false;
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
  void sourceChanged() override { typedSource_ = static_cast<TypedSignal<T>*>(this->source()); }

  TypedSignal<T>* typedSource_ = nullptr;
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
