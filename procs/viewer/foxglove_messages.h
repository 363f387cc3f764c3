#pragma once
/// @file
/// Foxglove schemas in JSON encoding (https://docs.foxglove.dev/docs/visualization/message-schemas):
/// builders of foxglove.PointCloud, foxglove.SceneUpdate and
/// foxglove.FrameTransform messages, the femservo schemas of the page's own
/// channels, and the JSON Schema text advertised for each.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "procs/viewer/scene_geometry.h"

namespace femservo::viewer {

using nlohmann::json;

/// Standard base64 (RFC 4648, with padding): how JSON encoding carries bytes.
std::string Base64(const void* data, size_t size);

/// {sec, nsec} of a time in us since the epoch.
json TimeJson(int64_t utime);
json PoseJson(const Pose& pose);
json Vec3Json(double x, double y, double z);
json ColorJson(double r, double g, double b, double a);

/// foxglove.PointCloud of float32 fields (`names`, one value each per point,
/// interleaved in `values`: names.size() per point), at the frame origin.
json PointCloudJson(int64_t utime, const std::string& frame, const std::vector<std::string>& names,
                    const std::vector<float>& values);

/// foxglove.FrameTransform: the pose of `child` in `parent`.
json FrameTransformJson(int64_t utime, const std::string& parent, const std::string& child, const Pose& X);

/// A foxglove.SceneEntity with no primitives yet (lifetime 0: until replaced).
json EntityJson(int64_t utime, const std::string& frame, const std::string& id);
json SphereJson(const std::array<double, 3>& p, double diameter, const json& color);
/// An arrow from `from` to `to` (nothing when they coincide).
json ArrowJson(const std::array<double, 3>& from, const std::array<double, 3>& to, double diameter, const json& color);
/// A LINE_LIST (type 2) primitive: pairs of points.
json LineListJson(const std::vector<std::array<double, 3>>& points, double thickness, const json& color);
/// A triangle list of `xyz` (3 per vertex) indexed by `triangles`.
json TriangleListJson(const std::vector<float>& xyz, const std::vector<int32_t>& triangles, const json& color);
/// foxglove.SceneUpdate replacing the given entities.
json SceneUpdateJson(const std::vector<json>& entities);

/// The JSON Schema advertised for a schema name: foxglove.PointCloud,
/// foxglove.SceneUpdate, foxglove.FrameTransform, femservo.MeshTopology,
/// femservo.ServoStatus, femservo.PlaybackState. Throws std::out_of_range for another.
const std::string& JsonSchema(const std::string& schema_name);

}  // namespace femservo::viewer
