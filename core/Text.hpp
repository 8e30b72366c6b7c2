#pragma once
// Small text helpers the readers of user files share (profiles, class maps, vehicle
// profiles, units, format names).
#include <string>

namespace heatcover {

// s without leading and trailing white space.
std::string trim(const std::string& s);
// s in lower case (ASCII).
std::string lower(std::string s);

}  // namespace heatcover
