#include "tests/viewer/viewer_test_util.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "procs/runtime/clock.h"

namespace femservo::testing {

int FreeTcpPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(a);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    ::close(fd);
    throw std::runtime_error("no free TCP port");
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

nlohmann::json RunNodeScript(const std::string& script, const std::string& args) {
  const std::string cmd = "node " + std::string(FEMSERVO_SOURCE_DIR) + "/tests/viewer/" + script + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run " + cmd);
  std::string out, last;
  char buf[4096];
  while (std::fgets(buf, sizeof(buf), p) != nullptr) {
    out += buf;
    if (buf[0] == '{') last = buf;
  }
  ::pclose(p);
  const nlohmann::json j = nlohmann::json::parse(last, nullptr, false);
  if (last.empty() || j.is_discarded()) {
    throw std::runtime_error(cmd +
                             " printed no JSON line (node and the npm packages come from scripts/install-deps):\n" +
                             out.substr(0, 3000));
  }
  return j;
}

long RssKb(int pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (f >> key) {
    if (key == "VmRSS:") {
      long kb = -1;
      f >> kb;
      return kb;
    }
  }
  return -1;
}

RawWsClient::RawWsClient(int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  // A small receive buffer, so a client that does not read fills up fast.
  const int small = 4096;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) throw std::runtime_error("connect failed");
  const std::string req =
      "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
      "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
  if (::send(fd_, req.data(), req.size(), 0) != static_cast<ssize_t>(req.size()))
    throw std::runtime_error("send failed");
  std::string resp;
  char c;
  while (resp.find("\r\n\r\n") == std::string::npos && ::recv(fd_, &c, 1, 0) == 1) resp += c;
  if (resp.find(" 101 ") == std::string::npos) throw std::runtime_error("handshake refused: " + resp.substr(0, 200));
}

RawWsClient::~RawWsClient() { ::close(fd_); }

void RawWsClient::SendText(const std::string& text) {
  std::string f;
  f.push_back(static_cast<char>(0x81));  // FIN, text
  const uint8_t mask[4] = {0x12, 0x34, 0x56, 0x78};
  if (text.size() < 126) {
    f.push_back(static_cast<char>(0x80 | text.size()));
  } else {
    f.push_back(static_cast<char>(0x80 | 126));
    f.push_back(static_cast<char>(text.size() >> 8));
    f.push_back(static_cast<char>(text.size() & 0xff));
  }
  f.append(reinterpret_cast<const char*>(mask), 4);
  for (size_t i = 0; i < text.size(); ++i) f.push_back(static_cast<char>(text[i] ^ mask[i % 4]));
  ::send(fd_, f.data(), f.size(), 0);
}

SessionPublisher::SessionPublisher(LcmNode& node, const SyntheticSession& session, double rate) {
  const auto period = std::chrono::microseconds(static_cast<int64_t>(1e6 / rate));
  thread_ = std::thread([this, &node, session, period] {
    int64_t i = 0;
    while (!stop_.load()) {
      const int64_t t = WallClock().NowUtime();
      if (i % 30 == 0) node.Publish("TASK", session.Task(t));
      node.Publish("ROBOT_STATE", session.Robot(t, i));
      node.Publish("FEM_STATE", session.FemState(t, i, i % 300 == 0));
      node.Publish("OBJECT_CLOUD", session.Cloud(t, i));
      node.Publish("FEATURE_POINTS", session.Features(t, i));
      node.Publish("DEFORMATION_MODEL", session.Model(t, i));
      node.Publish("CONTROL_STATUS", session.Status(t, i));
      ++i;
      std::this_thread::sleep_for(period);
    }
  });
}

SessionPublisher::~SessionPublisher() {
  stop_.store(true);
  thread_.join();
}

}  // namespace femservo::testing
