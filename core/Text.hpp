#pragma once
// Small text helpers the readers of user files share (profiles, class maps, vehicle
// profiles, units, format names).
#include <string>

namespace heatcover {

// s without leading and trailing white space.
std::string trim(const std::string& s);
// s in lower case (ASCII).
std::string lower(std::string s);
// The current time as ISO 8601 UTC text, e.g. 2026-12-16T20:25:00Z.
std::string utc_timestamp_now();

}  // namespace heatcover
