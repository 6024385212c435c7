pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

sot_library(sot_model
  SOURCES
    src/model.cc
    src/data.cc
    src/free_flyer.cc
    src/load_urdf.cc
    src/forward_kinematics.cc
    src/frame_jacobian.cc
    src/center_of_mass.cc
    src/newton_euler.cc
    src/joint_space_inertia.cc
    src/inverse_dynamics.cc
    src/zmp.cc
    src/model_path.cc
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS PkgConfig::URDFDOM PkgConfig::TINYXML)
# Where a model named at run time (`dyn.load hrp2`) is looked for after $SOT_MODEL_PATH: the
# source tree, then the install prefix.
target_compile_definitions(sot_model PRIVATE
  SOT_SOURCE_MODEL_DIR="${PROJECT_SOURCE_DIR}/simulator/models"
  SOT_INSTALL_MODEL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/sot/models")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/simulator/models/hrp2 DESTINATION ${CMAKE_INSTALL_DATADIR}/sot/models)

# The converter from Klampt's .rob to the URDF under simulator/models/hrp2 (data tool, not
# part of the library); it lives with the simulator's data but builds with the model.
add_executable(sot-rob2urdf
  ${PROJECT_SOURCE_DIR}/simulator/tools/rob2urdf.cc
  ${PROJECT_SOURCE_DIR}/simulator/tools/rob_file.cc
  ${PROJECT_SOURCE_DIR}/simulator/tools/off_to_stl.cc
  ${PROJECT_SOURCE_DIR}/simulator/tools/urdf_writer.cc)
target_link_libraries(sot-rob2urdf PRIVATE Eigen3::Eigen)
sot_target_warnings(sot-rob2urdf)
