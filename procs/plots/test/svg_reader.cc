#include "procs/plots/test/svg_reader.h"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

namespace femservo::plots::testing {
namespace {

std::string Attr(const std::string& line, const std::string& name) {
  const std::regex re("\\s" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(line, m, re) ? m[1].str() : "";
}

}  // namespace

double SvgGroup::Number(const std::string& key) const {
  auto it = data.find(key);
  if (it == data.end()) throw std::runtime_error("no data-" + key + " in group " + cls);
  return std::stod(it->second);
}

std::vector<const SvgPolyline*> SvgGroup::Series(const std::string& label) const {
  std::vector<const SvgPolyline*> out;
  for (const SvgPolyline& p : polylines)
    if (p.cls == "series" && p.label == label) out.push_back(&p);
  return out;
}

std::vector<SvgGroup> ReadSvgGroups(const std::string& svg) {
  std::vector<SvgGroup> groups;
  std::istringstream in(svg);
  std::string line;
  bool open = false;
  const std::regex data_re("\\sdata-([a-z0-9-]+)=\"([^\"]*)\"");
  while (std::getline(in, line)) {
    if (line.rfind("<g ", 0) == 0) {
      SvgGroup g;
      g.cls = Attr(line, "class");
      for (std::sregex_iterator it(line.begin(), line.end(), data_re), end; it != end; ++it)
        g.data[(*it)[1].str()] = (*it)[2].str();
      groups.push_back(g);
      open = true;
    } else if (line.rfind("</g>", 0) == 0) {
      open = false;
    } else if (open && line.rfind("<polyline ", 0) == 0) {
      SvgPolyline p{Attr(line, "class"), Attr(line, "data-label"), {}};
      std::istringstream pts(Attr(line, "points"));
      std::string xy;
      while (pts >> xy) {
        const size_t comma = xy.find(',');
        p.points.push_back({std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1))});
      }
      groups.back().polylines.push_back(p);
    } else if (open && line.rfind("<path class=\"marker\"", 0) == 0) {
      groups.back().markers.push_back({Attr(line, "data-role"),
                                       Attr(line, "data-label"),
                                       {std::stod(Attr(line, "data-cx")), std::stod(Attr(line, "data-cy"))}});
    }
  }
  return groups;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

AffineFit FitAffine(const std::vector<Eigen::Vector3d>& p_data, const std::vector<Point>& px) {
  const Eigen::Index n = static_cast<Eigen::Index>(std::min(p_data.size(), px.size()));
  Eigen::MatrixXd A(n, 4);
  Eigen::MatrixXd B(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    A.row(i) << p_data[static_cast<size_t>(i)].transpose(), 1.0;
    B.row(i) << px[static_cast<size_t>(i)].x, px[static_cast<size_t>(i)].y;
  }
  const Eigen::MatrixXd X = A.colPivHouseholderQr().solve(B);  // 4 x 2
  AffineFit fit;
  fit.M = X.topRows(3).transpose();
  fit.b = X.row(3).transpose();
  fit.max_residual_px = n > 0 ? (A * X - B).rowwise().norm().maxCoeff() : 0.0;
  return fit;
}

}  // namespace femservo::plots::testing
