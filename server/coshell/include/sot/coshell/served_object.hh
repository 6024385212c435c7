// A servant activated in a POA of its own and bound in the naming service, for the CORBA servers
// beside the coshell (sot-planner, sot-decision):
//
//   ServedObject served(orb, new PlannerServant(parameters), {"sot", "planner"}, args.namingService);
//   ...                 // the name is bound (again, should the naming service restart), calls are served
//   served.stop();      // the name is unbound (if still ours), the calls in progress have returned
#pragma once

#include <sot/coshell/name_keeper.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include <omniORB4/CORBA.h>

#include <iostream>
#include <string>
#include <vector>

namespace sot::coshell {

class ServedObject {
 public:
  // Takes the servant's reference. Throws CorbaError (naming service unreachable, ...) and then
  // leaves nothing activated.
  ServedObject(CORBA::ORB_ptr orb, PortableServer::ServantBase* servant, std::vector<std::string> namePath,
               const std::string& namingService)
      : namePath_(std::move(namePath)), keeper_(orb, namingService) {
    try {
      CORBA::Object_var rootObject = orb->resolve_initial_references("RootPOA");
      PortableServer::POA_var root = PortableServer::POA::_narrow(rootObject);
      PortableServer::POAManager_var manager = root->the_POAManager();
      CORBA::PolicyList noPolicies;
      poa_ = root->create_POA(formatNamePath(namePath_).c_str(), manager, noPolicies);
      PortableServer::ObjectId_var id = poa_->activate_object(servant);
      servant->_remove_ref();  // the POA holds it from now on
      reference_ = poa_->id_to_reference(id);
      manager->activate();
    } catch (const CORBA::Exception& error) {
      destroyPoa();
      throw CorbaError("cannot activate the servant of '" + formatNamePath(namePath_) + "': " + describe(error));
    }
    try {
      naming_ = namingRoot(orb, namingService);
      bindName(naming_, namePath_, reference_);
    } catch (...) {
      destroyPoa();
      throw;
    }
    omniORB::setClientCallTimeout(naming_, 1000);  // unbinding at stop must not hang on a dead naming service
    keeper_.keep(namePath_, reference_);
    keeper_.start();
  }
  ~ServedObject() { stop(); }
  ServedObject(const ServedObject&) = delete;
  ServedObject& operator=(const ServedObject&) = delete;

  void stop() {
    if (CORBA::is_nil(poa_)) return;
    keeper_.stop();
    try {
      unbindNameOf(naming_, namePath_, reference_);
    } catch (const CorbaError& error) {
      std::cerr << error.what() << std::endl;
    }
    destroyPoa();
  }
  CORBA::Object_ptr reference() const { return reference_.in(); }

 private:
  void destroyPoa() {
    if (CORBA::is_nil(poa_)) return;
    poa_->destroy(true, true);  // waits for the calls in progress, then releases the servant
    poa_ = PortableServer::POA::_nil();
  }

  std::vector<std::string> namePath_;
  PortableServer::POA_var poa_;
  CosNaming::NamingContext_var naming_;
  CORBA::Object_var reference_;
  NameKeeper keeper_;
};

}  // namespace sot::coshell
