#pragma once
/// @file
/// Real-time scheduling where the host permits it.

#include <string>

namespace femservo {

/// Tries SCHED_FIFO at `priority` for the calling thread and, when
/// `lock_memory`, mlockall(MCL_CURRENT | MCL_FUTURE). Returns "" on success, or
/// what was refused (for HEARTBEAT's detail and the log); never throws.
std::string TryRealtime(int priority, bool lock_memory);

}  // namespace femservo
