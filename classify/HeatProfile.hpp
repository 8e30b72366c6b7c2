#pragma once
// Class -> heat tables. A heat profile maps class names (what the analyst labels) to heat
// in [0, 1]; a land-cover table maps integer land-cover codes (e.g. ESA WorldCover) to a
// heat and a class name. Both are data: CSV files the user can edit, plus built-in copies
// (classify/profiles/*.csv, embedded here so the binary needs no data files; a test checks
// that the embedded copies equal the shipped files).
#include <string>
#include <vector>

namespace heatcover::classify {

struct ProfileEntry {
  std::string name;  // lowercase class name
  double heat = 0;   // in [0, 1]
};

struct HeatProfile {
  std::string name;  // "fire", "flood", "earthquake", "damage" or the CSV path
  std::vector<ProfileEntry> entries;

  // Index of a class name (case-insensitive), -1 when unknown.
  int index_of(const std::string& class_name) const;
  double heat(int index) const { return entries.at(size_t(index)).heat; }
  std::vector<std::string> class_names() const;
  // "building, road, bare, ..." for error messages.
  std::string known_classes() const;
};

// Names of the built-in profiles ("fire", "flood", "earthquake", "damage").
std::vector<std::string> builtin_profile_names();
// The embedded CSV text of a built-in profile; empty when there is none of that name.
std::string builtin_profile_csv(const std::string& name);

// "fire" | "flood" | "earthquake" | "damage" | FILE.csv. Throws Error(Input) when the file cannot be
// read, Error(Data) on a bad row, a heat outside [0, 1], a duplicate class or an empty table.
HeatProfile load_profile(const std::string& spec);
// Parses "class,heat" rows (a header row "class,heat" is optional; '#' starts a comment).
HeatProfile parse_profile_csv(const std::string& text, const std::string& name);

struct LandCoverClass {
  int code = 0;
  double heat = 0;
  std::string name;  // "code_<n>" when the table has no name column
};

struct LandCoverTable {
  std::string name;
  std::vector<LandCoverClass> classes;
  int index_of(int code) const;  // -1 when the code is not in the table
  std::string known_codes() const;
};

// "worldcover" (ESA WorldCover 10 m codes) or FILE.csv with "code,heat[,name]" rows.
LandCoverTable load_landcover_table(const std::string& spec);
LandCoverTable parse_landcover_csv(const std::string& text, const std::string& name);
std::string builtin_table_csv(const std::string& name);

}  // namespace heatcover::classify
