#include "joint_space_inverse_inertia.hh"

#include <Eigen/Cholesky>
#include <stdexcept>

#include <sot/model/free_flyer.hh>
#include <sot/model/joint_space_inertia.hh>
#include <sot/model/load_urdf.hh>

namespace sot::simulator {

JointSpaceInverseInertia::JointSpaceInverseInertia(const RobotDescription& robot, const RobotBody& body)
    : model_(model::loadUrdf(robot.path)), data_(model_), q_(Eigen::VectorXd::Zero(model_.nv)) {
  const int joints = model_.nv - 6;
  if (joints != static_cast<int>(robot.joints.size())) {
    throw std::runtime_error(robot.path + ": the model has " + std::to_string(joints) + " joints, the simulation " +
                             std::to_string(robot.joints.size()));
  }
  bulletDof_.resize(joints);
  bulletLink_.resize(joints);
  for (int r = 0; r < joints; ++r) {
    const int j = robot.jointIndex(model_.jointNames[r]);
    if (j < 0) throw std::runtime_error(robot.path + ": no joint " + model_.jointNames[r] + " in the simulation");
    bulletLink_[r] = RobotBody::bulletIndex(robot.joints[j].link);
    bulletDof_[r] = 6 + body.multiBody().getLink(bulletLink_[r]).m_dofOffset;
  }
  baseBlock_.resize(6, 6);
  coupling_.resize(6, joints);
  schur_.resize(joints, joints);
  schurInverse_.resize(joints, joints);
  inverse_ = Eigen::MatrixXd::Zero(body.multiBody().getNumDofs() + 6, body.multiBody().getNumDofs() + 6);
}

// (M⁻¹)_qq = (M_qq - M_qb M_bb⁻¹ M_bq)⁻¹, the inverse of the Schur complement of the base block.
void JointSpaceInverseInertia::update(const RobotBody& body) {
  const Eigen::Isometry3d waist = body.linkPose(0);
  q_.head<3>() = waist.translation();
  q_.segment<3>(3) = model::rotationToRpy(waist.linear());
  const btMultiBody& multiBody = body.multiBody();
  const int joints = model_.nv - 6;
  for (int r = 0; r < joints; ++r) q_[6 + r] = multiBody.getJointPos(bulletLink_[r]);
  const Eigen::MatrixXd& inertia = model::jointSpaceInertia(model_, data_, q_);
  baseBlock_ = inertia.topLeftCorner<6, 6>();
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> base(baseBlock_);
  coupling_ = inertia.topRightCorner(6, joints);
  base.solveInPlace(coupling_);
  schur_.noalias() = inertia.bottomRightCorner(joints, joints);
  schur_.noalias() -= inertia.bottomLeftCorner(joints, 6) * coupling_;
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> complement(schur_);
  schurInverse_.setIdentity();
  complement.solveInPlace(schurInverse_);
  for (int b = 0; b < joints; ++b) {
    for (int a = 0; a < joints; ++a) inverse_(bulletDof_[a], bulletDof_[b]) = schurInverse_(a, b);
  }
}

}  // namespace sot::simulator
