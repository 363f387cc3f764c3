#pragma once
/// @file
/// Which channels `femservo replay` plays.

#include <set>
#include <string>

namespace femservo::tool {

/// The lcm-logplayer -e expression (GLib, PCRE) that plays the channels
/// matching `channels` ("" = all), whole names only, less the command
/// channels (channels::kCommandChannels) unless `commands`, and less `skip`
/// (the channels live processes publish on the URL).
std::string ReplayChannelRegex(const std::string& channels, bool commands, const std::set<std::string>& skip = {});

}  // namespace femservo::tool
