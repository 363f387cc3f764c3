#include "procs/plots/svg_canvas.h"

#include <cstdio>

namespace femservo::plots {
namespace {

std::string Colour(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

}  // namespace

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgCanvas::SvgCanvas(int width_px, int height_px, const std::string& title) {
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << width_px << "\" height=\""
       << height_px << "\" viewBox=\"0 0 " << width_px << ' ' << height_px
       << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
       << "<title>" << XmlEscape(title) << "</title>\n"
       << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
}

void SvgCanvas::BeginGroup(const std::string& cls, const Attributes& attributes) {
  out_ << "<g class=\"" << XmlEscape(cls) << "\"";
  for (const auto& [k, v] : attributes) out_ << " data-" << k << "=\"" << XmlEscape(v) << "\"";
  out_ << ">\n";
}

void SvgCanvas::EndGroup() { out_ << "</g>\n"; }

void SvgCanvas::Polyline(const std::vector<Point>& points, Rgb colour, double width_px, const std::string& cls,
                         const std::string& label) {
  if (points.empty()) return;
  out_ << "<polyline class=\"" << XmlEscape(cls) << "\"";
  if (!label.empty()) out_ << " data-label=\"" << XmlEscape(label) << "\"";
  out_ << " fill=\"none\" stroke=\"" << Colour(colour) << "\" stroke-width=\"" << Num(width_px)
       << "\" stroke-linejoin=\"round\" points=\"";
  for (size_t i = 0; i < points.size(); ++i) out_ << (i ? " " : "") << Num(points[i].x) << ',' << Num(points[i].y);
  out_ << "\"/>\n";
}

void SvgCanvas::Rect(Point a, Point b, Rgb stroke, double width_px) {
  out_ << "<rect x=\"" << Num(a.x) << "\" y=\"" << Num(a.y) << "\" width=\"" << Num(b.x - a.x) << "\" height=\""
       << Num(b.y - a.y) << "\" fill=\"none\" stroke=\"" << Colour(stroke) << "\" stroke-width=\"" << Num(width_px)
       << "\"/>\n";
}

void SvgCanvas::Marker(Point p, MarkerShape shape, Rgb colour, double size_px, const std::string& role,
                       const std::string& label) {
  const double r = size_px / 2;
  // Every marker is one element with its centre in data-cx/data-cy.
  out_ << "<path class=\"marker\" data-role=\"" << XmlEscape(role) << "\" data-label=\"" << XmlEscape(label)
       << "\" data-cx=\"" << Num(p.x) << "\" data-cy=\"" << Num(p.y) << "\" stroke=\"" << Colour(colour)
       << "\" stroke-width=\"2\" ";
  const std::string x0 = Num(p.x - r), x1 = Num(p.x + r), y0 = Num(p.y - r), y1 = Num(p.y + r);
  switch (shape) {
    case MarkerShape::kCircle:
      out_ << "fill=\"" << Colour(colour) << "\" d=\"M " << x0 << ' ' << Num(p.y) << " A " << Num(r) << ' ' << Num(r)
           << " 0 1 0 " << x1 << ' ' << Num(p.y) << " A " << Num(r) << ' ' << Num(r) << " 0 1 0 " << x0 << ' '
           << Num(p.y) << " Z\"";
      break;
    case MarkerShape::kCross:
      out_ << "fill=\"none\" d=\"M " << x0 << ' ' << y0 << " L " << x1 << ' ' << y1 << " M " << x0 << ' ' << y1 << " L "
           << x1 << ' ' << y0 << "\"";
      break;
    case MarkerShape::kSquare:
      out_ << "fill=\"none\" d=\"M " << x0 << ' ' << y0 << " H " << x1 << " V " << y1 << " H " << x0 << " Z\"";
      break;
  }
  out_ << "/>\n";
}

void SvgCanvas::Text(Point p, const std::string& text, double size_px, Anchor anchor, Rgb colour, bool vertical) {
  const char* a = anchor == Anchor::kStart ? "start" : anchor == Anchor::kMiddle ? "middle" : "end";
  out_ << "<text x=\"" << Num(p.x) << "\" y=\"" << Num(p.y) << "\" font-size=\"" << Num(size_px) << "\" text-anchor=\""
       << a << "\" fill=\"" << Colour(colour) << "\"";
  if (vertical) out_ << " transform=\"rotate(-90 " << Num(p.x) << ' ' << Num(p.y) << ")\"";
  out_ << ">" << XmlEscape(text) << "</text>\n";
}

std::string SvgCanvas::str() const { return out_.str() + "</svg>\n"; }

}  // namespace femservo::plots
