#include <sot/coshell/coshell_entity.hh>
#include <sot/coshell/coshell_server.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include "command_servant.hh"

#include <atomic>
#include <iostream>

namespace sot::coshell {

struct CoshellServer::Impl {
  graph::Engine& engine;
  script::Interpreter& interpreter;
  CoshellServerOptions options;
  CORBA::ORB_var orb;
  PortableServer::POA_var poa;
  CosNaming::NamingContext_var naming;
  CORBA::Object_var reference;
  bool running = false;

  void destroyPoa() {
    if (CORBA::is_nil(poa)) return;
    // Waits for the calls in progress; the POA then releases the servant.
    poa->destroy(true, true);
    poa = PortableServer::POA::_nil();
  }
};

CoshellServer::CoshellServer(graph::Engine& engine, script::Interpreter& interpreter, CoshellServerOptions options)
    : impl_(new Impl{engine, interpreter, std::move(options), {}, {}, {}, {}, false}) {}

CoshellServer::~CoshellServer() {
  try {
    stop();
  } catch (const std::exception& error) {
    std::cerr << "coshell: stopping: " << error.what() << std::endl;
  }
}

bool CoshellServer::running() const { return impl_->running; }

void CoshellServer::start() {
  Impl& d = *impl_;
  if (d.running) return;
  const std::string entityName = d.options.entityName;
  std::future<std::string> entityAdded = d.engine.post([&d, entityName] {
    if (!d.engine.pool().find(entityName)) d.engine.pool().add(std::make_unique<CoshellEntity>(entityName), "Coshell");
    d.engine.pool().pin(entityName, "the coshell server");
    return std::string();
  });
  if (d.options.wake) d.options.wake();
  entityAdded.get();

  static std::atomic<int> serverCount{0};
  d.orb = initOrb(d.options.orbArguments);
  try {
    CORBA::Object_var rootObject = d.orb->resolve_initial_references("RootPOA");
    PortableServer::POA_var root = PortableServer::POA::_narrow(rootObject);
    PortableServer::POAManager_var manager = root->the_POAManager();
    CORBA::PolicyList noPolicies;
    const std::string poaName = "sot-coshell-" + std::to_string(serverCount++);
    d.poa = root->create_POA(poaName.c_str(), manager, noPolicies);
    auto* servant = new CommandServant(d.engine, d.interpreter, d.options.wake, entityName);
    PortableServer::ObjectId_var id = d.poa->activate_object(servant);
    servant->_remove_ref();  // the POA holds it from now on
    d.reference = d.poa->id_to_reference(id);
    manager->activate();
  } catch (const CORBA::Exception& error) {
    d.destroyPoa();
    throw CorbaError("cannot activate the coshell servant: " + describe(error));
  }
  if (!d.options.namePath.empty()) {
    try {
      d.naming = namingRoot(d.orb, d.options.namingService);
      bindName(d.naming, d.options.namePath, d.reference);
    } catch (...) {
      d.destroyPoa();
      throw;
    }
  }
  d.running = true;
}

void CoshellServer::stop() {
  Impl& d = *impl_;
  if (!d.running) return;
  d.running = false;
  if (!CORBA::is_nil(d.naming)) {
    try {
      unbindNameOf(d.naming, d.options.namePath, d.reference);
    } catch (const CorbaError& error) {
      std::cerr << "coshell: " << error.what() << std::endl;
    }
  }
  d.destroyPoa();
  d.engine.execute([&d] {
    d.engine.pool().unpin(d.options.entityName);
    return std::string();
  });
}

std::string CoshellServer::ior() const {
  if (CORBA::is_nil(impl_->reference)) return {};
  CORBA::String_var text = impl_->orb->object_to_string(impl_->reference);
  return std::string(text.in());
}

}  // namespace sot::coshell
