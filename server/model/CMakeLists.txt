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
# source tree's models/, then the install prefix's (models/CMakeLists.txt installs them there).
target_compile_definitions(sot_model PRIVATE
  SOT_SOURCE_MODEL_DIR="${PROJECT_SOURCE_DIR}/models"
  SOT_INSTALL_MODEL_DIR="${SOT_INSTALL_MODEL_DIR}")
