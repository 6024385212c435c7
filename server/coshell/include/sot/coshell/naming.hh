// Names in the CORBA naming service: "sot/coshell" is object `coshell` in context `sot`.
#pragma once

#include <omniORB4/CORBA.h>
#include <omniORB4/Naming.hh>

#include <string>
#include <string_view>
#include <vector>

namespace sot::coshell {

// "sot/coshell" → {"sot", "coshell"}; throws std::invalid_argument on an empty component.
std::vector<std::string> parseNamePath(std::string_view path);
std::string formatNamePath(const std::vector<std::string>& path);

// The root context; `namingService` only serves the message of the CorbaError thrown when it
// cannot be reached.
CosNaming::NamingContext_var namingRoot(CORBA::ORB_ptr orb, const std::string& namingService);

// Binds `object` under `path`, creating the contexts on the way and replacing what was bound.
// Every call goes to `root` (compound names), so that a call timeout set on it bounds them all.
void bindName(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path, CORBA::Object_ptr object);
// Unbinds `path` if it still names `object` (a newer server may have replaced it). Returns whether
// it did.
bool unbindNameOf(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path, CORBA::Object_ptr object);
// Throws CorbaError when nothing is bound there.
CORBA::Object_var resolveName(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path);
// Nil when nothing is bound there; throws CorbaError when the naming service fails.
CORBA::Object_var findName(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path);

}  // namespace sot::coshell
