#include "classify/ClassMap.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"

namespace heatcover::classify {
namespace {



// One CSV row: commas separate, double quotes protect commas ("a,b"), "" is a quote.
// Returns false on an unterminated quote.
bool split_row(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return !quoted;
}

// Shown in an error message: printable ASCII only, at most 40 characters.
std::string shown(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (out.size() >= 40) {
      out += "...";
      break;
    }
    out += (c >= 0x20 && c < 0x7f) ? char(c) : '?';
  }
  return out;
}

const char* kFormat = "expected 'field,value,class' (e.g. 'highway,*,road')";

}  // namespace

std::string class_map_key(const std::string& value) { return lower(trim(value)); }

ClassMap parse_class_map_csv(const std::string& text, const std::string& path) {
  const DefaultStage stage("classify");
  ClassMap map;
  map.path = path;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  bool header = false;
  std::set<std::pair<std::string, std::string>> seen;
  std::vector<std::string> cells;
  auto bad = [&](const std::string& what) {
    fail(ExitCode::Data, path, "line " + std::to_string(number) + ": " + what);
  };
  while (std::getline(in, raw)) {
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (number == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw = raw.substr(3);  // UTF-8 BOM
    if (raw.find('\0') != std::string::npos) bad("binary data (a NUL byte); the class map is a CSV text file");
    const std::string t = trim(raw);
    if (t.empty() || t[0] == '#') continue;
    if (!split_row(t, cells)) bad("unterminated quote");
    // A trailing comment after the three values: "building,*,building  # OSM".
    if (cells.size() == 3) {
      const size_t hash = cells[2].find('#');
      if (hash != std::string::npos) cells[2] = trim(cells[2].substr(0, hash));
    }
    if (!header) {
      if (cells.size() != 3 || lower(cells[0]) != "field" || lower(cells[1]) != "value" ||
          lower(cells[2]) != "class")
        bad("the class map must start with the header 'field,value,class'");
      header = true;
      continue;
    }
    if (cells.size() != 3) bad(std::string(kFormat) + ", got " + std::to_string(cells.size()) + " values");
    if (cells[0].empty()) bad("empty field name; " + std::string(kFormat));
    if (cells[1].empty()) bad("empty value (use * for any non-empty value)");
    if (cells[2].empty()) bad("empty class (use - to ignore the matching features)");
    ClassMapRule r{cells[0], class_map_key(cells[1]), class_map_key(cells[2]), number};
    if (!seen.insert({lower(r.field), r.value}).second)
      bad("the rule '" + shown(cells[0]) + "," + shown(cells[1]) +
          "' repeats an earlier one (the first matching row wins, so it would never apply)");
    map.rules.push_back(std::move(r));
  }
  if (!header) fail(ExitCode::Data, path, "empty class map (expected the header 'field,value,class' and rules)");
  if (map.rules.empty()) fail(ExitCode::Data, path, "the class map has no rules (only the header)");
  return map;
}

ClassMap load_class_map(const std::string& path) {
  const DefaultStage stage("classify");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(ExitCode::Input, path, "cannot open the class map");
  std::ostringstream s;
  s << in.rdbuf();
  if (s.str().find('\0') != std::string::npos)
    fail(ExitCode::Data, path, "is a binary file, not a class map (CSV field,value,class)");
  return parse_class_map_csv(s.str(), path);
}

void check_class_map(const ClassMap& map, const HeatProfile& profile) {
  const DefaultStage stage("classify");
  for (const ClassMapRule& r : map.rules)
    if (r.cls != "-" && profile.index_of(r.cls) < 0)
      fail(ExitCode::Data, map.path,
           "line " + std::to_string(r.line) + ": unknown class '" + shown(r.cls) + "' (the " + profile.name +
               " profile knows: " + profile.known_classes() + "; - ignores the features)");
}

}  // namespace heatcover::classify
