#include "procs/runtime/lcm_url.h"

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace femservo {
namespace {

struct SplitUrl {
  std::string base;                  // provider://address
  std::vector<std::pair<std::string, std::string>> options;
};

SplitUrl Split(const std::string& url) {
  SplitUrl out;
  const size_t q = url.find('?');
  out.base = url.substr(0, q);
  if (q == std::string::npos) return out;
  std::string rest = url.substr(q + 1);
  size_t start = 0;
  while (start <= rest.size()) {
    size_t amp = rest.find('&', start);
    if (amp == std::string::npos) amp = rest.size();
    const std::string kv = rest.substr(start, amp - start);
    if (!kv.empty()) {
      const size_t eq = kv.find('=');
      out.options.emplace_back(kv.substr(0, eq), eq == std::string::npos ? "" : kv.substr(eq + 1));
    }
    start = amp + 1;
  }
  return out;
}

std::string Join(const SplitUrl& u) {
  std::string s = u.base;
  for (size_t i = 0; i < u.options.size(); ++i) {
    s += (i == 0 ? "?" : "&") + u.options[i].first + "=" + u.options[i].second;
  }
  return s;
}

}  // namespace

std::string ResolveLcmUrl(const std::string& cli) {
  if (!cli.empty()) return cli;
  const char* env = std::getenv("LCM_DEFAULT_URL");
  if (env != nullptr && env[0] != '\0') return env;
  return kDefaultLcmUrl;
}

std::string WithUrlOption(const std::string& url, const std::string& key, const std::string& value) {
  SplitUrl u = Split(url);
  for (auto& kv : u.options) {
    if (kv.first == key) {
      kv.second = value;
      return Join(u);
    }
  }
  u.options.emplace_back(key, value);
  return Join(u);
}

std::string UrlOption(const std::string& url, const std::string& key) {
  for (const auto& kv : Split(url).options) {
    if (kv.first == key) return kv.second;
  }
  return "";
}

std::string ImageLcmUrl(const std::string& url) {
  if (url.rfind("udpm://", 0) != 0) return url;
  SplitUrl u = Split(url);
  const size_t colon = u.base.rfind(':');
  if (colon != std::string::npos && colon > 6) {
    const int port = std::atoi(u.base.c_str() + colon + 1);
    if (port > 0 && port < 65535) u.base = u.base.substr(0, colon + 1) + std::to_string(port + 1);
  }
  return ProcessLcmUrl(WithUrlOption(Join(u), "ttl", "0"));
}

std::string ProcessLcmUrl(const std::string& url) {
  if (url.rfind("udpm://", 0) != 0) return url;
  const std::string buf = UrlOption(url, "recv_buf_size");
  if (!buf.empty() && std::atol(buf.c_str()) >= kImageRecvBufSize) return url;
  return WithUrlOption(url, "recv_buf_size", std::to_string(kImageRecvBufSize));
}

}  // namespace femservo
