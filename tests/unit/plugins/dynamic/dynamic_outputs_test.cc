// The outputs of Dynamic against the model library called directly, against finite differences
// of the entity's own outputs, and against the equations (g = ∂V/∂q, static ZMP = CoM projection).
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/inverse_dynamics.hh>
#include <sot/model/joint_space_inertia.hh>
#include <sot/model/zmp.hh>

#include <Eigen/Cholesky>

#include "dynamic_fixture.hh"

namespace sot::dynamic::test {
namespace {

class DynamicOutputsTest : public DynamicTest {
 protected:
  // Central differences of `f` over each state coordinate at q, read through the entity.
  template <class F> graph::Matrix differentiate(const graph::Vector& q, int rows, F f) {
    const double h = 1e-6;
    graph::Matrix J(rows, 36);
    for (int k = 0; k < 36; ++k) {
      graph::Vector plus = q, minus = q;
      plus[k] += h;
      minus[k] -= h;
      input("position").set(plus);
      const graph::Vector fPlus = f();
      input("position").set(minus);
      const graph::Vector fMinus = f();
      J.col(k) = (fPlus - fMinus) / (2 * h);
    }
    input("position").set(q);
    return J;
  }

  // Local-frame velocity of an op point from finite differences of its placement signal:
  // v = Rᵀ·dp/dq, [ω]× = Rᵀ·dR/dq.
  graph::Matrix localJacobianByDifferences(const std::string& point, const graph::Vector& q) {
    input("position").set(q);
    const graph::Homogeneous T = output<graph::Homogeneous>(point)(0);
    const Eigen::Matrix3d Rt = T.topLeftCorner<3, 3>().transpose();
    graph::Matrix J(6, 36);
    const graph::Matrix placements = differentiate(q, 12, [&] {
      const graph::Homogeneous M = output<graph::Homogeneous>(point)(0);
      graph::Vector flat(12);
      flat << M.topRightCorner<3, 1>(),
          Eigen::Map<const Eigen::Matrix<double, 9, 1>>(Eigen::Matrix3d(M.topLeftCorner<3, 3>()).data());
      return flat;
    });
    for (int k = 0; k < 36; ++k) {
      J.col(k).head<3>() = Rt * placements.col(k).head<3>();
      const Eigen::Matrix3d W = Rt * Eigen::Map<const Eigen::Matrix3d>(placements.col(k).tail<9>().data());
      J.col(k).tail<3>() << W(2, 1), W(0, 2), W(1, 0);
    }
    return J;
  }
};

TEST_F(DynamicOutputsTest, KinematicOutputsEqualTheModelLibrary) {
  command("createOpPoint", {"rleg", "6"});
  command("createOpPoint", {"gaze", "GAZE"});
  model::Data data(reference);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const graph::Vector q = randomState(seed);
    input("position").set(q);
    model::forwardKinematics(reference, data, q);
    const Eigen::Vector3d c = model::centerOfMass(reference, data);
    EXPECT_LT((output<graph::Vector>("com")(seed) - c).norm(), 1e-12);
    EXPECT_LT((output<graph::Matrix>("Jcom")(seed) - model::centerOfMassJacobian(reference, data)).norm(), 1e-12);
    for (const auto& [point, frame] : {std::pair{"rleg", "RLEG_LINK5"}, std::pair{"gaze", "GAZE"}}) {
      const int f = reference.frameIndex(frame);
      model::Matrix6X J;
      model::frameJacobian(reference, data, f, model::ReferenceFrame::Local, J);
      const graph::Homogeneous expected = data.framePlacements[static_cast<std::size_t>(f)].matrix();
      EXPECT_LT((output<graph::Homogeneous>(point)(seed) - expected).norm(), 1e-12) << point;
      EXPECT_LT((output<graph::Matrix>(std::string("J") + point)(seed) - J).norm(), 1e-12) << point;
    }
  }
}

TEST_F(DynamicOutputsTest, DynamicOutputsEqualTheModelLibrary) {
  model::Data data(reference);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const graph::Vector q = randomState(seed);
    const graph::Vector v = randomVector(36, seed + 100, 0.5);
    const graph::Vector a = randomVector(36, seed + 200, 0.5);
    input("position").set(q);
    input("velocity").set(v);
    input("acceleration").set(a);
    EXPECT_LT((output<graph::Matrix>("inertia")(seed) - model::jointSpaceInertia(reference, data, q)).norm(), 1e-9);
    EXPECT_LT((output<graph::Vector>("gravity")(seed) - model::gravityTorques(reference, data, q)).norm(), 1e-9);
    EXPECT_LT((output<graph::Vector>("zmp")(seed) - model::zmp(reference, data, q, v, a)).norm(), 1e-12);
  }
}

TEST_F(DynamicOutputsTest, OpPointJacobiansAreLocalFrameDerivativesOfTheirPlacements) {
  command("createOpPoint", {"rleg", "6"});
  command("createOpPoint", {"lleg", "LLEG_JOINT5"});
  command("createOpPoint", {"rwrist", "RARM_FORCE_SENSOR"});
  command("createOpPoint", {"waist", "0"});
  for (const char* point : {"rleg", "lleg", "rwrist", "waist"}) {
    for (unsigned seed = 7; seed <= 8; ++seed) {
      const graph::Vector q = randomState(seed);
      const graph::Matrix byDifferences = localJacobianByDifferences(point, q);
      input("position").set(q);
      const graph::Matrix& J = output<graph::Matrix>(std::string("J") + point)(0);
      ASSERT_EQ(J.rows(), 6);
      ASSERT_EQ(J.cols(), 36);
      EXPECT_LT((J - byDifferences).cwiseAbs().maxCoeff(), 1e-6) << point << " seed " << seed;
    }
  }
}

