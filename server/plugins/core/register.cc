// The entity classes of the sot-core plugin, registered when `loadPlugin sot-core` loads it.
#include <sot/core/add.hh>
#include <sot/core/compose.hh>
#include <sot/core/feature_generic.hh>
#include <sot/core/feature_joint_limits.hh>
#include <sot/core/feature_point6d.hh>
#include <sot/core/feature_point6d_relative.hh>
#include <sot/core/feature_posture.hh>
#include <sot/core/feature_visual_point.hh>
#include <sot/core/gain_adaptive.hh>
#include <sot/core/inverse.hh>
#include <sot/core/matrix_constant.hh>
#include <sot/core/multiply_matrix_vector.hh>
#include <sot/core/multiply_of_homogeneous.hh>
#include <sot/core/selec_of_matrix.hh>
#include <sot/core/selec_of_vector.hh>
#include <sot/core/stack_of_tasks.hh>
#include <sot/core/stack_of_vector.hh>
#include <sot/core/substract.hh>
#include <sot/core/task.hh>
#include <sot/core/tracer.hh>
#include <sot/core/vector_constant.hh>

#include <sot/graph/factory.hh>

namespace sot::core {

SOT_ENTITY_CLASS(FeatureGeneric, "FeatureGeneric");
SOT_ENTITY_CLASS(FeaturePoint6d, "FeaturePoint6d");
SOT_ENTITY_CLASS(FeaturePoint6dRelative, "FeaturePoint6dRelative");
SOT_ENTITY_CLASS(FeatureVisualPoint, "FeatureVisualPoint");
SOT_ENTITY_CLASS(FeatureJointLimits, "FeatureJointLimits");
SOT_ENTITY_CLASS(FeaturePosture, "FeaturePosture");
SOT_ENTITY_CLASS(Task, "Task");
SOT_ENTITY_CLASS(GainAdaptive, "GainAdaptive");
SOT_ENTITY_CLASS(StackOfTasks, "SOT");
SOT_ENTITY_CLASS(Add, "Add");
SOT_ENTITY_CLASS(Substract, "Substract");
SOT_ENTITY_CLASS(Multiply_matrix_vector, "Multiply_matrix_vector");
SOT_ENTITY_CLASS(Multiply_of_homogeneous, "Multiply_of_homogeneous");
SOT_ENTITY_CLASS(Selec_of_vector, "Selec_of_vector");
SOT_ENTITY_CLASS(Selec_of_matrix, "Selec_of_matrix");
SOT_ENTITY_CLASS(Inverse, "Inverse");
SOT_ENTITY_CLASS(Compose, "Compose");
SOT_ENTITY_CLASS(Stack_of_vector, "Stack_of_vector");
SOT_ENTITY_CLASS(VectorConstant, "VectorConstant");
SOT_ENTITY_CLASS(MatrixConstant, "MatrixConstant");
SOT_ENTITY_CLASS(Tracer, "Tracer");

}  // namespace sot::core
