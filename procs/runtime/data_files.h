#pragma once
/// @file
/// Where femservo's data files (meshes, the Java message types) are, the
/// same for a build tree and an installed tree.
///
/// A relative path is looked for, in order: as given (the working
/// directory), in the installed data folder beside the running binary
/// (<prefix>/bin/../share/femservo/<path>, `cmake --install`), and in the
/// source tree the binary was built from.

#include <string>

namespace femservo {

/// The installed data folder of the running binary,
/// <dir of /proc/self/exe>/../share/femservo ("" when unknown).
std::string InstalledDataDir();

/// The first existing file of the order above, or "" when none exists.
/// An absolute path is returned when it exists.
std::string FindDataFile(const std::string& path);

}  // namespace femservo
