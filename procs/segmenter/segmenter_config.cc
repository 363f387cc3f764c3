#include "procs/segmenter/segmenter_config.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace femservo {

void SegmenterConfig::Read(ConfigNode& n) {
  perception::HsvThresholds& t = options.thresholds;
  ConfigNode hsv = n.Child("hsv");
  hsv.Get("h_min", &t.h_min);
  hsv.Get("h_max", &t.h_max);
  hsv.Get("s_min", &t.s_min);
  hsv.Get("s_max", &t.s_max);
  hsv.Get("v_min", &t.v_min);
  hsv.Get("v_max", &t.v_max);
  n.Get("open_px", &options.open_px);
  n.Get("close_px", &options.close_px);
  n.Get("min_depth", &options.min_depth);
  n.Get("max_depth", &options.max_depth);
  n.Get("voxel_leaf", &options.filter.voxel_leaf);
  n.Get("outlier_window_px", &options.filter.outlier_window_px);
  n.Get("outlier_neighbours", &options.filter.outlier_neighbours);
  n.Get("outlier_std_ratio", &options.filter.outlier_std_ratio);
  n.Get("pcd_dir", &pcd_dir);
  n.Get("pcd_every", &pcd_every);
}

void SegmenterConfig::Validate() const {
  const perception::HsvThresholds& t = options.thresholds;
  CheckRange("hsv.h_min", t.h_min, 0, 179);
  CheckRange("hsv.h_max", t.h_max, 0, 179);
  CheckRange("hsv.s_min", t.s_min, 0, 255);
  CheckRange("hsv.s_max", t.s_max, t.s_min, 255);
  CheckRange("hsv.v_min", t.v_min, 0, 255);
  CheckRange("hsv.v_max", t.v_max, t.v_min, 255);
  CheckRange("open_px", options.open_px, 0, 31);
  CheckRange("close_px", options.close_px, 0, 31);
  CheckRange("min_depth", options.min_depth, 0.0, 20.0);
  CheckRange("max_depth", options.max_depth, options.min_depth, 20.0);
  CheckRange("voxel_leaf", options.filter.voxel_leaf, 0.0, 0.1);
  CheckRange("outlier_window_px", options.filter.outlier_window_px, 1, 4);
  const int w = 2 * options.filter.outlier_window_px + 1;
  CheckRange("outlier_neighbours", options.filter.outlier_neighbours, 0, w * w - 1);
  CheckRange("outlier_std_ratio", options.filter.outlier_std_ratio, 0.1, 10.0);
  CheckRange("pcd_every", pcd_every, 1, 1000000);
}

void WriteHsvThresholds(const std::string& path, const perception::HsvThresholds& t) {
  YAML::Node root;
  if (std::filesystem::exists(path)) {
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw ConfigError("hsv", "cannot read " + path + ": " + e.what());
    }
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  YAML::Node hsv;
  hsv["h_min"] = t.h_min;
  hsv["h_max"] = t.h_max;
  hsv["s_min"] = t.s_min;
  hsv["s_max"] = t.s_max;
  hsv["v_min"] = t.v_min;
  hsv["v_max"] = t.v_max;
  hsv.SetStyle(YAML::EmitterStyle::Flow);
  root["hsv"] = hsv;
  std::ofstream out(path);
  out << root << "\n";
  if (!out) throw ConfigError("hsv", "cannot write " + path);
}

}  // namespace femservo
