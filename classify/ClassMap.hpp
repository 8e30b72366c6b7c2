#pragma once
// --class-map MAP.csv: source attribute values -> classes, so that OSM-style or national
// mapping layers become training labels without editing them. A CSV table with the header
// `field,value,class`, one rule a line; `#` comments and blank lines are skipped:
//
//   field,value,class
//   building,*,building        # any non-empty building=... (OSM building=yes, house, ...)
//   highway,footway,-          # '-' = ignore these features
//   highway,*,road
//   natural,water,water
//
// A feature takes the class of the FIRST rule whose field it has and whose value matches:
// `*` matches any non-empty value, anything else the exact value (case-insensitive, trimmed).
// Features that match no rule are ignored (counted like features without a class).
#include <string>
#include <vector>

#include "classify/HeatProfile.hpp"

namespace heatcover::classify {

struct ClassMapRule {
  std::string field;   // attribute name (matched case-insensitively, as OGR does)
  std::string value;   // lower-case value, or "*" for any non-empty value
  std::string cls;     // lower-case class name, or "-" to ignore the feature
  int line = 0;        // line of the rule in the map file
};

struct ClassMap {
  std::string path;
  std::vector<ClassMapRule> rules;
  bool empty() const { return rules.empty(); }
  // The first rule matching a feature whose value of rules[i].field is value_of(i) (nullptr
  // when the feature has no such field or it is null); nullptr when no rule matches.
  template <class ValueOf>
  const ClassMapRule* match(ValueOf&& value_of) const;
};

// Parses the map text. Throws Error(Data) "line N: ..." naming `path` for a missing header,
// a row that is not three values, an empty field/value/class, or a rule that repeats an
// earlier (field, value) pair (it could never match). Classes are checked by check_class_map.
ClassMap parse_class_map_csv(const std::string& text, const std::string& path);
// Reads and parses MAP.csv (Error(Input) when unreadable, Error(Data) when binary or bad).
ClassMap load_class_map(const std::string& path);
// Throws Error(Data) naming the map file and line when a rule's class is not in the profile.
void check_class_map(const ClassMap& map, const HeatProfile& profile);

// Lower-cases and trims a source value as the rules store them.
std::string class_map_key(const std::string& value);

template <class ValueOf>
const ClassMapRule* ClassMap::match(ValueOf&& value_of) const {
  for (size_t i = 0; i < rules.size(); ++i) {
    const ClassMapRule& r = rules[i];
    const char* v = value_of(i);
    if (!v) continue;
    const std::string key = class_map_key(v);
    if (key.empty()) continue;
    if (r.value == "*" || r.value == key) return &r;
  }
  return nullptr;
}

}  // namespace heatcover::classify
