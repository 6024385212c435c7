// No algorithm allocates once its Data exists (the Dynamic entity runs them every tick).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>

#include "hrp2_fixture.hh"
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/inverse_dynamics.hh>
#include <sot/model/joint_space_inertia.hh>
#include <sot/model/zmp.hh>

// Counted at malloc, not only at operator new: Eigen allocates with malloc directly, and
// operator new ends there too. glibc's __libc_* entry points do the actual work.
namespace {
std::atomic<long> allocations{0};
}

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

namespace sot::model {
namespace {

template <class Call> long allocationsOf(Call&& call) {
  const long before = allocations.load();
  call();
  return allocations.load() - before;
}

TEST(Allocations, CountingSeesEigenAndNew) {
  volatile double sink = 0;
  EXPECT_GT(allocationsOf([&] {
              Eigen::VectorXd v = Eigen::VectorXd::Ones(100);
              sink = v.sum();
            }),
            0);
  static std::unique_ptr<double> kept;
  EXPECT_GT(allocationsOf([&] { kept = std::make_unique<double>(1.0); }), 0);
  EXPECT_GT(allocationsOf([&] {
              Data data(test::hrp2());
              sink = data.com.x();
            }),
            0);
}

TEST(Allocations, NoneInAnyAlgorithmOnceDataIsBuilt) {
  const Model& model = test::hrp2();
  Data data(model);
  const Eigen::VectorXd q = test::randomConfiguration(3), qdot = test::randomVector(36, 4),
                        qddot = test::randomVector(36, 5), still = Eigen::VectorXd::Zero(36);
  Matrix6X J(6, model.nv);
  const int rightAnkle = model.frameIndex("RLEG_LINK5");
  EXPECT_EQ(allocationsOf([&] { forwardKinematics(model, data, q); }), 0);
  EXPECT_EQ(allocationsOf([&] { frameJacobian(model, data, rightAnkle, ReferenceFrame::World, J); }), 0);
  EXPECT_EQ(allocationsOf([&] { frameJacobian(model, data, rightAnkle, ReferenceFrame::Local, J); }), 0);
  EXPECT_EQ(allocationsOf([&] { centerOfMass(model, data); }), 0);
  EXPECT_EQ(allocationsOf([&] { centerOfMassJacobian(model, data); }), 0);
  EXPECT_EQ(allocationsOf([&] { jointSpaceInertia(model, data, q); }), 0);
  EXPECT_EQ(allocationsOf([&] { inverseDynamics(model, data, q, qdot, qddot); }), 0);
  EXPECT_EQ(allocationsOf([&] { gravityTorques(model, data, q); }), 0);
  EXPECT_EQ(allocationsOf([&] { zmp(model, data, q, still, still); }), 0);
}

}  // namespace
}  // namespace sot::model
