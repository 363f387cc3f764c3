#pragma once
/// @file
/// Reading a mesh file in a child process first: Debian 12's libgmsh 4.8.4
/// dies with SIGSEGV inside gmsh::open on some malformed .msh files
/// (fuzz/findings/), which would take the calling process down before any
/// error could be reported.

#include <string>

namespace femservo::fem {

/// Opens `path` with gmsh in a forked child and returns "" when the child
/// read it (or gmsh reported an error, which the caller's own open will
/// report properly), else why not: the signal that killed the child, or a
/// timeout (`timeout_s`, the child is then killed).
std::string ProbeGmshOpenInChild(const std::string& path, double timeout_s = 60.0);

}  // namespace femservo::fem
