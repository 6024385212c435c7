// Entity classes for testing the engine and the script language without the robot plugins.
#include <sot/graph/factory.hh>

#include <chrono>
#include <thread>

namespace sot::test {

// out = value; counts its computations. Declares a category of its own, as a plugin would.
class VectorSource final : public graph::Entity {
 public:
  Category category() const override { return {"source", "orange"}; }
  explicit VectorSource(const std::string& name) : graph::Entity(name) {
    out.computeWith([this](graph::Vector& v, graph::Time t) {
         ++computations_;
         v = value(t);
       })
        .dependsOn(value);
    addCommand("computations", {}, "number of computations of out",
               [this](const graph::CommandArgs&) { return std::to_string(computations_) + "\n"; });
  }
  graph::Input<graph::Vector> value{this, "value", "the vector to provide"};
  graph::Output<graph::Vector> out{this, "out", "value, as computed"};

 private:
  int computations_ = 0;
};

// sum = a + b (sizes must agree); counts its computations.
class VectorSum final : public graph::Entity {
 public:
  explicit VectorSum(const std::string& name) : graph::Entity(name) {
    sum.computeWith([this](graph::Vector& s, graph::Time t) {
         ++computations_;
         const graph::Vector& x = a(t);
         const graph::Vector& y = b(t);
         if (x.size() != y.size()) {
           throw graph::GraphError(this->name() + ".sum: a has " + std::to_string(x.size()) + " rows, b has " +
                                   std::to_string(y.size()));
         }
         s = x + y;
       })
        .dependsOn(a, b);
    addCommand("computations", {}, "number of computations of sum",
               [this](const graph::CommandArgs&) { return std::to_string(computations_) + "\n"; });
  }
  graph::Input<graph::Vector> a{this, "a", "first term"};
  graph::Input<graph::Vector> b{this, "b", "second term"};
  graph::Output<graph::Vector> sum{this, "sum", "a + b"};

 private:
  int computations_ = 0;
};

// One input and one output (a copy) of every signal type, and commands of every argument kind.
class AllTypes final : public graph::Entity {
 public:
  explicit AllTypes(const std::string& name) : graph::Entity(name) {
    doubleOut.computeWith([this](double& v, graph::Time t) { v = doubleIn(t); }).dependsOn(doubleIn);
    vectorOut.computeWith([this](graph::Vector& v, graph::Time t) { v = vectorIn(t); }).dependsOn(vectorIn);
    matrixOut.computeWith([this](graph::Matrix& v, graph::Time t) { v = matrixIn(t); }).dependsOn(matrixIn);
    addCommand("echo", {{"WORDS", graph::ArgKind::Rest}}, "print the words back", [](const graph::CommandArgs& args) {
      std::string text;
      for (const std::string& w : args.rest(0)) text += (text.empty() ? "" : " ") + w;
      return text + "\n";
    });
    addCommand("scale", {{"FACTOR", graph::ArgKind::Number}, {"TIMES", graph::ArgKind::Integer, true}},
               "multiply doubleIn by FACTOR, TIMES times", [this](const graph::CommandArgs& args) {
                 double v = doubleIn(0);
                 for (long i = 0; i < (args.has(1) ? args.integer(1) : 1); ++i) v *= args.number(0);
                 doubleIn.set(v);
                 return std::string();
               });
    addCommand("point", {{"ENTITY", graph::ArgKind::Entity}}, "make ref point at ENTITY",
               [this](const graph::CommandArgs& args) {
                 ref.set(graph::EntityRef{&args.entity(0)});
                 return std::string();
               });
    addCommand("pause", {{"MS", graph::ArgKind::Number}}, "wait MS milliseconds without computing",
               [](const graph::CommandArgs& args) {
                 std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(args.number(0)));
                 return std::string();
               });
    addCommand("fail", {}, "always fails",
               [](const graph::CommandArgs&) -> std::string { throw graph::GraphError("fail: failing on purpose"); });
  }
  graph::Input<double> doubleIn{this, "doubleIn", "a double", 0.0};
  graph::Input<int> intIn{this, "intIn", "an int", 0};
  graph::Input<bool> boolIn{this, "boolIn", "a bool", false};
  graph::Input<graph::Vector> vectorIn{this, "vectorIn", "a vector"};
  graph::Input<graph::Matrix> matrixIn{this, "matrixIn", "a matrix"};
  graph::Input<graph::Homogeneous> homogeneousIn{this, "homogeneousIn", "a homogeneous matrix",
                                                 graph::Homogeneous::Identity()};
  graph::Input<graph::Flags> flagsIn{this, "flagsIn", "selection flags", graph::Flags::all()};
  graph::Input<std::string> stringIn{this, "stringIn", "a string", std::string()};
  graph::Input<graph::EntityRef> ref{this, "ref", "another entity", graph::EntityRef{}};
  graph::Output<double> doubleOut{this, "doubleOut", "doubleIn"};
  graph::Output<graph::Vector> vectorOut{this, "vectorOut", "vectorIn"};
  graph::Output<graph::Matrix> matrixOut{this, "matrixOut", "matrixIn"};
};

SOT_ENTITY_CLASS(VectorSource, "VectorSource");
SOT_ENTITY_CLASS(VectorSum, "VectorSum");
SOT_ENTITY_CLASS(AllTypes, "AllTypes");

}  // namespace sot::test
