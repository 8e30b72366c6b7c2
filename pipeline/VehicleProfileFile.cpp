#include "pipeline/VehicleProfileFile.hpp"

#include <cpl_json.h>
#include <cpl_vsi.h>

#include <cctype>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"
#include "core/Units.hpp"

namespace heatcover::pipeline {
namespace {


const std::vector<std::string>& keys() {
  static const std::vector<std::string> k = {"name", "cruise_speed_mps", "accel_mps2", "decel_mps2", "climb_mps",
                                             "descent_mps", "hover_s", "takeoff_s", "landing_s", "turn_speed_mps"};
  return k;
}

double* field(plan::VehicleProfile& v, const std::string& key) {
  if (key == "cruise_speed_mps") return &v.cruise_speed_mps;
  if (key == "accel_mps2") return &v.accel_mps2;
  if (key == "decel_mps2") return &v.decel_mps2;
  if (key == "climb_mps") return &v.climb_mps;
  if (key == "descent_mps") return &v.descent_mps;
  if (key == "hover_s") return &v.hover_s;
  if (key == "takeoff_s") return &v.takeoff_s;
  if (key == "landing_s") return &v.landing_s;
  if (key == "turn_speed_mps") return &v.turn_speed_mps;
  return nullptr;
}

struct Setter {
  plan::VehicleProfile& v;
  std::vector<std::string> seen;

  // Names the file parse_vehicle_profile opened (ScopedPath).
  [[noreturn]] void bad(const std::string& where, const std::string& what) const {
    fail_here(ExitCode::Data, (where.empty() ? "" : where + ": ") + what);
  }
  void set(const std::string& key, const std::string& value, bool is_string, const std::string& where) {
    for (const auto& s : seen)
      if (s == key) bad(where, "key '" + key + "' given twice");
    seen.push_back(key);
    if (key == "name") {
      if (value.empty()) bad(where, "name is empty");
      v.name = value;
      return;
    }
    double* f = field(v, key);
    if (!f) {
      std::string known;
      for (const auto& k : keys()) known += (known.empty() ? "" : ", ") + k;
      bad(where, "unknown key '" + key + "' (keys: " + known + ")");
    }
    if (is_string) bad(where, key + " must be a number");
    try {
      *f = parse_number(value, key);
    } catch (const Error&) {
      bad(where, key + " = '" + value + "' is not a number (units are in the key's name)");
    }
  }
};

}  // namespace

plan::VehicleProfile parse_vehicle_profile(const std::string& text, const std::string& path) {
  const DefaultStage stage("plan");
  plan::VehicleProfile v = plan::default_quadcopter();
  const ScopedPath file(path);
  Setter s{v, {}};
  const std::string t = trim(text);
  if (t.empty()) s.bad("", "empty vehicle profile");
  if (t[0] == '{') {
    CPLJSONDocument doc;
    if (!doc.LoadMemory(t)) s.bad("", "not valid JSON");
    const CPLJSONObject root = doc.GetRoot();
    if (root.GetType() != CPLJSONObject::Type::Object) s.bad("", "the JSON is not an object");
    for (const CPLJSONObject& member : root.GetChildren()) {
      const auto type = member.GetType();
      const bool number = type == CPLJSONObject::Type::Integer || type == CPLJSONObject::Type::Long ||
                          type == CPLJSONObject::Type::Double;
      if (!number && type != CPLJSONObject::Type::String) s.bad("member '" + member.GetName() + "'", "not a number or a string");
      s.set(member.GetName(), number ? member.Format(CPLJSONObject::PrettyFormat::Plain) : member.ToString(),
            !number, "member '" + member.GetName() + "'");
    }
  } else {
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      const std::string where = "line " + std::to_string(n);
      const size_t hash = line.find_first_of("#;");
      const std::string l = trim(hash == std::string::npos ? line : line.substr(0, hash));
      if (l.empty()) continue;
      if (l.front() == '[') {
        if (l != "[vehicle]") s.bad(where, "unknown section " + l + " (only [vehicle])");
        continue;
      }
      const size_t eq = l.find('=');
      if (eq == std::string::npos) s.bad(where, "expected key = value");
      s.set(trim(l.substr(0, eq)), trim(l.substr(eq + 1)), false, where);
    }
  }
  if (const std::string problem = plan::profile_problem(v); !problem.empty()) s.bad("", problem);
  if (v.turn_speed_mps > v.cruise_speed_mps) s.bad("", "turn_speed_mps must not be above cruise_speed_mps");
  return v;
}

plan::VehicleProfile read_vehicle_profile(const std::string& name) {
  const DefaultStage stage("plan");
  if (name == "quadcopter") return plan::default_quadcopter();
  if (name == "paper") return plan::VehicleProfile{};
  VSIStatBufL st;
  if (VSIStatL(name.c_str(), &st) != 0)
    fail(ExitCode::Input, name, "no such vehicle profile (a file, or quadcopter or paper)");
  if (VSI_ISDIR(st.st_mode)) fail(ExitCode::Input, name, "is a directory, not a vehicle profile");
  if (st.st_size > 1 << 20) fail(ExitCode::Data, name, "more than 1 MB: not a vehicle profile");
  GByte* bytes = nullptr;
  vsi_l_offset size = 0;
  if (!VSIIngestFile(nullptr, name.c_str(), &bytes, &size, 1 << 20))
    fail(ExitCode::Input, name, "cannot read the file");
  std::string text(reinterpret_cast<const char*>(bytes), size_t(size));
  VSIFree(bytes);
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  return parse_vehicle_profile(text, name);
}

}  // namespace heatcover::pipeline
