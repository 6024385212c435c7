# Plugin sot-dynamic: the Dynamic entity (robot model, kinematics and dynamics signals).
sot_plugin(sot-dynamic
  SOURCES
    src/dynamic.cc
    src/operational_point.cc
  LIBS Sot::sot_model Sot::sot_solver)
target_include_directories(sot-dynamic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
