pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

sot_library(sot_model
  SOURCES
    model.cc
    data.cc
    free_flyer.cc
    load_urdf.cc
    forward_kinematics.cc
    frame_jacobian.cc
    center_of_mass.cc
    newton_euler.cc
    joint_space_inertia.cc
    inverse_dynamics.cc
    zmp.cc
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS PkgConfig::URDFDOM PkgConfig::TINYXML)

# The converter from Klampt's .rob to the URDF under simulator/models/hrp2 (data tool, not
# part of the library); it lives with the simulator's data but builds with the model.
add_executable(sot-rob2urdf
  ${PROJECT_SOURCE_DIR}/simulator/tools/rob2urdf.cc
  ${PROJECT_SOURCE_DIR}/simulator/tools/rob_file.cc
  ${PROJECT_SOURCE_DIR}/simulator/tools/off_to_stl.cc
  ${PROJECT_SOURCE_DIR}/simulator/tools/urdf_writer.cc)
target_link_libraries(sot-rob2urdf PRIVATE Eigen3::Eigen)
sot_target_warnings(sot-rob2urdf)
