#include "tests/harness/test_key.h"

#include "procs/runtime/command_authority.h"

namespace femservo::testing {

const CommandKey& HostKey() {
  static const CommandKey key = CommandKey::LoadFile(EnsureHostKey());
  return key;
}

}  // namespace femservo::testing
