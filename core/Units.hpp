#pragma once
// Parsing of the quantities users type: lengths ("40m", "10.8km", "40"), durations
// ("25min", "90s", "1h30min"), budgets (a length or a duration), coordinates.
// Plain numbers are metres and seconds. Every parser throws heatcover::Error
// (ExitCode::Usage) naming the option and the text it could not read.
#include <string>
#include <utility>

namespace heatcover {

// "40", "40m", "0.5 km", "4000cm", "150ft" -> metres. Rejects NaN/inf/trailing junk.
double parse_length_m(const std::string& text, const std::string& option = "length");

// "90", "90s", "25min", "1.5h", "1h30min" -> seconds.
double parse_duration_s(const std::string& text, const std::string& option = "duration");

// An endurance is a distance or a flight time; which one is decided by the unit.
struct Budget {
  enum class Kind { Length, Duration };
  Kind kind = Kind::Length;
  double value = 0;  // metres or seconds
};
Budget parse_budget(const std::string& text, const std::string& option = "endurance");

// "12.5 m/s", "15", "54km/h" -> metres per second.
double parse_speed_mps(const std::string& text, const std::string& option = "speed");

// "lon,lat" (WGS84 degrees, range-checked) -> {lon, lat}.
std::pair<double, double> parse_lonlat(const std::string& text, const std::string& option = "launch");

// "row,col" (non-negative integers) -> {row, col}.
std::pair<int, int> parse_rowcol(const std::string& text, const std::string& option = "start-cell");

// A strict double: the whole string must be a finite number.
double parse_number(const std::string& text, const std::string& option);

// Human-readable formatting used in logs: 10800 -> "10.8 km", 1500 s -> "25 min".
std::string format_length(double metres);
std::string format_duration(double seconds);

}  // namespace heatcover