TEST_F(DynamicOutputsTest, JcomIsTheDerivativeOfCom) {
  const graph::Vector q = randomState(3);
  const graph::Matrix byDifferences = differentiate(q, 3, [&] { return output<graph::Vector>("com")(0); });
  EXPECT_LT((output<graph::Matrix>("Jcom")(0) - byDifferences).cwiseAbs().maxCoeff(), 1e-6);
}

TEST_F(DynamicOutputsTest, GravityTorquesAreTheGradientOfThePotentialEnergy) {
  // V = M·9.81·com_z, so g(q) = ∂V/∂q = M·9.81·(row z of Jcom)ᵀ.
  const graph::Vector q = randomState(4);
  input("position").set(q);
  const graph::Vector expected = reference.totalMass * 9.81 * output<graph::Matrix>("Jcom")(0).row(2).transpose();
  EXPECT_LT((output<graph::Vector>("gravity")(0) - expected).cwiseAbs().maxCoeff(),
            1e-9 * expected.cwiseAbs().maxCoeff());
}

TEST_F(DynamicOutputsTest, InertiaIsSymmetricPositiveDefinite) {
  input("position").set(randomState(5));
  const graph::Matrix& A = output<graph::Matrix>("inertia")(0);
  ASSERT_EQ(A.rows(), 36);
  EXPECT_LT((A - A.transpose()).norm(), 1e-12);
  EXPECT_EQ(Eigen::LLT<graph::Matrix>(A).info(), Eigen::Success);
}

// U from inertiaCholesky: upper triangular, positive diagonal, U Uᵀ = A; and where two joints are
// on different branches of the tree (A's entry is zero), U's entry is zero too: no fill-in. (Within
// the free-flyer's 6×6 block A has zeros that U fills: that is one joint, not two branches.)
TEST_F(DynamicOutputsTest, InertiaCholeskyIsTheUpperFactorOfInertiaAndKeepsTheTreesZeros) {
  input("position").set(randomState(7));
  const graph::Matrix A = output<graph::Matrix>("inertia")(0);
  const graph::Matrix& U = output<graph::Matrix>("inertiaCholesky")(0);
  ASSERT_EQ(U.rows(), 36);
  EXPECT_EQ(U.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm(), 0.0);
  EXPECT_GT(U.diagonal().minCoeff(), 0.0);
  EXPECT_LT((U * U.transpose() - A).norm(), 1e-10 * A.norm());
  int branchZeros = 0;
  for (int i = 6; i < 36; ++i) {
    for (int j = i + 1; j < 36; ++j) {
      if (A(i, j) != 0) continue;
      ++branchZeros;
      EXPECT_EQ(U(i, j), 0.0) << i << ", " << j;
    }
  }
  EXPECT_GT(branchZeros, 300);  // the legs, the arms and the head do not share joints
}

TEST_F(DynamicOutputsTest, StaticZmpIsTheGroundProjectionOfTheCom) {
  // Velocity and acceleration default to zeros after load.
  input("position").set(randomState(6));
  const graph::Vector& c = output<graph::Vector>("com")(0);
  const graph::Vector& p = output<graph::Vector>("zmp")(0);
  ASSERT_EQ(p.size(), 3);
  EXPECT_NEAR(p[0], c[0], 1e-9);
  EXPECT_NEAR(p[1], c[1], 1e-9);
  EXPECT_EQ(p[2], 0.0);
}

TEST_F(DynamicOutputsTest, PaperRanksAreTheAnklesAtHalfSittingHeight) {
  command("createOpPoint", {"rleg", "6"});
  command("createOpPoint", {"lleg", "12"});
  command("createOpPoint", {"rsole", "RLEG_SOLE"});
  command("createOpPoint", {"lsole", "LLEG_SOLE"});
  command("createOpPoint", {"rankle", "RLEG_JOINT5"});
  input("position").set(halfSitting());
  const graph::Homogeneous rleg = output<graph::Homogeneous>("rleg")(0);
  const graph::Homogeneous lleg = output<graph::Homogeneous>("lleg")(0);
  EXPECT_EQ(rleg, output<graph::Homogeneous>("rankle")(0));
  EXPECT_NEAR(rleg(2, 3), 0.105, 1e-3);
  EXPECT_NEAR(lleg(2, 3), 0.105, 1e-3);
  EXPECT_NEAR(output<graph::Homogeneous>("rsole")(0)(2, 3), 0.0, 1e-3);
  EXPECT_NEAR(output<graph::Homogeneous>("lsole")(0)(2, 3), 0.0, 1e-3);
  const Eigen::Vector3d ankleAboveSole(0, 0, 0.105);
  const auto origin = [&](const char* point) -> Eigen::Vector3d {
    return output<graph::Homogeneous>(point)(0).topRightCorner<3, 1>();
  };
  EXPECT_LT((origin("rleg") - origin("rsole") - ankleAboveSole).norm(), 1e-9);
  EXPECT_LT((origin("lleg") - origin("lsole") - ankleAboveSole).norm(), 1e-9);
  EXPECT_LT(rleg(1, 3), -0.05);  // right foot on the right (y < 0), left on the left
  EXPECT_GT(lleg(1, 3), 0.05);
  EXPECT_NEAR(rleg(1, 3), -lleg(1, 3), 1e-9);
  // Flat feet: the leg pitch angles of half-sitting sum to zero.
  EXPECT_LT((rleg.topLeftCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm(), 1e-5);
  EXPECT_NE(command("opPoints").find("rleg (6): frame RLEG_LINK5"), std::string::npos);
  EXPECT_NE(command("opPoints").find("lleg (12): frame LLEG_LINK5"), std::string::npos);
}

}  // namespace
}  // namespace sot::dynamic::test
