#pragma once
/// @file
/// A minimal Wavefront OBJ reader for closed surfaces (gmsh 4.8 reads no
/// OBJ): vertices and faces only.

#include <Eigen/Core>
#include <string>

namespace femservo::fem {

/// A triangulated surface read from a file, in the file's frame and units.
struct TriangleSoup {
  /// 3 x V vertex positions.
  Eigen::Matrix3Xd vertices;
  /// 3 x T 0-based vertex indices of each triangle, in the file's order.
  Eigen::Matrix3Xi triangles;
};

/// Reads the `v x y z` and `f i j k ...` lines of an OBJ file (face indices
/// may be `i`, `i/t`, `i//n` or `i/t/n`, 1-based or negative = relative);
/// polygons of more than 3 vertices become triangle fans; other lines
/// (normals, texture coordinates, groups, materials, comments) are ignored.
/// Throws MeshFileError naming the file and line for a file that cannot be
/// opened, a malformed `v` or `f` line, an index out of range, or a file
/// without faces.
TriangleSoup ReadObj(const std::string& path);

}  // namespace femservo::fem
