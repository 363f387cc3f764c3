#include "perception/cloud_filter.h"

#include <stdexcept>
#include <string>

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace femservo::perception {

void CloudFilterOptions::Validate() const {
  if (!(voxel_leaf >= 0.0 && voxel_leaf <= 0.1)) {
    throw std::invalid_argument("voxel_leaf " + std::to_string(voxel_leaf) + " m outside [0, 0.1]");
  }
  if (outlier_neighbours < 0 || outlier_neighbours > 200) {
    throw std::invalid_argument("outlier_neighbours " + std::to_string(outlier_neighbours) + " outside [0, 200]");
  }
  if (!(outlier_std_ratio > 0.0 && outlier_std_ratio <= 10.0)) {
    throw std::invalid_argument("outlier_std_ratio " + std::to_string(outlier_std_ratio) + " outside (0, 10]");
  }
}

struct CloudFilter::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr input{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ>::Ptr voxelized{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ> filtered;
  pcl::VoxelGrid<pcl::PointXYZ> voxel;
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> outliers;
};

CloudFilter::CloudFilter(const CloudFilterOptions& options) : options_(options), impl_(std::make_unique<Impl>()) {
  options_.Validate();
  const float leaf = static_cast<float>(options_.voxel_leaf);
  impl_->voxel.setLeafSize(leaf, leaf, leaf);
  impl_->outliers.setMeanK(options_.outlier_neighbours);
  impl_->outliers.setStddevMulThresh(options_.outlier_std_ratio);
}

CloudFilter::~CloudFilter() = default;
CloudFilter::CloudFilter(CloudFilter&&) noexcept = default;
CloudFilter& CloudFilter::operator=(CloudFilter&&) noexcept = default;

void CloudFilter::Filter(const std::vector<Eigen::Vector3f>& in, std::vector<Eigen::Vector3f>* out) {
  Impl& m = *impl_;
  m.input->resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) m.input->points[i].getVector3fMap() = in[i];
  m.input->width = static_cast<uint32_t>(in.size());
  m.input->height = 1;
  m.input->is_dense = true;
  pcl::PointCloud<pcl::PointXYZ>::Ptr current = m.input;
  if (options_.voxel_leaf > 0.0 && !in.empty()) {
    m.voxel.setInputCloud(current);
    m.voxel.filter(*m.voxelized);
    current = m.voxelized;
  }
  const pcl::PointCloud<pcl::PointXYZ>* result = current.get();
  if (options_.outlier_neighbours > 0 && current->size() > static_cast<size_t>(options_.outlier_neighbours)) {
    m.outliers.setInputCloud(current);
    m.outliers.filter(m.filtered);
    result = &m.filtered;
  }
  out->resize(result->size());
  for (size_t i = 0; i < result->size(); ++i) (*out)[i] = result->points[i].getVector3fMap();
}

}  // namespace femservo::perception
