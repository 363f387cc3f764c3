// libFuzzer target: the YAML config loader (procs/runtime/config.h) with the
// configs of robot_bridge and the controller, and deployment files. Property: whatever the text,
// loading either succeeds or throws ConfigError (the process then exits 2
// naming the key); any other exception, or a crash, is a bug.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "procs/controller/controller_config.h"
#include "procs/femservo_tool/deployment.h"
#include "procs/robot_bridge/bridge_process_config.h"
#include "procs/runtime/config.h"

namespace {

template <class Config>
void Load(const std::string& text) {
  try {
    (void)femservo::LoadConfigFromString<Config>(text, "fuzz.yaml");
  } catch (const femservo::ConfigError&) {
    // expected for bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "config_fuzzer: not a ConfigError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16384) return 0;  // configs are small; yaml-cpp recursion on huge nesting is not ours
  const std::string text(reinterpret_cast<const char*>(data), size);
  Load<femservo::BridgeProcessConfig>(text);
  Load<femservo::ControllerConfig>(text);
  Load<femservo::tool::Deployment>(text);
  return 0;
}
