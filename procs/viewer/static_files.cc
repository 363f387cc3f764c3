#include "procs/viewer/static_files.h"

#include <sys/stat.h>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace femservo::viewer {
namespace {

constexpr const char* kPackages[] = {"three", "@foxglove/ws-protocol", "eventemitter3", nullptr};

bool IsFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool Read(const std::string& path, std::string* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::ostringstream s;
  s << f.rdbuf();
  *out = s.str();
  return true;
}

bool Safe(const std::string& rest) {
  if (rest.empty() || rest.find("..") != std::string::npos || rest.find("//") != std::string::npos) return false;
  for (char c : rest) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' ||
                    c == '_' || c == '-' || c == '.' || c == '@';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

const char* const* StaticFiles::Packages() { return kPackages; }

std::string ContentType(const std::string& name) {
  auto ends = [&](const char* ext) {
    const std::string e(ext);
    return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js") || ends(".mjs")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css";
  if (ends(".json") || ends(".map")) return "application/json";
  if (ends(".png")) return "image/png";
  if (ends(".svg")) return "image/svg+xml";
  return "application/octet-stream";
}

StaticFiles::StaticFiles(std::string web_root, std::string modules_dir)
    : web_root_(std::move(web_root)), modules_dir_(std::move(modules_dir)) {
  if (!IsFile(web_root_ + "/index.html")) {
    throw std::runtime_error("web_root " + web_root_ + " has no index.html");
  }
  for (const char* const* p = kPackages; *p != nullptr; ++p) {
    if (!IsFile(modules_dir_ + "/" + *p + "/package.json")) {
      throw std::runtime_error("modules_dir " + modules_dir_ + " has no npm package '" + *p +
                               "' (run scripts/install-deps, which installs the page's packages)");
    }
  }
}

bool StaticFiles::Get(const std::string& path, HttpFile* out) const {
  std::string file;
  if (path == "/" || path == "/index.html") {
    file = web_root_ + "/index.html";
  } else if (path.rfind("/vendor/", 0) == 0) {
    const std::string rest = path.substr(8);
    if (!Safe(rest)) return false;
    bool allowed = false;
    for (const char* const* p = kPackages; *p != nullptr; ++p) {
      if (rest.rfind(std::string(*p) + "/", 0) == 0) allowed = true;
    }
    if (!allowed) return false;
    file = modules_dir_ + "/" + rest;
    if (!IsFile(file) && IsFile(file + ".js")) file += ".js";
  } else {
    const std::string name = path.substr(1);
    if (!Safe(name) || name.find('/') != std::string::npos) return false;
    file = web_root_ + "/" + name;
  }
  if (!IsFile(file) || !Read(file, &out->body)) return false;
  out->content_type = ContentType(file);
  return true;
}

}  // namespace femservo::viewer
