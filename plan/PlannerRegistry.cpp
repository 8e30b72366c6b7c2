#include "plan/PlannerRegistry.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::plan {
namespace {

// Registration runs once, under whichever command first asks for the registry: its errors
// (a bug) name the registry's own stage explicitly.
void add(std::deque<PlannerEntry>& all, PlannerEntry entry) {
  if (entry.name.empty()) fail(ExitCode::Internal, "plan", "", "a planner without a name cannot be registered");
  if (!entry.make) fail(ExitCode::Internal, "plan", "", "planner '" + entry.name + "' has no factory");
  if (std::any_of(all.begin(), all.end(), [&](const PlannerEntry& e) { return e.name == entry.name; }))
    fail(ExitCode::Internal, "plan", "", "planner '" + entry.name + "' is registered twice");
  all.push_back(std::move(entry));
}

// The built-in planners come first, whoever asks first (a static registrar in another
// translation unit may run before anything else).
std::deque<PlannerEntry>& registry() {
  static std::deque<PlannerEntry> all = [] {
    std::deque<PlannerEntry> v;
    for (auto& e : builtin_planners()) add(v, std::move(e));
    return v;
  }();
  return all;
}

}  // namespace

bool PlannerEntry::has(PlannerCapability c) const {
  return std::find(capabilities.begin(), capabilities.end(), c) != capabilities.end();
}

void register_planner(PlannerEntry entry) { add(registry(), std::move(entry)); }

const std::deque<PlannerEntry>& planner_registry() { return registry(); }

const PlannerEntry* find_planner(const std::string& name) {
  for (const auto& e : registry())
    if (e.name == name) return &e;
  return nullptr;
}

const PlannerEntry& planner_entry(const std::string& name) {
  if (const PlannerEntry* e = find_planner(name)) return *e;
  const DefaultStage stage("plan");
  fail(ExitCode::Usage, "", "unknown algorithm '" + name + "' (known: " + planner_list() + ")");
}

std::string planner_list(const std::string& separator) {
  std::string out;
  for (const auto& e : registry()) out += (out.empty() ? "" : separator) + e.name;
  return out;
}

std::vector<std::string> paper_planner_names() {
  std::vector<std::string> out;
  for (const auto& e : registry())
    if (!e.paper_name.empty()) out.push_back(e.name);
  return out;
}

std::string paper_planner_list() {
  std::string out;
  for (const auto& n : paper_planner_names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string planners_help() {
  size_t width = 0;
  for (const auto& e : registry()) width = std::max(width, e.name.size());
  std::string out;
  for (const auto& e : registry()) {
    std::string caps;
    if (e.has(PlannerCapability::Anytime)) caps += "anytime";
    if (e.has(PlannerCapability::MultiThread)) caps += std::string(caps.empty() ? "" : ", ") + "--threads";
    if (!e.paper_name.empty()) caps += std::string(caps.empty() ? "" : ", ") + "the paper's " + e.paper_name;
    out += "  " + e.name + std::string(width + 2 - e.name.size(), ' ') + e.summary +
           (caps.empty() ? "" : " [" + caps + "]") + (&e == &registry().front() ? " (default)" : "") + "\n";
  }
  return out;
}

// Planner.hpp's interface, read from the registry.
std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  for (const auto& e : registry()) out.push_back(e.name);
  return out;
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  const PlannerEntry& entry = [&]() -> const PlannerEntry& {
    const ScopedStage stage("plan");  // an unknown name is the planner's error, under any caller
    return planner_entry(name);
  }();
  return entry.make();
}

}  // namespace heatcover::plan
