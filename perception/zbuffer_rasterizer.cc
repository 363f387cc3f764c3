#include "perception/zbuffer_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace femservo::perception {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct ScreenVertex {
  double u, v, inv_z;
};

/// Calls visit(x, y, b0, b1, b2, z) for each pixel centre inside the triangle,
/// with perspective-correct barycentrics b (of the 3D triangle) and depth z.
template <class Visit>
void RasterizeTriangle(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int width, int height,
                       Visit&& visit) {
  const double area = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
  if (!(std::abs(area) >= 1e-12)) return;  // degenerate (or NaN)
  const double inv_area = 1.0 / area;
  // Clamped as doubles first: a vertex far off-screen must not overflow the int cast.
  auto clamp = [](double x, int hi) { return static_cast<int>(std::clamp(x, -1.0, static_cast<double>(hi))); };
  const int x0 = std::max(0, clamp(std::ceil(std::min({a.u, b.u, c.u})), width));
  const int x1 = std::min(width - 1, clamp(std::floor(std::max({a.u, b.u, c.u})), width));
  const int y0 = std::max(0, clamp(std::ceil(std::min({a.v, b.v, c.v})), height));
  const int y1 = std::min(height - 1, clamp(std::floor(std::max({a.v, b.v, c.v})), height));
  if (x0 > x1 || y0 > y1) return;
  // Screen-space barycentrics are affine in (x, y): w = w_row + x * dw_dx.
  const double d0x = (b.v - c.v) * inv_area, d1x = (c.v - a.v) * inv_area;
  const double eps = -1e-9;
  for (int y = y0; y <= y1; ++y) {
    double w0 = ((b.u - x0) * (c.v - y) - (b.v - y) * (c.u - x0)) * inv_area;
    double w1 = ((c.u - x0) * (a.v - y) - (c.v - y) * (a.u - x0)) * inv_area;
    for (int x = x0; x <= x1; ++x, w0 += d0x, w1 += d1x) {
      const double w2 = 1.0 - w0 - w1;
      if (w0 < eps || w1 < eps || w2 < eps) continue;
      const double inv_z = w0 * a.inv_z + w1 * b.inv_z + w2 * c.inv_z;
      const double z = 1.0 / inv_z;
      visit(x, y, w0 * a.inv_z * z, w1 * b.inv_z * z, w2 * c.inv_z * z, z);
    }
  }
}

ScreenVertex ToScreen(const CameraIntrinsics& k, const Eigen::Vector3d& p) {
  const double inv_z = 1.0 / p.z();
  return {k.fx_px * p.x() * inv_z + k.cx_px, k.fy_px * p.y() * inv_z + k.cy_px, inv_z};
}

double SampleBilinear(const cv::Mat& tex, double s, double t) {
  const double x = std::clamp(s * tex.cols - 0.5, 0.0, tex.cols - 1.0);
  const double y = std::clamp(t * tex.rows - 0.5, 0.0, tex.rows - 1.0);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, tex.cols - 1), y1 = std::min(y0 + 1, tex.rows - 1);
  const double fx = x - x0, fy = y - y0;
  const uint8_t* r0 = tex.ptr<uint8_t>(y0);
  const uint8_t* r1 = tex.ptr<uint8_t>(y1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x1]);
}

}  // namespace

ZBufferRasterizer::ZBufferRasterizer(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  intrinsics_.Validate();
  depth_.create(intrinsics_.height_px, intrinsics_.width_px, CV_32FC1);
  triangle_.create(intrinsics_.height_px, intrinsics_.width_px, CV_32SC1);
  overlay_.create(intrinsics_.height_px, intrinsics_.width_px, CV_8UC1);
  overlay_mask_.create(intrinsics_.height_px, intrinsics_.width_px, CV_8UC1);
  overlay_depth_.create(intrinsics_.height_px, intrinsics_.width_px, CV_32FC1);
  Clear();
}

void ZBufferRasterizer::Clear() {
  depth_.setTo(cv::Scalar(kInf));
  triangle_.setTo(cv::Scalar(-1));
  overlay_mask_.setTo(cv::Scalar(0));
  overlay_depth_.setTo(cv::Scalar(kInf));
}

void ZBufferRasterizer::DrawMesh(const SurfaceMesh& mesh, double near) {
  const int w = intrinsics_.width_px, h = intrinsics_.height_px;
  normals_C_.resize(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices_C[tri[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices_C[tri[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices_C[tri[2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double norm = n.norm();
    normals_C_[t] = norm > 0.0 ? Eigen::Vector3f((n / norm).cast<float>()) : Eigen::Vector3f::Zero();
    if (a.z() < near || b.z() < near || c.z() < near || norm == 0.0) continue;
    const int index = static_cast<int>(t);
    RasterizeTriangle(ToScreen(intrinsics_, a), ToScreen(intrinsics_, b), ToScreen(intrinsics_, c), w, h,
                      [&](int x, int y, double, double, double, double z) {
                        float& d = depth_.at<float>(y, x);
                        if (z < d) {
                          d = static_cast<float>(z);
                          triangle_.at<int32_t>(y, x) = index;
                        }
                      });
  }
}

void ZBufferRasterizer::DrawTexturedQuad(const std::array<Eigen::Vector3d, 4>& p_CQ, const cv::Mat& texture,
                                         double shade, double depth_tolerance) {
  static const std::array<Eigen::Vector2d, 4> kTex = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                                      Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)};
  for (const Eigen::Vector3d& p : p_CQ) {
    if (!(p.z() > 0.01)) return;
  }
  const int w = intrinsics_.width_px, h = intrinsics_.height_px;
  const std::array<std::array<int, 3>, 2> halves = {{{0, 1, 2}, {0, 2, 3}}};
  for (const auto& idx : halves) {
    const Eigen::Vector2d& ta = kTex[idx[0]];
    const Eigen::Vector2d& tb = kTex[idx[1]];
    const Eigen::Vector2d& tc = kTex[idx[2]];
    RasterizeTriangle(ToScreen(intrinsics_, p_CQ[idx[0]]), ToScreen(intrinsics_, p_CQ[idx[1]]),
                      ToScreen(intrinsics_, p_CQ[idx[2]]), w, h,
                      [&](int x, int y, double b0, double b1, double b2, double z) {
                        if (z > depth_.at<float>(y, x) + depth_tolerance) return;
                        float& od = overlay_depth_.at<float>(y, x);
                        if (z >= od) return;
                        od = static_cast<float>(z);
                        const Eigen::Vector2d st = b0 * ta + b1 * tb + b2 * tc;
                        const double value = shade * SampleBilinear(texture, st.x(), st.y());
                        overlay_.at<uint8_t>(y, x) = static_cast<uint8_t>(std::clamp(value + 0.5, 0.0, 255.0));
                        overlay_mask_.at<uint8_t>(y, x) = 255;
                      });
  }
}

}  // namespace femservo::perception
