pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
set(SOT_HRP2_REFERENCE_DIR "/work/shared/reference" CACHE PATH
  "Klampt's hrp2.rob and meshes, to check that sot-rob2urdf reproduces the committed URDF")

sot_test(model_urdf_test SOURCES hrp2_urdf_test.cc LIBS PkgConfig::URDFDOM PkgConfig::TINYXML Eigen3::Eigen)
target_compile_definitions(model_urdf_test PRIVATE SOT_HRP2_REFERENCE_DIR="${SOT_HRP2_REFERENCE_DIR}")
add_dependencies(model_urdf_test sot-rob2urdf)
