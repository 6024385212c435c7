# The entity classes live in the shared library sot_core, so that other plugins (sot-force's
# admittance tasks) can derive from Feature and Task; the module sot-core only registers them.
sot_library(sot_core
  SOURCES
    src/feature/rotation_vector.cc
    src/feature/jacobian_frame.cc
    src/feature/row_selection.cc
    src/feature/feature.cc
    src/feature/feature_generic.cc
    src/feature/feature_point6d.cc
    src/feature/feature_point6d_relative.cc
    src/feature/feature_visual_point.cc
    src/feature/feature_joint_limits.cc
    src/feature/feature_posture.cc
    src/task/task.cc
    src/task/gain_adaptive.cc
    src/task/stack_of_tasks.cc
    src/tools/entity_time.cc
    src/tools/tracer.cc
    src/tools/tracer_ring.cc
    src/tools/tracer_writer.cc
    src/operator/binary_operator.cc
    src/operator/selec_of_vector.cc
    src/operator/selec_of_matrix.cc
    src/operator/inverse.cc
    src/operator/compose.cc
    src/operator/vector_constant.cc
    src/operator/matrix_constant.cc
  PUBLIC_LIBS Sot::sot_graph Sot::sot_solver
  PRIVATE_LIBS Sot::sot_model)

sot_plugin(sot-core SOURCES register.cc LIBS Sot::sot_core)
