# Robot data shared by the controller (dyn.load, pg), the simulator and the tools, found at run
# time by name through sot::model::findModel ($SOT_MODEL_PATH, then here, then the install prefix).
set(SOT_INSTALL_MODEL_DIR "${CMAKE_INSTALL_FULL_DATADIR}/sot/models" CACHE INTERNAL "")
install(DIRECTORY hrp2 DESTINATION ${CMAKE_INSTALL_DATADIR}/sot/models)

# The converter from Klampt's .rob and OFF meshes to models/hrp2 (a data tool: the committed
# URDF is its output, and tests/unit/model checks that it still produces it).
add_executable(sot-rob2urdf
  rob2urdf/src/sot_rob2urdf_main.cc
  rob2urdf/src/rob_file.cc
  rob2urdf/src/off_to_stl.cc
  rob2urdf/src/urdf_writer.cc)
target_link_libraries(sot-rob2urdf PRIVATE Eigen3::Eigen)
sot_target_warnings(sot-rob2urdf)
