// An entity class from outside the project: counts ticks and greets.
#include <sot/graph/factory.hh>

namespace example {

class Greeter final : public sot::graph::Entity {
 public:
  explicit Greeter(const std::string& name) : sot::graph::Entity(name) {
    greeting
        .computeWith([this](std::string& text, sot::graph::Time t) {
          text = "hello " + who(t) + " at tick " + std::to_string(t);
        })
        .dependsOn(who);
    addCommand("shout", {{"WORD", sot::graph::ArgKind::Text}}, "print WORD in capitals",
               [](const sot::graph::CommandArgs& args) {
                 std::string word = args.text(0);
                 for (char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
                 return word + "\n";
               });
  }

 private:
  sot::graph::Input<std::string> who{this, "who", "whom to greet", std::string("world")};
  sot::graph::Output<std::string> greeting{this, "greeting", "the greeting of this tick"};
};

SOT_ENTITY_CLASS(Greeter, "Greeter");

}  // namespace example
