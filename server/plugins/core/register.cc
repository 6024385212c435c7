// The entity classes of the sot-core plugin, registered when `loadPlugin sot-core` loads it.
#include <sot/core/feature/feature_generic.hh>
#include <sot/core/feature/feature_joint_limits.hh>
#include <sot/core/feature/feature_point6d.hh>
#include <sot/core/feature/feature_point6d_relative.hh>
#include <sot/core/feature/feature_posture.hh>
#include <sot/core/feature/feature_visual_point.hh>
#include <sot/core/operator/binary_operator.hh>
#include <sot/core/operator/compose.hh>
#include <sot/core/operator/inverse.hh>
#include <sot/core/operator/matrix_constant.hh>
#include <sot/core/operator/selec_of_matrix.hh>
#include <sot/core/operator/selec_of_vector.hh>
#include <sot/core/operator/vector_constant.hh>
#include <sot/core/task/gain_adaptive.hh>
#include <sot/core/task/stack_of_tasks.hh>
#include <sot/core/task/task.hh>
#include <sot/core/tools/entity_time.hh>
#include <sot/core/tools/tracer.hh>

#include <sot/graph/factory.hh>

#include <memory>

namespace sot::core {
namespace {

// SOT_ENTITY_CLASS pastes its type into a variable name, which a template-id cannot be part of.
template <class Operation> std::unique_ptr<graph::Entity> makeBinaryOperator(const std::string& name) {
  return std::make_unique<BinaryOperator<Operation>>(name);
}

}  // namespace

SOT_ENTITY_CLASS(FeatureGeneric, "FeatureGeneric");
SOT_ENTITY_CLASS(FeaturePoint6d, "FeaturePoint6d");
SOT_ENTITY_CLASS(FeaturePoint6dRelative, "FeaturePoint6dRelative");
SOT_ENTITY_CLASS(FeatureVisualPoint, "FeatureVisualPoint");
SOT_ENTITY_CLASS(FeatureJointLimits, "FeatureJointLimits");
SOT_ENTITY_CLASS(FeaturePosture, "FeaturePosture");
SOT_ENTITY_CLASS(Task, "Task");
SOT_ENTITY_CLASS(GainAdaptive, "GainAdaptive");
SOT_ENTITY_CLASS(StackOfTasks, "SOT");
SOT_ENTITY_CLASS(EntityTime, "EntityTime");
static const graph::ClassRegistration registrationVectorSum{"Add", makeBinaryOperator<VectorSum>};
static const graph::ClassRegistration registrationVectorDifference{"Substract", makeBinaryOperator<VectorDifference>};
static const graph::ClassRegistration registrationMatrixVectorProduct{"Multiply_matrix_vector",
                                                                      makeBinaryOperator<MatrixVectorProduct>};
static const graph::ClassRegistration registrationHomogeneousProduct{"Multiply_of_homogeneous",
                                                                     makeBinaryOperator<HomogeneousProduct>};
SOT_ENTITY_CLASS(Selec_of_vector, "Selec_of_vector");
SOT_ENTITY_CLASS(Selec_of_matrix, "Selec_of_matrix");
SOT_ENTITY_CLASS(Inverse, "Inverse");
SOT_ENTITY_CLASS(Compose, "Compose");
static const graph::ClassRegistration registrationVectorStack{"Stack_of_vector", makeBinaryOperator<VectorStack>};
SOT_ENTITY_CLASS(VectorConstant, "VectorConstant");
SOT_ENTITY_CLASS(MatrixConstant, "MatrixConstant");
SOT_ENTITY_CLASS(Tracer, "Tracer");

}  // namespace sot::core
