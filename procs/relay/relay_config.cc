#include "procs/relay/relay_config.h"

#include "procs/runtime/channels.h"

namespace femservo {

void RelayConfig::Read(ConfigNode& n) {
  n.Require("channels", &channels);
  n.Require("output_url", &output_url);
  n.Get("drop_probability", &drop_probability);
  n.Get("delay", &delay);
  n.Get("seed", &seed);
}

void RelayConfig::Validate() const {
  CheckConfig(!channels.empty(), "channels", "at least one channel is needed");
  for (const std::string& c : channels) {
    CheckConfig(channels::FindChannel(c) != nullptr, "channels", "unknown channel '" + c + "'");
  }
  CheckConfig(!output_url.empty(), "output_url", "must be set");
  CheckRange("drop_probability", drop_probability, 0.0, 1.0);
  CheckRange("delay", delay, 0.0, 10.0);
}

}  // namespace femservo
