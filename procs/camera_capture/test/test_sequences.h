#pragma once
// Shared pieces of the files-backend tests: rendered frames and a temporary folder.
#include <cstdlib>
#include <string>
#include <vector>

#include "perception/sample_scenes.h"
#include "perception/sim_camera.h"

namespace femservo::testing {

/// A fresh folder under $TMPDIR, removed with its files by the destructor.
class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + std::string("/femservo_seq_XXXXXX");
    path_ = ::mkdtemp(tmpl.data()) ? tmpl : "";
  }
  ~ScratchDir() {
    if (!path_.empty()) std::system(("rm -rf '" + path_ + "'").c_str());
  }
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

/// `n` frames of the simulated camera (a sphere with tags 0.6 m away,
/// depth noise on), stamped from `utime0` every `period_us`.
inline std::vector<perception::RgbdImage> RenderedFrames(int n, int64_t utime0 = 1'700'000'000'000'000,
                                                         int64_t period_us = 33'333) {
  perception::SimCameraOptions options;
  options.depth_scale = 0.0002;
  perception::SimCamera camera(options);
  const perception::SceneTruth scene = perception::MakeSphereScene(
      {0.01, 0.02, 0.62}, 0.1, {{0, 0, -1}, {0.45, 0, -1}, {-0.45, 0, -1}}, {0, 5, 12}, 0.03, 24, 48);
  std::vector<perception::RgbdImage> frames;
  for (int i = 0; i < n; ++i) frames.push_back(camera.Render(scene, i, utime0 + i * period_us));
  return frames;
}

}  // namespace femservo::testing
