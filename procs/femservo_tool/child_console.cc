#include "procs/femservo_tool/child_console.h"

#include <algorithm>
#include <deque>
#include <fstream>

#include <sys/stat.h>

namespace femservo::tool {

ChildConsole::ChildConsole(Sink sink, double lines_per_second, double burst)
    : sink_(std::move(sink)), rate_(lines_per_second), burst_(burst) {}

void ChildConsole::Follow(const std::string& name, const std::string& path) {
  Followed f;
  f.path = path;
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) f.offset = st.st_size;
  f.tokens = burst_;
  followed_[name] = f;
}

void ChildConsole::Print(const std::string& name, Followed& f, const std::string& line, double now) {
  if (f.last >= 0.0) f.tokens = std::min(burst_, f.tokens + rate_ * (now - f.last));
  f.last = now;
  if (f.tokens < 1.0) {
    ++f.suppressed;
    return;
  }
  if (f.suppressed > 0) {
    sink_("[" + name + "] (" + std::to_string(f.suppressed) + " lines not shown: see " + f.path + ")\n");
    f.suppressed = 0;
  }
  f.tokens -= 1.0;
  sink_("[" + name + "] " + line + "\n");
}

void ChildConsole::Poll(double now) {
  for (auto& [name, f] : followed_) {
    std::ifstream in(f.path, std::ios::binary);
    if (!in) continue;
    in.seekg(0, std::ios::end);
    const int64_t size = static_cast<int64_t>(in.tellg());
    if (size < f.offset) f.offset = 0;  // truncated or replaced
    if (size == f.offset) continue;
    // At most 1 MB a poll: a child writing faster is shown in part, its file holds all.
    const int64_t take = std::min<int64_t>(size - f.offset, 1 << 20);
    std::string chunk(static_cast<size_t>(take), '\0');
    in.seekg(f.offset);
    in.read(&chunk[0], take);
    f.offset += take;
    f.partial += chunk;
    size_t start = 0;
    for (size_t nl; (nl = f.partial.find('\n', start)) != std::string::npos; start = nl + 1) {
      Print(name, f, f.partial.substr(start, nl - start), now);
    }
    f.partial.erase(0, start);
    if (f.partial.size() > 4096) {  // no newline for 4 KB: show it as a line
      Print(name, f, f.partial.substr(0, 4096), now);
      f.partial.clear();
    }
  }
}

std::string ChildConsole::Tail(const std::string& name, size_t max_lines) const {
  auto it = followed_.find(name);
  if (it == followed_.end()) return "";
  std::ifstream in(it->second.path);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line.size() > 2000 ? line.substr(0, 2000) + "..." : line);
    if (lines.size() > max_lines) lines.pop_front();
  }
  std::string out;
  for (const std::string& l : lines) out += "  [" + name + "] " + l + "\n";
  return out;
}

}  // namespace femservo::tool
