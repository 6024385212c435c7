// The interactive prompt: readline with history in ~/.sot_shell_history and tab completion of
// builtins, entities, ENTITY.signal and ENTITY.command.
#pragma once

#include "script_runner.hh"

namespace sot::shell {

// Reads lines until end of input; a failing line is reported and the session goes on.
// Returns true when every line succeeded.
bool runInteractiveSession(script::Interpreter& interpreter, ScriptRunner& runner);

}  // namespace sot::shell
