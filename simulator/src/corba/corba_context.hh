#pragma once
// An ORB bound to one endpoint, its root POA (active) and the naming service given as
// HOST:PORT; names bound through it are unbound when it goes away.

#include <omniORB4/CORBA.h>
#include <omniORB4/Naming.hh>

#include <string>
#include <vector>

namespace sot::simulator::corba {

class CorbaContext {
 public:
  // naming: "HOST:PORT" of omniNames; endpoints: e.g. "giop:tcp:127.0.0.1:" (loopback, any port);
  // the references it publishes carry their addresses.
  CorbaContext(const std::string& naming, const std::vector<std::string>& endpoints);
  ~CorbaContext();
  CorbaContext(const CorbaContext&) = delete;
  CorbaContext& operator=(const CorbaContext&) = delete;

  CORBA::ORB_ptr orb() const { return orb_.in(); }
  PortableServer::POA_ptr poa() const { return poa_.in(); }

  // Binds (or rebinds) a stringified name such as "sot/DynamicsSimulator", making contexts.
  void bind(const std::string& name, CORBA::Object_ptr object);
  // Throws std::runtime_error naming what is missing.
  CORBA::Object_ptr resolve(const std::string& name) const;

 private:
  CORBA::ORB_var orb_;
  PortableServer::POA_var poa_;
  CosNaming::NamingContextExt_var naming_;
  std::string namingAddress_;
  std::vector<std::string> bound_;
};

// "TRANSIENT (minor 0x...)" and the like, for error messages.
std::string describe(const CORBA::Exception& error);

}  // namespace sot::simulator::corba
