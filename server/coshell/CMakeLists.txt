# sot_orb: the ORB arguments, naming service (and NameKeeper, which keeps names bound there) and
# shutdown helpers any CORBA process of the project uses, with the SOT_Server_Command stubs
# (linked in whole, so that a process holds one copy of them). sot_coshell: the servant over an
# engine, its entity and a robot-less tick loop.
pkg_check_modules(SOT_OMNIORB REQUIRED IMPORTED_TARGET omniORB4 omnithread4 omniCOS4)

sot_library(sot_orb
  SOURCES src/orb_arguments.cc src/orb.cc src/naming.cc src/name_keeper.cc src/shutdown_signals.cc
  PUBLIC_LIBS PkgConfig::SOT_OMNIORB Threads::Threads
  PRIVATE_LIBS "$<LINK_LIBRARY:WHOLE_ARCHIVE,idl_SOT_Server_Command>")
target_include_directories(sot_orb SYSTEM PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/idl/generated>)
add_dependencies(sot_orb idl_SOT_Server_Command)

sot_library(sot_coshell
  SOURCES src/coshell_entity.cc src/tick_loop.cc src/command_servant.cc src/coshell_server.cc
  PUBLIC_LIBS Sot::sot_orb Sot::sot_graph Sot::sot_script)
