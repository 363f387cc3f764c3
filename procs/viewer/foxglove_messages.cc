#include "procs/viewer/foxglove_messages.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace femservo::viewer {
namespace {

constexpr int kFloat32 = 7;  // foxglove.NumericType FLOAT32

json Obj(std::initializer_list<std::pair<const std::string, json>> props, std::vector<std::string> required = {}) {
  json o = {{"type", "object"}, {"properties", json(props)}};
  if (!required.empty()) o["required"] = required;
  return o;
}
json Num() { return {{"type", "number"}}; }
json Int() { return {{"type", "integer"}}; }
json Str() { return {{"type", "string"}}; }
json Bool() { return {{"type", "boolean"}}; }
json Arr(const json& items) { return {{"type", "array"}, {"items", items}}; }
json Bytes() { return {{"type", "string"}, {"contentEncoding", "base64"}}; }
json Time() { return Obj({{"sec", Int()}, {"nsec", Int()}}, {"sec", "nsec"}); }
json Vec3() { return Obj({{"x", Num()}, {"y", Num()}, {"z", Num()}}, {"x", "y", "z"}); }
json Quat() { return Obj({{"x", Num()}, {"y", Num()}, {"z", Num()}, {"w", Num()}}, {"x", "y", "z", "w"}); }
json PoseS() { return Obj({{"position", Vec3()}, {"orientation", Quat()}}, {"position", "orientation"}); }
json Color() { return Obj({{"r", Num()}, {"g", Num()}, {"b", Num()}, {"a", Num()}}, {"r", "g", "b", "a"}); }

json SceneUpdateSchema() {
  const json sphere = Obj({{"pose", PoseS()}, {"size", Vec3()}, {"color", Color()}}, {"pose", "size", "color"});
  const json arrow = Obj({{"pose", PoseS()},
                          {"shaft_length", Num()},
                          {"shaft_diameter", Num()},
                          {"head_length", Num()},
                          {"head_diameter", Num()},
                          {"color", Color()}},
                         {"pose", "shaft_length", "color"});
  const json line = Obj({{"type", Int()},
                         {"pose", PoseS()},
                         {"thickness", Num()},
                         {"scale_invariant", Bool()},
                         {"points", Arr(Vec3())},
                         {"color", Color()},
                         {"colors", Arr(Color())},
                         {"indices", Arr(Int())}},
                        {"type", "points"});
  const json tri = Obj({{"pose", PoseS()},
                        {"points", Arr(Vec3())},
                        {"color", Color()},
                        {"colors", Arr(Color())},
                        {"indices", Arr(Int())}},
                       {"points"});
  const json entity = Obj({{"timestamp", Time()},
                           {"frame_id", Str()},
                           {"id", Str()},
                           {"lifetime", Time()},
                           {"frame_locked", Bool()},
                           {"metadata", Arr(Obj({{"key", Str()}, {"value", Str()}}))},
                           {"arrows", Arr(arrow)},
                           {"cubes", Arr(sphere)},
                           {"spheres", Arr(sphere)},
                           {"cylinders", Arr(json::object())},
                           {"lines", Arr(line)},
                           {"triangles", Arr(tri)},
                           {"texts", Arr(json::object())},
                           {"models", Arr(json::object())}},
                          {"frame_id", "id"});
  return Obj({{"deletions", Arr(json::object())}, {"entities", Arr(entity)}}, {"entities"});
}

std::map<std::string, std::string> MakeSchemas() {
  std::map<std::string, std::string> s;
  const json field = Obj({{"name", Str()}, {"offset", Int()}, {"type", Int()}}, {"name", "offset", "type"});
  s["foxglove.PointCloud"] = Obj({{"timestamp", Time()},
                                  {"frame_id", Str()},
                                  {"pose", PoseS()},
                                  {"point_stride", Int()},
                                  {"fields", Arr(field)},
                                  {"data", Bytes()}},
                                 {"frame_id", "point_stride", "fields", "data"})
                                 .dump();
  s["foxglove.FrameTransform"] = Obj({{"timestamp", Time()},
                                      {"parent_frame_id", Str()},
                                      {"child_frame_id", Str()},
                                      {"translation", Vec3()},
                                      {"rotation", Quat()}},
                                     {"parent_frame_id", "child_frame_id", "translation", "rotation"})
                                     .dump();
  s["foxglove.SceneUpdate"] = SceneUpdateSchema().dump();
  s["femservo.MeshTopology"] = Obj({{"timestamp", Time()},
                                    {"frame_id", Str()},
                                    {"n_nodes", Int()},
                                    {"n_triangles", Int()},
                                    {"triangles", Bytes()}},
                                   {"n_nodes", "n_triangles", "triangles"})
                                   .dump();
  s["femservo.ServoStatus"] = Obj({{"t", Num()},
                                   {"task_id", Int()},
                                   {"step", Int()},
                                   {"state", Str()},
                                   {"reason", Str()},
                                   {"feature_ids", Arr(Int())},
                                   {"error", Arr(Num())},
                                   {"error_norm", Num()},
                                   {"V_G_C", Arr(Num())},
                                   {"law", Str()},
                                   {"model_status", Str()},
                                   {"model_valid", Bool()},
                                   {"tracking_residual", Num()},
                                   {"robot_mode", Str()},
                                   {"robot_fault", Str()},
                                   {"viewer_rejected", Int()},
                                   {"viewer_dropped", Int()}},
                                  {"t", "state", "error", "V_G_C"})
                                  .dump();
  s["femservo.PlaybackState"] =
      Obj({{"t", Num()}, {"start", Num()}, {"end", Num()}, {"playing", Bool()}, {"speed", Num()}, {"log", Str()}},
          {"t", "start", "end", "playing", "speed"})
          .dump();
  s["femservo.PlaybackCommand"] = Obj({{"command", Str()}, {"t", Num()}, {"speed", Num()}}, {"command"}).dump();
  return s;
}

}  // namespace

