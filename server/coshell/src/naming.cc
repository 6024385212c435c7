#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include <stdexcept>

namespace sot::coshell {
namespace {

CosNaming::Name toName(const std::vector<std::string>& path, std::size_t count) {
  CosNaming::Name name;
  name.length(static_cast<CORBA::ULong>(count));
  for (std::size_t i = 0; i < count; ++i) {
    name[static_cast<CORBA::ULong>(i)].id = CORBA::string_dup(path[i].c_str());
    name[static_cast<CORBA::ULong>(i)].kind = CORBA::string_dup("");
  }
  return name;
}

}  // namespace

std::vector<std::string> parseNamePath(std::string_view path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = path.find('/', start);
    const std::string_view part = path.substr(start, slash == std::string_view::npos ? path.npos : slash - start);
    if (part.empty())
      throw std::invalid_argument("a name path is CONTEXT/.../OBJECT with no empty part, got '" + std::string(path) +
                                  "'");
    parts.emplace_back(part);
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return parts;
}

std::string formatNamePath(const std::vector<std::string>& path) {
  std::string text;
  for (const std::string& p : path) text += (text.empty() ? "" : "/") + p;
  return text;
}

CosNaming::NamingContext_var namingRoot(CORBA::ORB_ptr orb, const std::string& namingService) {
  try {
    CORBA::Object_var object = orb->resolve_initial_references("NameService");
    CosNaming::NamingContext_var root = CosNaming::NamingContext::_narrow(object);
    if (CORBA::is_nil(root)) throw CorbaError("the naming service at " + namingService + " is not a naming context");
    return root;
  } catch (const CORBA::Exception& e) {
    throw CorbaError("the naming service at " + namingService + " does not answer: " + describe(e));
  }
}

void bindName(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path, CORBA::Object_ptr object) {
  if (path.empty()) throw std::invalid_argument("bindName: empty name path");
  try {
    for (std::size_t depth = 1; depth < path.size(); ++depth) {
      try {
        CosNaming::NamingContext_var created = root->bind_new_context(toName(path, depth));
      } catch (const CosNaming::NamingContext::AlreadyBound&) {
        // A context already, or the next call says it is not one.
      }
    }
    root->rebind(toName(path, path.size()), object);
  } catch (const CosNaming::NamingContext::NotFound& notFound) {
    if (notFound.why == CosNaming::NamingContext::not_context && notFound.rest_of_name.length() > 0) {
      throw CorbaError("'" + std::string(notFound.rest_of_name[0].id.in()) +
                       "' is bound in the naming service but is not a context");
    }
    throw CorbaError("cannot bind '" + formatNamePath(path) + "' in the naming service: " + describe(notFound));
  } catch (const CORBA::Exception& e) {
    throw CorbaError("cannot bind '" + formatNamePath(path) + "' in the naming service: " + describe(e));
  }
}

bool unbindNameOf(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path, CORBA::Object_ptr object) {
  const CosNaming::Name name = toName(path, path.size());
  try {
    CORBA::Object_var bound = root->resolve(name);
    if (!bound->_is_equivalent(object)) return false;
    root->unbind(name);
    return true;
  } catch (const CosNaming::NamingContext::NotFound&) {
    return false;
  } catch (const CORBA::Exception& e) {
    throw CorbaError("cannot unbind '" + formatNamePath(path) + "' from the naming service: " + describe(e));
  }
}

CORBA::Object_var resolveName(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path) {
  try {
    return root->resolve(toName(path, path.size()));
  } catch (const CosNaming::NamingContext::NotFound&) {
    throw CorbaError("nothing is bound as '" + formatNamePath(path) + "' in the naming service");
  } catch (const CORBA::Exception& e) {
    throw CorbaError("cannot resolve '" + formatNamePath(path) + "' in the naming service: " + describe(e));
  }
}

CORBA::Object_var findName(CosNaming::NamingContext_ptr root, const std::vector<std::string>& path) {
  try {
    return root->resolve(toName(path, path.size()));
  } catch (const CosNaming::NamingContext::NotFound&) {
    return CORBA::Object::_nil();
  } catch (const CORBA::Exception& e) {
    throw CorbaError("cannot resolve '" + formatNamePath(path) + "' in the naming service: " + describe(e));
  }
}

}  // namespace sot::coshell
