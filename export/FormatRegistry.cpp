#include "export/FormatRegistry.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "core/Text.hpp"

namespace heatcover::out {
namespace {

// Every text that selects the format: its name, aliases and extensions, lower case.
std::vector<std::string> keys(const ExportFormat& f) {
  std::vector<std::string> k{lower(f.name)};
  for (const auto& a : f.aliases) k.push_back(lower(a));
  for (const auto& e : f.extensions)
    if (std::find(k.begin(), k.end(), lower(e)) == k.end()) k.push_back(lower(e));
  return k;
}

const ExportFormat* find_in(const std::deque<ExportFormat>& all, const std::string& text) {
  const std::string t = lower(text);
  for (const auto& f : all) {
    const auto k = keys(f);
    if (std::find(k.begin(), k.end(), t) != k.end()) return &f;
  }
  return nullptr;
}

// Registration runs once, under whichever command first asks for the registry: its errors
// (a bug) name the registry's own stage explicitly.
void add(std::deque<ExportFormat>& all, ExportFormat f) {
  auto bad = [&](const std::string& why) {
    fail(ExitCode::Internal, "export", "", "export format '" + f.name + "' cannot be registered: " + why);
  };
  if (f.name.empty()) bad("no name");
  if (f.extensions.empty()) bad("no extension");
  if (f.per_uav ? !f.uav_text && !f.uav_files : !f.write_file)
    bad(f.per_uav ? "a per-UAV format needs uav_text or uav_files" : "no write_file");
  if (!f.uav_files != !f.uav_file_count) bad("uav_files and uav_file_count go together");
  for (const auto& k : keys(f))
    if (const ExportFormat* other = find_in(all, k)) bad("'" + k + "' already selects " + other->name);
  all.push_back(std::move(f));
}

// The built-in formats come first, whoever asks first (a static registrar in another
// translation unit may run before anything else).
std::deque<ExportFormat>& registry() {
  static std::deque<ExportFormat> all = [] {
    std::deque<ExportFormat> d;
    for (auto& f : builtin_export_formats()) add(d, std::move(f));
    return d;
  }();
  return all;
}

}  // namespace

void register_export_format(ExportFormat format) { add(registry(), std::move(format)); }

const std::deque<ExportFormat>& export_formats() { return registry(); }

const ExportFormat* find_export_format(const std::string& text) { return find_in(registry(), text); }

std::string export_format_list(const std::string& separator) {
  std::string out;
  for (const auto& f : registry()) out += (out.empty() ? "" : separator) + f.name;
  return out;
}

std::string export_formats_help() {
  size_t name_w = 0, ext_w = 0;
  auto exts = [](const ExportFormat& f) {
    std::string e;
    for (const auto& x : f.extensions) e += (e.empty() ? "." : " .") + x;
    return e;
  };
  for (const auto& f : registry()) name_w = std::max(name_w, f.name.size()), ext_w = std::max(ext_w, exts(f).size());
  std::string out;
  for (const auto& f : registry()) {
    std::string aliases;
    for (const auto& a : f.aliases) aliases += (aliases.empty() ? "" : ", ") + a;
    out += "  " + f.name + std::string(name_w + 2 - f.name.size(), ' ') + exts(f) +
           std::string(ext_w + 2 - exts(f).size(), ' ') + (f.per_uav ? "per UAV   " : "one file  ") + f.summary +
           (aliases.empty() ? "" : " (also -of " + aliases + ")") + "\n";
  }
  return out;
}

}  // namespace heatcover::out
