#include "procs/plots/png_canvas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace femservo::plots {

struct PngCanvas::Image {
  cv::Mat bgr;
};

namespace {

// Hershey text is drawn at whole pixels; coordinates keep 4 fractional bits.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point Fixed(Point p) {
  return cv::Point(static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale)));
}
cv::Scalar Bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }
int Thickness(double width_px) { return std::max(1, static_cast<int>(std::lround(width_px))); }
// Hershey simplex capitals are ~22 px high at scale 1, about 0.7 of a font size.
double FontScale(double size_px) { return 0.7 * size_px / 22.0; }

}  // namespace

PngCanvas::PngCanvas(int width_px, int height_px)
    : image_(std::make_unique<Image>(Image{cv::Mat(height_px, width_px, CV_8UC3, cv::Scalar(255, 255, 255))})) {}

PngCanvas::~PngCanvas() = default;

void PngCanvas::Polyline(const std::vector<Point>& points, Rgb colour, double width_px, const std::string&,
                         const std::string&) {
  if (points.size() < 2) return;
  std::vector<cv::Point> pts;
  pts.reserve(points.size());
  for (const Point& p : points) pts.push_back(Fixed(p));
  cv::polylines(image_->bgr, pts, false, Bgr(colour), Thickness(width_px), cv::LINE_AA, kShift);
}

void PngCanvas::Rect(Point a, Point b, Rgb stroke, double width_px) {
  cv::rectangle(image_->bgr, Fixed(a), Fixed(b), Bgr(stroke), Thickness(width_px), cv::LINE_AA, kShift);
}

void PngCanvas::Marker(Point p, MarkerShape shape, Rgb colour, double size_px, const std::string&, const std::string&) {
  const double r = size_px / 2;
  cv::Mat& m = image_->bgr;
  switch (shape) {
    case MarkerShape::kCircle:
      cv::circle(m, Fixed(p), static_cast<int>(std::lround(r * kScale)), Bgr(colour), cv::FILLED, cv::LINE_AA, kShift);
      break;
    case MarkerShape::kCross:
      cv::line(m, Fixed({p.x - r, p.y - r}), Fixed({p.x + r, p.y + r}), Bgr(colour), 2, cv::LINE_AA, kShift);
      cv::line(m, Fixed({p.x - r, p.y + r}), Fixed({p.x + r, p.y - r}), Bgr(colour), 2, cv::LINE_AA, kShift);
      break;
    case MarkerShape::kSquare:
      cv::rectangle(m, Fixed({p.x - r, p.y - r}), Fixed({p.x + r, p.y + r}), Bgr(colour), 2, cv::LINE_AA, kShift);
      break;
  }
}

void PngCanvas::Text(Point p, const std::string& text, double size_px, Anchor anchor, Rgb colour, bool vertical) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = FontScale(size_px);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font, scale, 1, &baseline);
  const double shift = anchor == Anchor::kStart ? 0.0 : anchor == Anchor::kMiddle ? size.width / 2.0 : size.width;
  if (!vertical) {
    cv::putText(image_->bgr, text, cv::Point(static_cast<int>(std::lround(p.x - shift)), static_cast<int>(p.y)), font,
                scale, Bgr(colour), 1, cv::LINE_AA);
    return;
  }
  // Rotated text: drawn on white, turned, then laid over by darkest pixel.
  cv::Mat tile(size.height + baseline + 2, size.width + 2, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(tile, text, cv::Point(1, size.height + 1), font, scale, Bgr(colour), 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(tile, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = static_cast<int>(std::lround(p.x)) - size.height;
  const int y0 = static_cast<int>(std::lround(p.y + shift)) - turned.rows;
  const cv::Rect want(x0, y0, turned.cols, turned.rows);
  const cv::Rect fit = want & cv::Rect(0, 0, image_->bgr.cols, image_->bgr.rows);
  if (fit.empty()) return;
  cv::Mat dst = image_->bgr(fit);
  cv::Mat src = turned(cv::Rect(fit.x - x0, fit.y - y0, fit.width, fit.height));
  cv::min(dst, src, dst);
}

void PngCanvas::Write(const std::string& path) const {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image_->bgr);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + path);
}

}  // namespace femservo::plots
