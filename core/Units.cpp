#include "core/Units.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/Error.hpp"
#include "core/Text.hpp"

namespace heatcover {
namespace {

struct UnitScale {
  const char* name;
  double factor;
};

// Named "options" under any command: the message is about the command line, whichever
// stage reads the value.
[[noreturn]] void bad(const std::string& option, const std::string& text, const std::string& why) {
  fail(ExitCode::Usage, "options", "", "--" + option + " '" + text + "': " + why);
}



// Reads "<number><unit>" pairs ("1h30min" gives two). Each number must be followed
// by a known unit except when the string is a single bare number.
double parse_quantity(const std::string& text, const std::string& option,
                      const std::vector<UnitScale>& units, const std::string& unit_list) {
  const std::string s = lower(trim(text));
  if (s.empty()) bad(option, text, "empty value");
  double total = 0;
  size_t pos = 0;
  int parts = 0;
  while (pos < s.size()) {
    while (pos < s.size() && s[pos] == ' ') ++pos;
    const char* begin = s.c_str() + pos;
    char* end = nullptr;
    // strtod accepts "inf"/"nan"/hex; refuse those explicitly.
    if (!(std::isdigit(static_cast<unsigned char>(*begin)) || *begin == '.' || *begin == '-' ||
          *begin == '+'))
      bad(option, text, "expected a number" + unit_list);
    const double v = std::strtod(begin, &end);
    if (end == begin || !std::isfinite(v)) bad(option, text, "not a number");
    pos = static_cast<size_t>(end - s.c_str());
    while (pos < s.size() && s[pos] == ' ') ++pos;
    size_t ustart = pos;
    while (pos < s.size() && (std::isalpha(static_cast<unsigned char>(s[pos])) || s[pos] == '/'))
      ++pos;
    const std::string unit = s.substr(ustart, pos - ustart);
    double factor = 0;
    if (unit.empty()) {
      if (parts > 0 || pos < s.size()) bad(option, text, "missing unit" + unit_list);
      factor = 1;  // bare number: base unit
    } else {
      for (const auto& u : units)
        if (unit == u.name) factor = u.factor;
      if (factor == 0) bad(option, text, "unknown unit '" + unit + "'" + unit_list);
    }
    total += v * factor;
    ++parts;
  }
  if (!std::isfinite(total)) bad(option, text, "out of range");
  return total;
}

}  // namespace

double parse_number(const std::string& text, const std::string& option) {
  const std::string s = trim(text);
  if (s.empty()) bad(option, text, "empty value");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) bad(option, text, "not a number");
  return v;
}

double parse_length_m(const std::string& text, const std::string& option) {
  static const std::vector<UnitScale> units = {
      {"m", 1}, {"km", 1000}, {"cm", 0.01}, {"mm", 0.001}, {"ft", 0.3048}, {"mi", 1609.344},
      {"nmi", 1852}};
  return parse_quantity(text, option, units, " (units: m, km, cm, ft, mi, nmi)");
}

double parse_duration_s(const std::string& text, const std::string& option) {
  static const std::vector<UnitScale> units = {
      {"s", 1}, {"sec", 1}, {"min", 60}, {"h", 3600}, {"hr", 3600}, {"ms", 0.001}};
  return parse_quantity(text, option, units, " (units: s, min, h)");
}

Budget parse_budget(const std::string& text, const std::string& option) {
  const std::string s = lower(trim(text));
  // A duration unit anywhere decides the kind; otherwise it is a length.
  auto ends_with_time_unit = [&]() {
    size_t i = s.size();
    while (i > 0 && std::isalpha(static_cast<unsigned char>(s[i - 1]))) --i;
    const std::string unit = s.substr(i);
    return unit == "s" || unit == "sec" || unit == "min" || unit == "h" || unit == "hr" ||
           unit == "ms";
  };
  Budget b;
  if (ends_with_time_unit()) {
    b.kind = Budget::Kind::Duration;
    b.value = parse_duration_s(text, option);
  } else {
    b.kind = Budget::Kind::Length;
    b.value = parse_length_m(text, option);
  }
  return b;
}

double parse_speed_mps(const std::string& text, const std::string& option) {
  static const std::vector<UnitScale> units = {
      {"m/s", 1}, {"mps", 1}, {"km/h", 1 / 3.6}, {"kmh", 1 / 3.6}, {"kn", 0.514444},
      {"kt", 0.514444}, {"mph", 0.44704}};
  return parse_quantity(text, option, units, " (units: m/s, km/h, kn, mph)");
}

std::pair<double, double> parse_lonlat(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) bad(option, text, "expected lon,lat");
  const double lon = parse_number(text.substr(0, comma), option);
  const double lat = parse_number(text.substr(comma + 1), option);
  if (lon < -180 || lon > 180) bad(option, text, "longitude outside [-180, 180]");
  if (lat < -90 || lat > 90) bad(option, text, "latitude outside [-90, 90]");
  return {lon, lat};
}

std::pair<int, int> parse_rowcol(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) bad(option, text, "expected row,col");
  const double r = parse_number(text.substr(0, comma), option);
  const double c = parse_number(text.substr(comma + 1), option);
  if (r < 0 || c < 0 || r != std::floor(r) || c != std::floor(c) || r > 1e9 || c > 1e9)
    bad(option, text, "row and col must be non-negative integers");
  return {static_cast<int>(r), static_cast<int>(c)};
}

std::string format_length(double metres) {
  char buf[64];
  if (std::fabs(metres) >= 1000)
    std::snprintf(buf, sizeof buf, "%.2f km", metres / 1000);
  else
    std::snprintf(buf, sizeof buf, "%.0f m", metres);
  return buf;
}

std::string format_duration(double seconds) {
  char buf[64];
  if (seconds >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dmin", static_cast<int>(seconds / 3600),
                  static_cast<int>(std::fmod(seconds, 3600) / 60));
  else if (seconds >= 60)
    std::snprintf(buf, sizeof buf, "%.1f min", seconds / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  return buf;
}

}  // namespace heatcover
