#include "classify/HeatProfile.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"
#include "core/Units.hpp"

namespace heatcover::classify {
namespace {

// The built-in tables, identical to classify/profiles/<name>.csv (docs/heat-profiles.md
// explains the values; ProfileTest checks that these copies equal the shipped files).
const char* const kFireCsv =
    "class,heat\n"
    "building,1.0\n"
    "road,0.8\n"
    "bare,0.6\n"
    "grass,0.6\n"
    "tree,0.4\n"
    "water,0.2\n";

const char* const kFloodCsv =
    "class,heat\n"
    "building,1.0\n"
    "water,0.8\n"
    "road,0.7\n"
    "bare,0.5\n"
    "grass,0.4\n"
    "tree,0.3\n";

const char* const kEarthquakeCsv =
    "class,heat\n"
    "building,1.0\n"
    "road,0.7\n"
    "bare,0.5\n"
    "grass,0.3\n"
    "tree,0.2\n"
    "water,0.2\n";

// Damage (docs/damage.md): people are under collapsed buildings far more than beside damaged
// ones, and beside damaged ones more than intact ones; an ungraded building counts as intact.
const char* const kDamageCsv =
    "class,heat\n"
    "collapsed,1.0\n"
    "damaged,0.8\n"
    "intact,0.6\n"
    "building,0.6\n"
    "road,0.4\n"
    "bare,0.4\n"
    "open,0.3\n"
    "grass,0.3\n"
    "tree,0.2\n"
    "water,0.1\n";

const char* const kWorldCoverCsv =
    "code,heat,name\n"
    "10,0.4,tree\n"
    "20,0.5,shrub\n"
    "30,0.6,grass\n"
    "40,0.6,crop\n"
    "50,1.0,built-up\n"
    "60,0.6,bare\n"
    "70,0.2,snow\n"
    "80,0.2,water\n"
    "90,0.3,wetland\n"
    "95,0.3,mangrove\n"
    "100,0.4,moss\n";



std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

// Rows of a small CSV table with comments and blank lines removed; line numbers kept.
std::vector<std::pair<int, std::vector<std::string>>> csv_rows(const std::string& text) {
  std::vector<std::pair<int, std::vector<std::string>>> rows;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line = line.substr(3);  // UTF-8 BOM
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    rows.emplace_back(number, split_csv(t));
  }
  return rows;
}

double parse_heat(const std::string& text, const std::string& path,
                  int line) {
  double h = 0;
  try {
    h = parse_number(text, "heat");
  } catch (const Error&) {
    fail(ExitCode::Data, path,
         "line " + std::to_string(line) + ": heat '" + text + "' is not a number");
  }
  if (h < 0 || h > 1)
    fail(ExitCode::Data, path,
         "line " + std::to_string(line) + ": heat " + text + " is outside [0, 1]");
  return h;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(ExitCode::Input, path, "cannot open the table file");
  std::ostringstream s;
  s << in.rdbuf();
  // A NUL byte never occurs in a CSV table: say "binary" instead of quoting garbage.
  if (s.str().find('\0') != std::string::npos)
    fail(ExitCode::Data, path, "is a binary file, not a CSV table (class,heat or code,heat[,name])");
  return s.str();
}

bool looks_like_file(const std::string& spec) {
  return spec.find('/') != std::string::npos || spec.find('.') != std::string::npos;
}

}  // namespace

int HeatProfile::index_of(const std::string& class_name) const {
  const std::string key = lower(trim(class_name));
  for (size_t i = 0; i < entries.size(); ++i)
    if (entries[i].name == key) return int(i);
  return -1;
}

std::vector<std::string> HeatProfile::class_names() const {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.name);
  return out;
}

