#include <sot/graph/engine.hh>

#include <gtest/gtest.h>

#include <cstdlib>

namespace sot {
namespace {

TEST(ExamplePluginTest, ThirdPartyPluginLoadsAndItsEntitiesWork) {
  const char* path = std::getenv("SOT_EXAMPLE_PLUGIN");
  ASSERT_NE(path, nullptr);
  graph::Engine engine;
  EXPECT_EQ(engine.plugins().load(path), std::vector<std::string>{"Greeter"});
  graph::Entity& greeter = engine.pool().create("Greeter", "g");
  EXPECT_EQ(std::get<std::string>(greeter.signal("greeting").read(7)), "hello world at tick 7");
  greeter.signal("who").assign(graph::Value(std::string("HRP-2")));
  EXPECT_EQ(std::get<std::string>(greeter.signal("greeting").read(7)), "hello HRP-2 at tick 7");
  const std::vector<std::string> word{"walk"};
  EXPECT_EQ(greeter.runCommand("shout", word), "WALK\n");
}

}  // namespace
}  // namespace sot
