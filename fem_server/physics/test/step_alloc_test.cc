// The step allocates nothing after warm-up: this binary replaces the global
// operator new and counts calls while stepping.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "fem_server/physics/test/test_models.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace femservo::fem {
namespace {

void CountStepAllocations(MassType mass, RotationMethod rotation, int num_threads = 1) {
  FemParams params = test::FoamParams();
  params.mass_type = mass;
  params.rotation = rotation;
  const FemModel model = test::MakeBar({4, 5, 14}, Eigen::Vector3d(0.04, 0.05, 0.14), params, 10, true,
                                       num_threads > 1 ? Ordering::kNestedDissection : Ordering::kAmd);
  FemData data(model, num_threads);
  Vector6d twist;
  twist << 0.05, 0.0, 0.02, 0.0, 0.4, 0.0;
  const double h = params.time_step;
  ASSERT_TRUE(Step(model, IntegrateTwist(data.X_WG, twist, h), &data, true));  // warm-up
  const long before = g_allocations.load();
  for (int k = 0; k < 20; ++k) {
    const GripperMotion motion = IntegrateTwist(data.X_WG, twist, h);
    ASSERT_TRUE(Step(model, motion, &data, true));
  }
  // Without Jacobians (Advance's own solve), and an observer's second
  // linearisation at one state (the element pass reused).
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(Simulate(model, IntegrateTwist(data.X_WG, twist, h), &data));
    ASSERT_TRUE(Linearize(model, &data, AdvanceOnly()));
    ASSERT_TRUE(Linearize(model, &data, true));
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(StepAllocation, NoneAfterWarmUpLumpedPolar) { CountStepAllocations(MassType::kLumped, RotationMethod::kPolar); }
TEST(StepAllocation, NoneAfterWarmUpOnTwoThreads) {
  CountStepAllocations(MassType::kLumped, RotationMethod::kPolar, 2);
}
TEST(StepAllocation, NoneAfterWarmUpConsistentGramSchmidt) {
  CountStepAllocations(MassType::kConsistent, RotationMethod::kGramSchmidt);
}

}  // namespace
}  // namespace femservo::fem
