pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)

sot_test(model_urdf_test SOURCES hrp2_urdf_test.cc LIBS PkgConfig::URDFDOM PkgConfig::TINYXML Eigen3::Eigen DEPENDS sot-rob2urdf)

sot_test(model_load_urdf_test SOURCES load_urdf_test.cc LIBS Sot::sot_model)
sot_test(model_kinematics_test SOURCES kinematics_test.cc LIBS Sot::sot_model PkgConfig::URDFDOM)
sot_test(model_dynamics_test SOURCES dynamics_test.cc LIBS Sot::sot_model)
# It replaces malloc itself, which AddressSanitizer's own malloc does not allow.
if(NOT SOT_SANITIZE)
  sot_test(model_allocation_test SOURCES allocation_test.cc LIBS Sot::sot_model)
endif()

# KDL is a reference for tests and benchmarks only, never a dependency of sot_model.
add_library(sot_model_kdl_reference STATIC kdl_tree_from_model.cc)
target_include_directories(sot_model_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sot_model_kdl_reference PUBLIC Sot::sot_model PkgConfig::OROCOS_KDL)
sot_target_warnings(sot_model_kdl_reference)
sot_test(model_kdl_test SOURCES kdl_comparison_test.cc LIBS sot_model_kdl_reference)
