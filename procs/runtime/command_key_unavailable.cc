// CommandKey in a build without libsodium: no key can be loaded, so a
// process given a key_file refuses to start rather than run unauthenticated.
#include <stdexcept>

#include "procs/runtime/command_key.h"
#include "procs/runtime/config.h"

namespace femservo {
namespace {
const char* const kWhy = "this build has no libsodium (install libsodium-dev and rebuild)";
}

bool CommandAuthAvailable() { return false; }
CommandKey CommandKey::Parse(const std::string&) { throw std::invalid_argument(kWhy); }
CommandKey CommandKey::LoadFile(const std::string& path) { throw ConfigError("key_file", "key file " + path + ": " + kWhy); }
CommandKey CommandKey::Generate() { throw std::runtime_error(kWhy); }
void CommandKey::SaveNew(const std::string&) const { throw std::runtime_error(kWhy); }
CommandKey::Mac CommandKey::Compute(const void*, size_t) const { throw std::runtime_error(kWhy); }
bool CommandKey::Verify(const void*, size_t, const uint8_t*) const { return false; }
CommandKey::~CommandKey() = default;

}  // namespace femservo
