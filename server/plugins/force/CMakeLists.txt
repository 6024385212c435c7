# The admittance tasks of the paper's §IV-C live in the shared library sot_force (deriving from
# sot_core's Task); the module sot-force only registers them.
sot_library(sot_force
  SOURCES
    src/admittance.cc
    src/pull_to_velocity.cc
    src/task_force.cc
  PUBLIC_LIBS Sot::sot_core Sot::sot_solver)

sot_plugin(sot-force SOURCES register.cc LIBS Sot::sot_force)
