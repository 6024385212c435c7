// Any bytes as a script, run after a prelude that builds a small graph of the test entities
// (compiled in). Must hold: only ScriptError escapes, every entity can still print itself, and
// the value of every input reads back from its own text.
#include "interpreter_fuzz.hh"
#include "script_guard.hh"

#include <sot/graph/value_text.hh>
#include <sot/script/interpreter.hh>

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

constexpr std::string_view kPrelude =
    "new AllTypes all\nnew VectorSum sum\nnew VectorSource src\n"
    "set src.value [2](1,2)\nplug src.out sum.a\nset all.ref sum\n";

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "invariant broken: %s\n", what.c_str());
  std::abort();
}

void checkGraph(sot::graph::Engine& engine) {
  for (sot::graph::Entity* entity : engine.pool().entities()) {
    entity->printText();
    for (sot::graph::SignalBase* s : entity->signals()) {
      if (!s->isInput() || s->source() || !s->hasValue()) continue;
      const std::string text = sot::graph::formatValue(s->read(engine.time()));
      const std::string again = sot::graph::formatValue(sot::graph::parseValue(s->type(), text, &engine.pool()));
      if (again != text) broken(s->path() + ": '" + text + "' reads back as '" + again + "'");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (sot::fuzz::reachesOutside(text)) return 0;
  sot::graph::Engine engine;
  sot::script::Interpreter interpreter(engine);
  interpreter.runText(kPrelude, "prelude");
  try {
    interpreter.runText(text, "fuzz");
  } catch (const sot::script::ScriptError&) {
  } catch (const std::exception& e) {
    broken(std::string("not a ScriptError: ") + e.what());
  }
  try {
    checkGraph(engine);
  } catch (const std::exception& e) {
    broken(std::string("the graph cannot be printed or read back: ") + e.what());
  }
  return 0;
}
