#include "corba/corba_context.hh"

#include <iostream>
#include <stdexcept>

namespace sot::simulator::corba {

std::string describe(const CORBA::Exception& error) {
  std::string text = error._name();
  if (const auto* system = CORBA::SystemException::_downcast(&error)) {
    if (const char* minor = system->NP_minorString()) text += std::string(" (") + minor + ")";
  }
  return text;
}

CorbaContext::CorbaContext(const std::string& naming, const std::vector<std::string>& endpoints)
    : namingAddress_(naming) {
  std::vector<std::string> args{"sot-simulator", "-ORBInitRef", "NameService=corbaname::" + naming,
                                "-ORBclientCallTimeOutPeriod", "20000"};
  std::string endpoint;  // for messages
  for (const std::string& e : endpoints) {
    args.insert(args.end(), {"-ORBendPoint", e});
    endpoint += (endpoint.empty() ? "" : ", ") + e;
  }
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  int argc = static_cast<int>(argv.size());
  try {
    orb_ = CORBA::ORB_init(argc, argv.data());
    poa_ = PortableServer::POA::_narrow(CORBA::Object_var(orb_->resolve_initial_references("RootPOA")));
    PortableServer::POAManager_var manager = poa_->the_POAManager();
    manager->activate();
  } catch (const CORBA::Exception& error) {
    throw std::runtime_error("cannot start the ORB on " + endpoint + ": " + describe(error));
  }
  try {
    naming_ = CosNaming::NamingContextExt::_narrow(CORBA::Object_var(orb_->resolve_initial_references("NameService")));
  } catch (const CORBA::Exception& error) {
    orb_->destroy();
    throw std::runtime_error("naming service at " + naming + " unreachable: " + describe(error));
  }
  if (CORBA::is_nil(naming_)) {
    orb_->destroy();
    throw std::runtime_error("no naming service at " + naming);
  }
}

CorbaContext::~CorbaContext() {
  for (const std::string& name : bound_) {
    try {
      naming_->unbind(CosNaming::Name_var(naming_->to_name(name.c_str())));
    } catch (const CORBA::Exception& error) {
      std::cerr << "sot-simulator: could not unregister " << name << ": " << describe(error) << "\n";
    }
  }
  try {
    orb_->shutdown(true);
    orb_->destroy();
  } catch (const CORBA::Exception& error) {
    std::cerr << "sot-simulator: ORB shutdown: " << describe(error) << "\n";
  }
}

void CorbaContext::bind(const std::string& name, CORBA::Object_ptr object) {
  try {
    CosNaming::Name_var path = naming_->to_name(name.c_str());
    CosNaming::NamingContext_var context = CosNaming::NamingContext::_duplicate(naming_.in());
    for (CORBA::ULong i = 0; i + 1 < path->length(); ++i) {
      CosNaming::Name component;
      component.length(1);
      component[0] = path[i];
      try {
        context = context->bind_new_context(component);
      } catch (const CosNaming::NamingContext::AlreadyBound&) {
        context = CosNaming::NamingContext::_narrow(CORBA::Object_var(context->resolve(component)));
      }
    }
    CosNaming::Name leaf;
    leaf.length(1);
    leaf[0] = path[path->length() - 1];
    context->rebind(leaf, object);
  } catch (const CORBA::Exception& error) {
    throw std::runtime_error("cannot register " + name + " in the naming service at " + namingAddress_ + ": " +
                             describe(error));
  }
  bound_.push_back(name);
}

CORBA::Object_ptr CorbaContext::resolve(const std::string& name) const {
  try {
    return naming_->resolve_str(name.c_str());
  } catch (const CosNaming::NamingContext::NotFound&) {
    throw std::runtime_error("no " + name + " in the naming service at " + namingAddress_);
  } catch (const CORBA::Exception& error) {
    throw std::runtime_error("cannot resolve " + name + " in the naming service at " + namingAddress_ + ": " +
                             describe(error));
  }
}

}  // namespace sot::simulator::corba
