// An entity class from outside the project: counts ticks and greets.
#include <sot/graph/factory.hh>

namespace example {

class Greeter final : public sot::Entity {
 public:
  explicit Greeter(const std::string& name) : sot::Entity(name) {
    greeting.computeWith([this](std::string& text, sot::Time t) {
      text = "hello " + who(t) + " at tick " + std::to_string(t);
    }).dependsOn(who);
    addCommand("shout", {{"WORD", sot::ArgKind::Text}}, "print WORD in capitals", [](const sot::CommandArgs& args) {
      std::string word = args.text(0);
      for (char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      return word + "\n";
    });
  }

 private:
  sot::Input<std::string> who{this, "who", "whom to greet", std::string("world")};
  sot::Output<std::string> greeting{this, "greeting", "the greeting of this tick"};
};

SOT_ENTITY_CLASS(Greeter, "Greeter");

}  // namespace example
