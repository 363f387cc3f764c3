// The tick must not allocate: count heap allocations around 10 s of ticks.
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "robot_bridge/test/bridge_rig.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC cannot see that these delete operators pair with the malloc-based new.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace femservo {
namespace bridge {
namespace {

TEST(BridgeCoreNoAllocation, TickOnCommandAndModesAllocateNothing) {
  test::Rig rig;
  ASSERT_TRUE(rig.Arm());
  Vector6d V;
  V << 0.05, -0.05, 0.02, 0.1, 0.2, -0.1;
  const long before = g_allocations.load();
  for (int k = 0; k < 10000; ++k) {
    if (k % 16 == 0) rig.Send(rig.Cmd((k / 2000) % 2 == 0 ? V : Vector6d(-V), 0));
    if (k == 6000) rig.core.Stop();
    if (k == 7000) rig.Arm();
    rig.core.OnControllerHeartbeat(rig.t);
    rig.Tick(k % 500 == 0 ? 0.02 : 1e-3);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_FALSE(rig.sim.reflex());
  // The counter works: a vector allocates.
  const long probe = g_allocations.load();
  std::vector<double>* v = new std::vector<double>(100);
  EXPECT_GE(g_allocations.load() - probe, 2);
  delete v;
}

}  // namespace
}  // namespace bridge
}  // namespace femservo
