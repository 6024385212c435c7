// An engine with the test plugin loaded and an interpreter on it, plus what the tests compare.
#pragma once

#include <sot/graph/engine.hh>
#include <sot/script/interpreter.hh>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace sot::script::test {

class ScriptTest : public ::testing::Test {
 protected:
  // Runs text that must succeed and returns its output.
  std::string run(const std::string& text);
  // Runs text that must fail and returns what() of the error.
  std::string failure(const std::string& text);

  // Everything a failing line must leave as it was: the entities, every signal's source and
  // value (or why it has none), and the loaded plugins.
  std::string graphState();

  template <class T> T valueOf(const std::string& path) {
    return std::get<T>(engine.pool().signal(path).read(engine.time()));
  }

  template <class T> graph::Input<T>& input(const std::string& path) {
    graph::SignalBase& s = engine.pool().signal(path);
    if (!s.isInput() || s.type() != graph::signalTypeOf<T>())
      throw graph::GraphError(path + " is not an input of that type");
    return static_cast<graph::Input<T>&>(s);
  }

  graph::Engine engine;
  Interpreter interpreter{engine};
};

// A fresh folder under the system's temporary folder, removed at the end of the test.
class TemporaryFolder {
 public:
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/relative (creating folders) and returns the full path.
  std::string write(const std::string& relative, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace sot::script::test
