#pragma once
/// @file
/// The files the viewer serves over HTTP: its page (web_root) and the npm
/// packages the page imports (modules_dir, under /vendor/), nothing else.

#include <string>

#include "procs/viewer/foxglove_server.h"

namespace femservo::viewer {

class StaticFiles {
 public:
  /// Throws std::runtime_error naming the folder when `web_root` has no
  /// index.html, or `modules_dir` lacks one of the packages the page needs
  /// (the message says to run scripts/install-deps).
  StaticFiles(std::string web_root, std::string modules_dir);

  /// `path` of a request: "/" is index.html; "/<file>" a file of web_root;
  /// "/vendor/<package>/<path>" a file of an allowed package (an import
  /// without its ".js", as the packages' ES modules write them, finds the
  /// file with it). Anything else, or with "..", is not found (false).
  bool Get(const std::string& path, HttpFile* out) const;

  /// The npm packages the page loads.
  static const char* const* Packages();

 private:
  std::string web_root_;
  std::string modules_dir_;
};

/// The content type of a file name ("text/javascript" for .js, ...).
std::string ContentType(const std::string& name);

}  // namespace femservo::viewer
