# sot_client: the C++ client of the coshell; coshell: the command-line client.
find_package(Boost REQUIRED COMPONENTS program_options)
find_library(SOT_READLINE_LIBRARY readline REQUIRED)

sot_library(sot_client
  SOURCES src/coshell_client.cc src/completer.cc
  PRIVATE_LIBS Sot::sot_orb)

add_executable(coshell src/coshell_main.cc)
target_link_libraries(coshell PRIVATE sot_client Sot::sot_orb Boost::program_options ${SOT_READLINE_LIBRARY})
sot_target_warnings(coshell)
install(TARGETS coshell RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
