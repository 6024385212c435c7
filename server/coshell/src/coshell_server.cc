#include <sot/coshell/coshell_entity.hh>
#include <sot/coshell/coshell_server.hh>
#include <sot/coshell/name_keeper.hh>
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
  CORBA::Object_var observerReference;
  std::unique_ptr<NameKeeper> keeper;  // keeps the names bound while the coshell serves
  bool running = false;

  CORBA::Object_var activate(graph::Caller caller) {
    const std::string required = caller == graph::Caller::Operator && !options.operatorSocket.empty()
                                     ? "giop:unix:" + options.operatorSocket
                                     : std::string();
    auto* servant = new CommandServant(engine, interpreter, options.wake, options.entityName, caller, required);
    PortableServer::ObjectId_var id = poa->activate_object(servant);
    servant->_remove_ref();  // the POA holds it from now on
    return poa->id_to_reference(id);
  }

  void destroyPoa() {
    if (CORBA::is_nil(poa)) return;
    // Waits for the calls in progress; the POA then releases the servant.
    poa->destroy(true, true);
    poa = PortableServer::POA::_nil();
  }
};

CoshellServer::CoshellServer(graph::Engine& engine, script::Interpreter& interpreter, CoshellServerOptions options)
    : impl_(new Impl{engine, interpreter, std::move(options), {}, {}, {}, {}, {}, {}, false}) {}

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
    d.reference = d.activate(graph::Caller::Operator);
    if (!d.options.observerNamePath.empty()) d.observerReference = d.activate(graph::Caller::Observer);
    manager->activate();
  } catch (const CORBA::Exception& error) {
    d.destroyPoa();
    throw CorbaError("cannot activate the coshell servant: " + describe(error));
  }
  if (!d.options.namePath.empty()) {
    try {
      d.naming = namingRoot(d.orb, d.options.namingService);
      bindName(d.naming, d.options.namePath, d.reference);
      if (!CORBA::is_nil(d.observerReference)) bindName(d.naming, d.options.observerNamePath, d.observerReference);
    } catch (...) {
      d.destroyPoa();
      throw;
    }
    // Unbinding at stop must not hang on a naming service that went away.
    omniORB::setClientCallTimeout(d.naming, 1000);
    d.keeper = std::make_unique<NameKeeper>(d.orb, d.options.namingService);
    d.keeper->keep(d.options.namePath, d.reference);
    if (!CORBA::is_nil(d.observerReference)) d.keeper->keep(d.options.observerNamePath, d.observerReference);
    d.keeper->start();
  }
  d.running = true;
}

void CoshellServer::stop() {
  Impl& d = *impl_;
  if (!d.running) return;
  d.running = false;
  d.keeper.reset();  // stopped before the names are unbound, or it would bind them again
  if (!CORBA::is_nil(d.naming)) {
    const auto unbind = [&d](const std::vector<std::string>& path, CORBA::Object_ptr reference) {
      if (CORBA::is_nil(reference)) return;
      try {
        unbindNameOf(d.naming, path, reference);
      } catch (const CorbaError& error) {
        std::cerr << "coshell: " << error.what() << std::endl;
      }
    };
    unbind(d.options.namePath, d.reference);
    unbind(d.options.observerNamePath, d.observerReference);
  }
  d.destroyPoa();
  d.engine.execute([&d] {
    d.engine.pool().unpin(d.options.entityName);
    return std::string();
  });
}

namespace {

std::string referenceText(CORBA::ORB_ptr orb, CORBA::Object_ptr reference) {
  if (CORBA::is_nil(reference)) return {};
  CORBA::String_var text = orb->object_to_string(reference);
  return std::string(text.in());
}

}  // namespace

std::string CoshellServer::ior() const { return referenceText(impl_->orb, impl_->reference); }
std::string CoshellServer::observerIor() const { return referenceText(impl_->orb, impl_->observerReference); }

}  // namespace sot::coshell
