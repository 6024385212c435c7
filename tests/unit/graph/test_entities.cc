// Entity classes for testing the engine and the script language without the robot plugins.
#include <sot/graph/factory.hh>

namespace sot::test {

// out = value; counts its computations.
class VectorSource final : public Entity {
 public:
  explicit VectorSource(const std::string& name) : Entity(name) {
    out.computeWith([this](Vector& v, Time t) {
         ++computations_;
         v = value(t);
       })
        .dependsOn(value);
    addCommand("computations", {}, "number of computations of out",
               [this](const CommandArgs&) { return std::to_string(computations_) + "\n"; });
  }
  Input<Vector> value{this, "value", "the vector to provide"};
  Output<Vector> out{this, "out", "value, as computed"};

 private:
  int computations_ = 0;
};

// sum = a + b (sizes must agree); counts its computations.
class VectorSum final : public Entity {
 public:
  explicit VectorSum(const std::string& name) : Entity(name) {
    sum.computeWith([this](Vector& s, Time t) {
         ++computations_;
         const Vector& x = a(t);
         const Vector& y = b(t);
         if (x.size() != y.size()) {
           throw GraphError(this->name() + ".sum: a has " + std::to_string(x.size()) + " rows, b has " +
                            std::to_string(y.size()));
         }
         s = x + y;
       })
        .dependsOn(a, b);
    addCommand("computations", {}, "number of computations of sum",
               [this](const CommandArgs&) { return std::to_string(computations_) + "\n"; });
  }
  Input<Vector> a{this, "a", "first term"};
  Input<Vector> b{this, "b", "second term"};
  Output<Vector> sum{this, "sum", "a + b"};

 private:
  int computations_ = 0;
};

// One input and one output (a copy) of every signal type, and commands of every argument kind.
class AllTypes final : public Entity {
 public:
  explicit AllTypes(const std::string& name) : Entity(name) {
    doubleOut.computeWith([this](double& v, Time t) { v = doubleIn(t); }).dependsOn(doubleIn);
    vectorOut.computeWith([this](Vector& v, Time t) { v = vectorIn(t); }).dependsOn(vectorIn);
    matrixOut.computeWith([this](Matrix& v, Time t) { v = matrixIn(t); }).dependsOn(matrixIn);
    addCommand("echo", {{"WORDS", ArgKind::Rest}}, "print the words back", [](const CommandArgs& args) {
      std::string text;
      for (const std::string& w : args.rest(0)) text += (text.empty() ? "" : " ") + w;
      return text + "\n";
    });
    addCommand("scale", {{"FACTOR", ArgKind::Number}, {"TIMES", ArgKind::Integer, true}},
               "multiply doubleIn by FACTOR, TIMES times", [this](const CommandArgs& args) {
                 double v = doubleIn(0);
                 for (long i = 0; i < (args.has(1) ? args.integer(1) : 1); ++i) v *= args.number(0);
                 doubleIn.set(v);
                 return std::string();
               });
    addCommand("point", {{"ENTITY", ArgKind::Entity}}, "make ref point at ENTITY", [this](const CommandArgs& args) {
      ref.set(EntityRef{&args.entity(0)});
      return std::string();
    });
    addCommand("fail", {}, "always fails", [](const CommandArgs&) -> std::string {
      throw GraphError("fail: failing on purpose");
    });
  }
  Input<double> doubleIn{this, "doubleIn", "a double", 0.0};
  Input<int> intIn{this, "intIn", "an int", 0};
  Input<bool> boolIn{this, "boolIn", "a bool", false};
  Input<Vector> vectorIn{this, "vectorIn", "a vector"};
  Input<Matrix> matrixIn{this, "matrixIn", "a matrix"};
  Input<Homogeneous> homogeneousIn{this, "homogeneousIn", "a homogeneous matrix", Homogeneous::Identity()};
  Input<Flags> flagsIn{this, "flagsIn", "selection flags", Flags::all()};
  Input<std::string> stringIn{this, "stringIn", "a string", std::string()};
  Input<EntityRef> ref{this, "ref", "another entity", EntityRef{}};
  Output<double> doubleOut{this, "doubleOut", "doubleIn"};
  Output<Vector> vectorOut{this, "vectorOut", "vectorIn"};
  Output<Matrix> matrixOut{this, "matrixOut", "matrixIn"};
};

SOT_ENTITY_CLASS(VectorSource, "VectorSource");
SOT_ENTITY_CLASS(VectorSum, "VectorSum");
SOT_ENTITY_CLASS(AllTypes, "AllTypes");

}  // namespace sot::test
