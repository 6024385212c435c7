#include "script_fixture.hh"

#include <sot/graph/value_text.hh>

#include <fstream>
#include <random>

namespace sot::script::test {

std::string ScriptTest::run(const std::string& text) {
  try {
    return interpreter.runText(text, "test.sot");
  } catch (const ScriptError& e) {
    ADD_FAILURE() << "unexpected error: " << e.what();
    return "";
  }
}

std::string ScriptTest::failure(const std::string& text) {
  try {
    interpreter.runText(text, "test.sot");
  } catch (const ScriptError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ScriptError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error from: " << text;
  return "";
}

std::string ScriptTest::graphState() {
  std::string state;
  for (const std::string& plugin : engine.plugins().loaded()) state += "plugin " + plugin + "\n";
  for (graph::Entity* entity : engine.pool().entities()) {
    state += entity->name() + " (" + entity->className() + ")\n";
    for (graph::SignalBase* s : entity->signals()) {
      state += "  " + s->name() + (s->source() ? " <- " + s->source()->path() : std::string()) + " = ";
      try {
        state += graph::formatValue(s->read(engine.time()));
      } catch (const graph::GraphError& e) {
        state += std::string("(") + e.what() + ")";
      }
      state += "\n";
    }
  }
  return state;
}

TemporaryFolder::TemporaryFolder() {
  std::random_device seed;
  path_ = std::filesystem::temp_directory_path() / ("sot-script-test-" + std::to_string(seed()));
  std::filesystem::create_directories(path_);
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TemporaryFolder::write(const std::string& relative, const std::string& text) const {
  const std::filesystem::path file = path_ / relative;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
  return file.string();
}

}  // namespace sot::script::test
