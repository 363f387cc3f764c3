// Mock of libfranka 0.9.x <franka/control_tools.h>: hasRealtimeKernel.
#pragma once

namespace franka {
/// True if the running kernel is a real-time (PREEMPT_RT) kernel.
bool hasRealtimeKernel();
}  // namespace franka