std::string HeatProfile::known_classes() const {
  std::string out;
  for (const auto& e : entries) out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

std::vector<std::string> builtin_profile_names() { return {"fire", "flood", "earthquake", "damage"}; }

std::string builtin_profile_csv(const std::string& name) {
  if (name == "fire") return kFireCsv;
  if (name == "flood") return kFloodCsv;
  if (name == "earthquake") return kEarthquakeCsv;
  if (name == "damage") return kDamageCsv;
  return "";
}

std::string builtin_table_csv(const std::string& name) {
  if (name == "worldcover") return kWorldCoverCsv;
  return "";
}

HeatProfile parse_profile_csv(const std::string& text, const std::string& name) {
  const DefaultStage stage("classify");
  HeatProfile p;
  p.name = name;
  bool first = true;
  for (const auto& [line, cells] : csv_rows(text)) {
    if (first && cells.size() >= 2 && lower(cells[0]) == "class" && lower(cells[1]) == "heat") {
      first = false;
      continue;
    }
    first = false;
    if (cells.size() != 2 || cells[0].empty())
      fail(ExitCode::Data, name,
           "line " + std::to_string(line) + ": expected 'class,heat'");
    ProfileEntry e{lower(cells[0]), parse_heat(cells[1], name, line)};
    if (p.index_of(e.name) >= 0)
      fail(ExitCode::Data, name,
           "line " + std::to_string(line) + ": class '" + e.name + "' appears twice");
    p.entries.push_back(e);
  }
  if (p.entries.empty()) fail(ExitCode::Data, name, "the heat profile has no classes");
  if (p.entries.size() > 254)
    fail(ExitCode::Data, name, "more than 254 classes (the class band holds 0..254)");
  return p;
}

HeatProfile load_profile(const std::string& spec) {
  const DefaultStage stage("classify");
  const std::string builtin = builtin_profile_csv(spec);
  if (!builtin.empty()) return parse_profile_csv(builtin, spec);
  if (!looks_like_file(spec))
    fail(ExitCode::Usage, "",
         "--profile '" + spec + "' is neither a built-in profile (fire, flood, earthquake, damage) nor a .csv file");
  return parse_profile_csv(read_text_file(spec), spec);
}

int LandCoverTable::index_of(int code) const {
  for (size_t i = 0; i < classes.size(); ++i)
    if (classes[i].code == code) return int(i);
  return -1;
}

std::string LandCoverTable::known_codes() const {
  std::string out;
  for (const auto& c : classes) out += (out.empty() ? "" : ", ") + std::to_string(c.code);
  return out;
}

LandCoverTable parse_landcover_csv(const std::string& text, const std::string& name) {
  const DefaultStage stage("classify");
  LandCoverTable t;
  t.name = name;
  bool first = true;
  for (const auto& [line, cells] : csv_rows(text)) {
    if (first && !cells.empty() && lower(cells[0]) == "code") {
      first = false;
      continue;
    }
    first = false;
    if (cells.size() < 2 || cells.size() > 3)
      fail(ExitCode::Data, name, "line " + std::to_string(line) + ": expected 'code,heat[,name]'");
    LandCoverClass c;
    try {
      size_t used = 0;
      c.code = std::stoi(cells[0], &used);
      if (used != cells[0].size()) throw std::invalid_argument("junk");
    } catch (const std::exception&) {
      fail(ExitCode::Data, name,
           "line " + std::to_string(line) + ": code '" + cells[0] + "' is not an integer");
    }
    c.heat = parse_heat(cells[1], name, line);
    c.name = cells.size() == 3 && !cells[2].empty() ? cells[2] : "code_" + std::to_string(c.code);
    if (t.index_of(c.code) >= 0)
      fail(ExitCode::Data, name,
           "line " + std::to_string(line) + ": code " + cells[0] + " appears twice");
    t.classes.push_back(c);
  }
  if (t.classes.empty()) fail(ExitCode::Data, name, "the land-cover table has no rows");
  if (t.classes.size() > 254)
    fail(ExitCode::Data, name, "more than 254 classes (the class band holds 0..254)");
  return t;
}

LandCoverTable load_landcover_table(const std::string& spec) {
  const DefaultStage stage("classify");
  const std::string builtin = builtin_table_csv(spec);
  if (!builtin.empty()) return parse_landcover_csv(builtin, spec);
  if (!looks_like_file(spec))
    fail(ExitCode::Usage, "", "--table '" + spec + "' is neither 'worldcover' nor a .csv file");
  return parse_landcover_csv(read_text_file(spec), spec);
}

}  // namespace heatcover::classify
