# Plugin sot-dynamic: the Dynamic entity (robot model, kinematics and dynamics signals).
sot_plugin(sot-dynamic
  SOURCES
    dynamic.cc
    model_path.cc
    operational_point.cc
  LIBS Sot::sot_model)
# Where `dyn.load hrp2` looks after $SOT_MODEL_PATH: the source tree, then the install prefix.
target_compile_definitions(sot-dynamic PRIVATE
  SOT_SOURCE_MODEL_DIR="${PROJECT_SOURCE_DIR}/simulator/models"
  SOT_INSTALL_MODEL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/sot/models")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/simulator/models/hrp2 DESTINATION ${CMAKE_INSTALL_DATADIR}/sot/models)
