#pragma once
/// @file
/// Which channels `femservo replay` plays.

#include <string>

namespace femservo::tool {

/// The lcm-logplayer -e expression (GLib, PCRE) that plays the channels
/// matching `channels` ("" = all), whole names only, less the command
/// channels (channels::kCommandChannels) unless `commands`.
std::string ReplayChannelRegex(const std::string& channels, bool commands);

}  // namespace femservo::tool
