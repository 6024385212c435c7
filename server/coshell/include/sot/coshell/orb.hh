// The process's ORB and CORBA failures as readable errors.
#pragma once

#include <omniORB4/CORBA.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace sot::coshell {

// A CORBA failure explained: what was attempted, with what, and the exception's name.
class CorbaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ORB_init with the given arguments (see splitOrbArguments). A second call in the same process
// returns the ORB already made.
CORBA::ORB_var initOrb(const std::vector<std::string>& orbArguments);

// "TRANSIENT (TRANSIENT_ConnectFailed)", "CommandFailed", ...
std::string describe(const CORBA::Exception& error);

}  // namespace sot::coshell
