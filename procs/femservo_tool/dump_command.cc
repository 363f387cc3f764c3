// femservo dump: a log decoded to text or CSV, field by field, through the
// wire layout generated from lcmtypes/*.lcm (the same check receivers apply).
#include <cinttypes>
#include <cstdio>
#include <map>
#include <regex>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "procs/femservo_tool/commands.h"
#include "procs/runtime/wire_schema.h"

namespace femservo::tool {
namespace {

std::string Format(const wire::WalkValue& v) {
  char buf[64];
  switch (v.kind) {
    case wire::Kind::kString: return "\"" + v.s + "\"";
    case wire::Kind::kFloat:
    case wire::Kind::kDouble: std::snprintf(buf, sizeof(buf), "%.9g", v.d); return buf;
    case wire::Kind::kBool: return v.i ? "true" : "false";
    default: std::snprintf(buf, sizeof(buf), "%" PRId64, v.i); return buf;
  }
}

/// Flattens one message into (column, value); arrays longer than `max_array`
/// are cut (text) or left to their length field (CSV).
std::vector<std::pair<std::string, std::string>> Flatten(const wire::TypeSchema& type, const lcm::LogEvent& ev,
                                                         int max_array, std::string* error) {
  std::vector<std::pair<std::string, std::string>> out;
  std::optional<std::string> err = wire::WalkEncoded(
      type, ev.data, ev.datalen, [&](const wire::WalkValue& v, int64_t index, int64_t size) {
        if (index < 0) {
          out.emplace_back(v.path, Format(v));
        } else if (size <= max_array) {
          out.emplace_back(v.path, Format(v));
        } else if (index == 0) {
          out.emplace_back(v.path.substr(0, v.path.rfind('[')) + "[...]", "(" + std::to_string(size) + " values)");
        }
        return true;
      });
  if (err) *error = *err;
  return out;
}

std::string CsvQuote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

int Run(const std::string& path, const std::string& channel_re, bool csv, int max_array) {
  lcm::LogFile log(path, "r");
  if (!log.good()) {
    std::fprintf(stderr, "femservo dump: cannot read %s\n", path.c_str());
    return 2;
  }
  const std::regex re(channel_re.empty() ? ".*" : channel_re);
  std::map<std::string, std::vector<std::string>> headers;  // per channel, for CSV
  int64_t unknown = 0;
  int64_t bad = 0;
  for (const lcm::LogEvent* ev = log.readNextEvent(); ev != nullptr; ev = log.readNextEvent()) {
    if (!std::regex_match(ev->channel, re)) continue;
    const std::optional<uint64_t> fp = wire::ReadFingerprint(ev->data, ev->datalen);
    const wire::TypeSchema* type = fp ? wire::FindTypeByFingerprint(*fp) : nullptr;
    if (type == nullptr) {
      ++unknown;
      if (!csv) std::printf("%" PRId64 " %s <unknown type, %d bytes>\n", ev->timestamp, ev->channel.c_str(), ev->datalen);
      continue;
    }
    std::string error;
    const auto fields = Flatten(*type, *ev, max_array, &error);
    if (!error.empty()) {
      ++bad;
      if (!csv) std::printf("%" PRId64 " %s %s <invalid: %s>\n", ev->timestamp, ev->channel.c_str(), type->name.c_str(), error.c_str());
      continue;
    }
    if (!csv) {
      std::printf("%" PRId64 " %s %s", ev->timestamp, ev->channel.c_str(), type->name.c_str());
      for (const auto& [k, v] : fields) std::printf(" %s=%s", k.c_str(), v.c_str());
      std::printf("\n");
      continue;
    }
    std::vector<std::string>& header = headers[ev->channel];
    if (header.empty()) {
      header.push_back("log_utime");
      header.push_back("channel");
      for (const auto& kv : fields) header.push_back(kv.first);
      std::string line;
      for (const std::string& h : header) line += (line.empty() ? "" : ",") + CsvQuote(h);
      std::printf("%s\n", line.c_str());
    }
    std::map<std::string, std::string> by_name(fields.begin(), fields.end());
    std::string line = std::to_string(ev->timestamp) + "," + CsvQuote(ev->channel);
    for (size_t i = 2; i < header.size(); ++i) line += "," + CsvQuote(by_name[header[i]]);
    std::printf("%s\n", line.c_str());
  }
  if (unknown + bad > 0) {
    std::fprintf(stderr, "femservo dump: %" PRId64 " messages of unknown type, %" PRId64 " invalid\n", unknown, bad);
  }
  return 0;
}

}  // namespace

void AddDumpCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("dump", "decode a log to text (one line per message) or CSV");
  auto log = std::make_shared<std::string>();
  auto channel = std::make_shared<std::string>();
  auto csv = std::make_shared<bool>(false);
  auto max_array = std::make_shared<int>(16);
  cmd->add_option("LOG", *log, "the .lcmlog file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--channel", *channel, "regular expression of channels to dump (default all)");
  cmd->add_flag("--csv", *csv, "CSV: a header row per channel, then one row per message");
  cmd->add_option("--max-array", *max_array, "arrays longer than this are summarised (default 16)");
  cmd->callback([=] { *rc = Run(*log, *channel, *csv, *max_array); });
}

}  // namespace femservo::tool
