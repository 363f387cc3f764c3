#include "fem_server/tools/pose_csv.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace femservo::fem {

std::vector<TimedPose> ReadPoseCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("ReadPoseCsv: cannot open '" + path + "'");
  std::vector<TimedPose> poses;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (poses.empty() && number == 1 && !(std::isdigit(line[first]) || line[first] == '-' || line[first] == '.')) {
      continue;  // header
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double v[8];
    for (double& value : v) {
      if (!(row >> value)) {
        std::ostringstream os;
        os << "ReadPoseCsv: " << path << ":" << number << ": expected 8 numbers t,x,y,z,qw,qx,qy,qz";
        throw std::runtime_error(os.str());
      }
    }
    Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      std::ostringstream os;
      os << "ReadPoseCsv: " << path << ":" << number << ": quaternion norm " << q.norm() << " is not 1";
      throw std::runtime_error(os.str());
    }
    if (!poses.empty() && !(v[0] > poses.back().t)) {
      std::ostringstream os;
      os << "ReadPoseCsv: " << path << ":" << number << ": time " << v[0] << " s does not increase (previous "
         << poses.back().t << " s)";
      throw std::runtime_error(os.str());
    }
    TimedPose p;
    p.t = v[0];
    p.X_WG.linear() = q.normalized().toRotationMatrix();
    p.X_WG.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    poses.push_back(p);
  }
  if (poses.size() < 2) {
    throw std::runtime_error("ReadPoseCsv: " + path + " has " + std::to_string(poses.size()) +
                             " poses (need >= 2)");
  }
  return poses;
}

Eigen::Isometry3d InterpolatePose(const std::vector<TimedPose>& poses, double t) {
  if (t <= poses.front().t) return poses.front().X_WG;
  if (t >= poses.back().t) return poses.back().X_WG;
  const auto it = std::upper_bound(poses.begin(), poses.end(), t,
                                   [](double time, const TimedPose& p) { return time < p.t; });
  const TimedPose& b = *it;
  const TimedPose& a = *(it - 1);
  const double s = (t - a.t) / (b.t - a.t);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = (1.0 - s) * a.X_WG.translation() + s * b.X_WG.translation();
  const Eigen::Quaterniond qa(a.X_WG.linear()), qb(b.X_WG.linear());
  X.linear() = qa.slerp(s, qb).toRotationMatrix();
  return X;
}

}  // namespace femservo::fem
