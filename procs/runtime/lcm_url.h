#pragma once
/// @file
/// LCM URLs of a femservo deployment.
///
/// One host (default): udpm://239.255.76.67:7667?ttl=0 — ttl=0 keeps every
/// message on the host. Several hosts: ttl=1 on the lab network.
/// Images (CAMERA_RGBD, 0.6-0.9 MB a frame) travel on their own port with a
/// 4 MB receive buffer: on the shared port with the default 208 KB buffer LCM
/// 1.3.1 loses ~85 % of frames and delays the 1 kHz robot traffic.

#include <string>

namespace femservo {

inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";
inline constexpr int kImageRecvBufSize = 4194304;

/// The URL a process uses: `cli` if given, else $LCM_DEFAULT_URL, else the default.
std::string ResolveLcmUrl(const std::string& cli);

/// The URL for image channels derived from the main URL: for udpm, the next
/// port, recv_buf_size >= 4 MB and ttl=0, so raw RGB-D (~39 MB/s) stays on
/// the camera's host even when the main URL reaches the lab network (ttl
/// only limits what is sent: a process on the host still receives). A
/// deployment whose image readers run elsewhere names its own image URL
/// (`image_lcm_url`, passed as --image-lcm-url). Other providers unchanged.
std::string ImageLcmUrl(const std::string& url);

/// The URL a process opens for its main channels: for udpm, recv_buf_size
/// raised to at least 4 MB. OBJECT_CLOUD and FEM_STATE messages reach
/// 0.1-4 MB; with the default 208 KB buffer LCM drops their fragments
/// without a trace, so they could be neither used nor counted.
std::string ProcessLcmUrl(const std::string& url);
/// `url` with option `key` set to `value` (replaced if present).
std::string WithUrlOption(const std::string& url, const std::string& key, const std::string& value);

/// Value of option `key` in `url`, or "" when absent.
std::string UrlOption(const std::string& url, const std::string& key);

}  // namespace femservo
