# sot-simulator: HRP-2 in Bullet with an OpenHRP-style controller bridge.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Boost REQUIRED COMPONENTS program_options)

# The controller API, header only: what a controller plugin builds against.
add_library(sot_controller_api INTERFACE)
add_library(Sot::sot_controller_api ALIAS sot_controller_api)
target_include_directories(sot_controller_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_property(GLOBAL APPEND PROPERTY SOT_EXPORTED_TARGETS sot_controller_api)
install(TARGETS sot_controller_api EXPORT SotTargets)

sot_library(sot_simulator
  SOURCES
    src/robot_description.cc
    src/scene.cc
    src/reference_guard.cc
    src/person.cc
    src/simulation.cc
  PUBLIC_LIBS Sot::sot_controller_api Eigen3::Eigen
  PRIVATE_LIBS PkgConfig::BULLET PkgConfig::URDFDOM)
