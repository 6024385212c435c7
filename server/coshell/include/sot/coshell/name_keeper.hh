// Keeps a server's names bound while it serves: when the naming service restarts empty (or a name
// is unbound behind the server's back), a thread of its own binds them again.
//
//   bindName(root, {"sot", "planner"}, reference);
//   NameKeeper keeper(orb, args.namingService);
//   keeper.keep({"sot", "planner"}, reference);
//   keeper.start();   // checks every 0.5 s
//   ...
//   keeper.stop();    // before unbinding, or it would bind the name again
//   unbindNameOf(root, {"sot", "planner"}, reference);
//
// A name found bound to another object was taken by a newer server: it is left to that one and no
// longer kept. Each event is one line on stderr ("PROGRAM: re-registered sot/planner in the naming
// service at ..."); while the naming service is away, one line says so and the keeper keeps quiet.
#pragma once

#include <omniORB4/CORBA.h>

#include <chrono>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

namespace sot::coshell {

class NameKeeper {
 public:
  // `namingService` as OrbArguments has it: "corbaname::HOST:PORT" is where the keeper reaches the
  // naming service; anything else only names it in messages, and the ORB's NameService is used.
  NameKeeper(CORBA::ORB_ptr orb, std::string namingService,
             std::chrono::milliseconds checkPeriod = std::chrono::milliseconds(500));
  // Stops it.
  ~NameKeeper();
  NameKeeper(const NameKeeper&) = delete;
  NameKeeper& operator=(const NameKeeper&) = delete;

  // Before start(): `object`, already bound under `path`, is to stay bound there.
  void keep(std::vector<std::string> path, CORBA::Object_ptr object);
  // Starts checking, every checkPeriod.
  void start();
  // Returns once the thread has ended: at once between two checks, else when the naming service
  // answers the call in progress or that call times out (1 s). Does nothing when not started.
  void stop();

 private:
  struct Kept {
    std::vector<std::string> path;
    CORBA::Object_var object;
    bool leftToAnother = false;
  };
  void run(const std::stop_token& stop);

  CORBA::ORB_var orb_;
  std::string namingService_;
  std::chrono::milliseconds checkPeriod_;
  std::vector<Kept> kept_;  // read and written by the thread only, once started
  std::jthread thread_;
};

}  // namespace sot::coshell
