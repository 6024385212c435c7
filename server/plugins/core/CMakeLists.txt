# The entity classes live in the shared library sot_core, so that other plugins (sot-force's
# admittance tasks) can derive from Feature and Task; the module sot-core only registers them.
sot_library(sot_core
  SOURCES
    src/rotation_vector.cc
    src/jacobian_frame.cc
    src/row_selection.cc
    src/feature.cc
    src/feature_generic.cc
    src/feature_point6d.cc
    src/feature_point6d_relative.cc
    src/feature_visual_point.cc
    src/feature_joint_limits.cc
    src/feature_posture.cc
    src/task.cc
    src/gain_adaptive.cc
    src/stack_of_tasks.cc
    src/tracer.cc
    src/tracer_ring.cc
    src/tracer_writer.cc
    src/operator_checks.cc
    src/add.cc
    src/substract.cc
    src/multiply_matrix_vector.cc
    src/multiply_of_homogeneous.cc
    src/selec_of_vector.cc
    src/selec_of_matrix.cc
    src/inverse.cc
    src/compose.cc
    src/stack_of_vector.cc
    src/vector_constant.cc
    src/matrix_constant.cc
  PUBLIC_LIBS Sot::sot_graph Sot::sot_solver)

sot_plugin(sot-core SOURCES register.cc LIBS Sot::sot_core)
