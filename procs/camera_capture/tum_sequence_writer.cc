#include "procs/camera_capture/tum_sequence_writer.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "procs/runtime/config_archive.h"

namespace femservo {
namespace {

void MakeDir(const std::string& path) {
  if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) {
    throw SequenceError(path + ": cannot be created: " + std::strerror(errno));
  }
}

std::FILE* Open(const std::string& path, const char* header) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw SequenceError(path + ": cannot be written: " + std::strerror(errno));
  std::fputs(header, f);
  return f;
}

bool SameCamera(const SequenceCamera& c, const perception::RgbdImage& img) {
  return c.intrinsics == img.intrinsics && c.depth_scale == img.depth_scale;
}

}  // namespace

TumSequenceWriter::TumSequenceWriter(const std::string& dir) : dir_(dir) {
  MakeDir(dir);
  if (std::ifstream(dir + "/rgb.txt")) throw SequenceError(dir + ": holds a sequence already (rgb.txt)");
  MakeDir(dir + "/rgb");
  MakeDir(dir + "/depth");
  rgb_txt_ = Open(dir + "/rgb.txt", "# color images (femservo export-frames)\n# timestamp filename\n");
  depth_txt_ = Open(dir + "/depth.txt",
                    "# depth images, 16-bit, units of camera.yaml's depth_scale\n"
                    "# timestamp filename\n");
  associations_ = Open(dir + "/associations.txt", "# timestamp rgb timestamp depth\n");
}

TumSequenceWriter::~TumSequenceWriter() {
  try {
    Finish();
  } catch (const SequenceError&) {  // the caller that wanted to know called Finish()
  }
}

void TumSequenceWriter::Write(const perception::RgbdImage& img) {
  if (finished_) throw SequenceError(dir_ + ": the sequence is finished");
  if (camera_ && !SameCamera(*camera_, img)) {
    throw SequenceError("frame " + FormatStamp(img.utime) +
                        " is from another camera (intrinsics or depth_scale) than the first: a sequence has one");
  }
  if (frames_ > 0 && img.utime <= last_utime_) {
    throw SequenceError("frame " + FormatStamp(img.utime) + " is not after the last (" + FormatStamp(last_utime_) +
                        ")");
  }
  const std::string stamp = FormatStamp(img.utime);
  const std::string rgb = "rgb/" + stamp + ".png", depth = "depth/" + stamp + ".png";
  cv::Mat bgr;
  cv::cvtColor(img.color, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(dir_ + "/" + rgb, bgr) || !cv::imwrite(dir_ + "/" + depth, img.depth)) {
    throw SequenceError(dir_ + "/" + rgb + ": cannot be written");
  }
  if (!camera_) {
    camera_ = std::make_unique<SequenceCamera>();
    camera_->intrinsics = img.intrinsics;
    camera_->depth_scale = img.depth_scale;
  }
  std::fprintf(rgb_txt_, "%s %s\n", stamp.c_str(), rgb.c_str());
  std::fprintf(depth_txt_, "%s %s\n", stamp.c_str(), depth.c_str());
  std::fprintf(associations_, "%s %s %s %s\n", stamp.c_str(), rgb.c_str(), stamp.c_str(), depth.c_str());
  last_utime_ = img.utime;
  ++frames_;
}

void TumSequenceWriter::Finish() {
  if (finished_) return;
  finished_ = true;
  bool ok = true;
  for (std::FILE* f : {rgb_txt_, depth_txt_, associations_}) ok = std::fclose(f) == 0 && ok;
  if (camera_) {
    std::ofstream yaml(dir_ + "/camera.yaml");
    yaml << PrintConfig(*camera_, "the colour camera of this sequence (femservo export-frames)");
    ok = ok && yaml.good();
  }
  if (!ok) throw SequenceError(dir_ + ": writing the sequence failed (disk full?)");
}

}  // namespace femservo
