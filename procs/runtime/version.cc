#include "procs/runtime/version.h"

namespace femservo {

std::string VersionString() {
  return std::string("femservo ") + FEMSERVO_VERSION + " (git " + FEMSERVO_GIT_REVISION + "; " +
         FEMSERVO_HARDWARE_LIBS + ")";
}

}  // namespace femservo
