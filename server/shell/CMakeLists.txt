find_package(Boost REQUIRED COMPONENTS program_options)
find_path(READLINE_INCLUDE_DIR readline/readline.h REQUIRED)
find_library(READLINE_LIBRARY readline REQUIRED)

add_executable(sot-shell src/sot_shell_main.cc src/interactive_session.cc src/script_runner.cc)
target_include_directories(sot-shell PRIVATE ${READLINE_INCLUDE_DIR})
target_link_libraries(sot-shell PRIVATE Sot::sot_script Boost::program_options ${READLINE_LIBRARY})
sot_target_warnings(sot-shell)
install(TARGETS sot-shell RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
