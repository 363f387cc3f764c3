// SavePcd (declared in cloud_filter.h): PCL's I/O headers kept in one file.
#include <stdexcept>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "perception/cloud_filter.h"

namespace femservo::perception {

void SavePcd(const std::string& path, const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) cloud.points[i].getVector3fMap() = points[i];
  cloud.width = static_cast<uint32_t>(points.size());
  cloud.height = 1;
  cloud.is_dense = true;
  if (points.empty() || pcl::io::savePCDFileBinary(path, cloud) != 0) {
    // PCL refuses to write an empty cloud; write a valid empty file instead.
    if (points.empty() && pcl::io::savePCDFileASCII(path, cloud) == 0) return;
    throw std::runtime_error("cannot write point cloud file " + path);
  }
}

}  // namespace femservo::perception
