#include <sot/simulator/corba/controller_server.hh>

#include <csignal>
#include <iostream>

#include "corba/controller_servant.hh"
#include "corba/corba_context.hh"

#include <sot/coshell/name_keeper.hh>
#include <sot/coshell/naming.hh>

namespace sot::simulator::corba {

int serveController(const ControllerServerOptions& options, const ControllerMaker& make) {
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);
  try {
    ControllerServant servant(options.options, make);
    CorbaContext context(options.naming, options.endpoints);
    PortableServer::ObjectId_var id = context.poa()->activate_object(&servant);
    coshell::NameKeeper keeper(context.orb(), "corbaname::" + options.naming);  // stopped before the context unbinds
    {
      OpenHRP::Controller_var reference = servant._this();
      context.bind(options.name, reference.in());
      keeper.keep(coshell::parseNamePath(options.name), reference.in());
    }
    keeper.start();
    std::cerr << "controller registered as " << options.name << " in the naming service at " << options.naming << "\n";
    int received = 0;
    sigwait(&stopSignals, &received);
    keeper.stop();
    context.poa()->deactivate_object(id.in());
    return 0;
  } catch (const CORBA::Exception& error) {
    std::cerr << "controller server: " << describe(error) << "\n";
  } catch (const std::exception& error) {
    std::cerr << "controller server: " << error.what() << "\n";
  }
  return 1;
}

}  // namespace sot::simulator::corba