std::string Base64(const void* data, size_t size) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const uint8_t*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const uint32_t v = (uint32_t{p[i]} << 16) | (uint32_t{p[i + 1]} << 8) | p[i + 2];
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], kAlphabet[v & 63]};
  }
  if (i + 1 == size) {
    const uint32_t v = uint32_t{p[i]} << 16;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == size) {
    const uint32_t v = (uint32_t{p[i]} << 16) | (uint32_t{p[i + 1]} << 8);
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], '='};
  }
  return out;
}

json TimeJson(int64_t utime) {
  const int64_t sec = utime >= 0 ? utime / 1000000 : 0;
  const int64_t nsec = utime >= 0 ? (utime % 1000000) * 1000 : 0;
  return {{"sec", sec}, {"nsec", nsec}};
}

json Vec3Json(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }
json ColorJson(double r, double g, double b, double a) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }
json PoseJson(const Pose& X) {
  return {{"position", Vec3Json(X.p[0], X.p[1], X.p[2])},
          {"orientation", {{"x", X.q[0]}, {"y", X.q[1]}, {"z", X.q[2]}, {"w", X.q[3]}}}};
}

json PointCloudJson(int64_t utime, const std::string& frame, const std::vector<std::string>& names,
                    const std::vector<float>& values) {
  json fields = json::array();
  for (size_t i = 0; i < names.size(); ++i) {
    fields.push_back({{"name", names[i]}, {"offset", 4 * i}, {"type", kFloat32}});
  }
  // Little-endian float32, as Foxglove reads them (this host is little-endian).
  return {{"timestamp", TimeJson(utime)},
          {"frame_id", frame},
          {"pose", PoseJson(Pose{})},
          {"point_stride", 4 * names.size()},
          {"fields", fields},
          {"data", Base64(values.data(), values.size() * sizeof(float))}};
}

json FrameTransformJson(int64_t utime, const std::string& parent, const std::string& child, const Pose& X) {
  return {{"timestamp", TimeJson(utime)},
          {"parent_frame_id", parent},
          {"child_frame_id", child},
          {"translation", Vec3Json(X.p[0], X.p[1], X.p[2])},
          {"rotation", {{"x", X.q[0]}, {"y", X.q[1]}, {"z", X.q[2]}, {"w", X.q[3]}}}};
}

json EntityJson(int64_t utime, const std::string& frame, const std::string& id) {
  const json none = json::array();
  return {{"timestamp", TimeJson(utime)},
          {"frame_id", frame},
          {"id", id},
          {"lifetime", TimeJson(0)},
          {"frame_locked", false},
          {"metadata", none},
          {"arrows", none},
          {"cubes", none},
          {"spheres", none},
          {"cylinders", none},
          {"lines", none},
          {"triangles", none},
          {"texts", none},
          {"models", none}};
}

json SphereJson(const std::array<double, 3>& p, double d, const json& color) {
  Pose X;
  X.p = p;
  return {{"pose", PoseJson(X)}, {"size", Vec3Json(d, d, d)}, {"color", color}};
}

json ArrowJson(const std::array<double, 3>& from, const std::array<double, 3>& to, double diameter, const json& color) {
  const std::array<double, 3> d{to[0] - from[0], to[1] - from[1], to[2] - from[2]};
  const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  Pose X;
  X.p = from;
  X.q = QuaternionFromXTo(d);
  const double head = std::min(0.3 * length, 3 * diameter);
  return {{"pose", PoseJson(X)}, {"shaft_length", length - head}, {"shaft_diameter", diameter},
          {"head_length", head}, {"head_diameter", 2 * diameter}, {"color", color}};
}

json LineListJson(const std::vector<std::array<double, 3>>& points, double thickness, const json& color) {
  json pts = json::array();
  for (const auto& p : points) pts.push_back(Vec3Json(p[0], p[1], p[2]));
  return {{"type", 2},     {"pose", PoseJson(Pose{})}, {"thickness", thickness},  {"scale_invariant", true},
          {"points", pts}, {"color", color},           {"colors", json::array()}, {"indices", json::array()}};
}

json TriangleListJson(const std::vector<float>& xyz, const std::vector<int32_t>& triangles, const json& color) {
  json pts = json::array();
  for (size_t i = 0; i + 2 < xyz.size(); i += 3) pts.push_back(Vec3Json(xyz[i], xyz[i + 1], xyz[i + 2]));
  return {
      {"pose", PoseJson(Pose{})}, {"points", pts}, {"color", color}, {"colors", json::array()}, {"indices", triangles}};
}

json SceneUpdateJson(const std::vector<json>& entities) {
  return {{"deletions", json::array()}, {"entities", entities}};
}

const std::string& JsonSchema(const std::string& schema_name) {
  static const std::map<std::string, std::string> kSchemas = MakeSchemas();
  return kSchemas.at(schema_name);
}

}  // namespace femservo::viewer
