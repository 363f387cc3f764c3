#pragma once
/// @file
/// Config of femservo_relay: which channels to forward from one LCM URL to
/// another, and the faults to inject on the way (loss, delay).

#include <string>
#include <vector>

#include "procs/runtime/config.h"

namespace femservo {

struct RelayConfig {
  /// Channels to forward (names from the architecture; each is checked
  /// against its message type, bad messages are rejected and counted).
  std::vector<std::string> channels;
  /// Where to publish. Required, and different from the input URL.
  std::string output_url;
  /// Probability of dropping each valid message, [0, 1].
  double drop_probability = 0.0;
  /// Delay added to each forwarded message, s, [0, 10].
  double delay = 0.0;
  /// Seed of the loss draws (runs are repeatable).
  int seed = 1;

  void Read(ConfigNode& n);
  void Validate() const;
};

}  // namespace femservo
