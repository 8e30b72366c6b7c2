#include "plan/Top.hpp"

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::plan {
namespace {

std::string base_name(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') + 1);
  if (b.size() > 4 && b.compare(b.size() - 4, 4, ".txt") == 0) b.resize(b.size() - 4);
  return b;
}

// Every distance truncated to one decimal (TopInstance::truncated_distances).
class TruncatedDistances : public DetourOracle {
 public:
  explicit TruncatedDistances(const TopInstance& inst) : inst_(inst) {}
  double length(int a, int b) const override {
    // Customers are points 1 .. N-2; the start and end nodes follow them (top_problem).
    return top_distance(inst_, point_of(a), point_of(b));
  }

 private:
  int point_of(int node) const {
    const int customers = int(inst_.points.size()) - 2;
    if (node < customers) return node + 1;
    return (node - customers) % 2 == 0 ? 0 : int(inst_.points.size()) - 1;
  }
  const TopInstance& inst_;
};

}  // namespace

double top_distance(const TopInstance& inst, int a, int b) {
  const double d = std::hypot(inst.points[a].x - inst.points[b].x, inst.points[a].y - inst.points[b].y);
  // The small epsilon keeps a distance like 8.3 (8.2999999... in binary) at 8.3.
  return inst.truncated_distances ? std::floor(d * 10.0 + 1e-9) / 10.0 : d;
}

TopInstance read_top_instance(const std::string& path) {
  const ScopedStage stage("bench");
  std::ifstream in(path);
  if (!in) fail(ExitCode::Input, path, "cannot open TOP instance");
  TopInstance inst;
  inst.name = base_name(path);
  int n = -1;
  bool have_m = false, have_t = false;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first)) continue;
    auto bad = [&](const std::string& what) {
      fail(ExitCode::Data, path, "line " + std::to_string(lineno) + ": " + what);
    };
    if (first == "n") {
      // Limits: the solver keeps a dense distance matrix of points + 2 x vehicles.
      if (!(ls >> n) || n < 2 || n > kMaxTopPoints)
        bad("expected 'n <points>' with 2 to " + std::to_string(kMaxTopPoints) + " points");
    } else if (first == "m") {
      if (!(ls >> inst.vehicles) || inst.vehicles < 1 || inst.vehicles > kMaxTopVehicles)
        bad("expected 'm <vehicles>' from 1 to " + std::to_string(kMaxTopVehicles));
      have_m = true;
    } else if (first == "tmax") {
      if (!(ls >> inst.tmax) || !std::isfinite(inst.tmax) || inst.tmax < 0) bad("expected 'tmax <budget>' >= 0");
      have_t = true;
    } else {
      TopPoint p;
      std::istringstream ps(line);
      if (!(ps >> p.x >> p.y >> p.score) || !std::isfinite(p.x) || !std::isfinite(p.y) ||
          !std::isfinite(p.score))
        bad("expected 'x y score'");
      inst.points.push_back(p);
    }
  }
  if (n < 0 || !have_m || !have_t) fail(ExitCode::Data, path, "missing n, m or tmax header");
  if (int(inst.points.size()) != n)
    fail(ExitCode::Data, path,
         "header says n " + std::to_string(n) + " but " + std::to_string(inst.points.size()) + " points follow");
  return inst;
}

std::map<std::string, double> read_top_bks(const std::string& path) {
  const ScopedStage stage("bench");
  std::ifstream in(path);
  if (!in) fail(ExitCode::Input, path, "cannot open best-known scores");
  std::map<std::string, double> bks;
  std::string line;
  int col = -1;
  bool csv = false;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (lineno == 1 && line.find(',') != std::string::npos) {
      csv = true;
      std::istringstream hs(line);
      std::string f;
      for (int i = 0; std::getline(hs, f, ','); ++i)
        if (f == "bks_score") col = i;
      if (col < 0) fail(ExitCode::Data, path, "CSV has no bks_score column");
      continue;
    }
    std::string name;
    double score = 0;
    if (csv) {
      std::istringstream ls(line);
      std::string f;
      std::vector<std::string> fields;
      while (std::getline(ls, f, ',')) fields.push_back(f);
      if (int(fields.size()) <= col) fail(ExitCode::Data, path, "line " + std::to_string(lineno) + ": too few fields");
      name = fields[0];
      try {
        score = std::stod(fields[col]);
      } catch (...) {
        fail(ExitCode::Data, path, "line " + std::to_string(lineno) + ": bad bks_score");
      }
    } else {
      std::istringstream ls(line);
      if (!(ls >> name >> score)) fail(ExitCode::Data, path, "line " + std::to_string(lineno) + ": expected 'name score'");
    }
    const std::string key = base_name(name);
    if (key.empty()) fail(ExitCode::Data, path, "line " + std::to_string(lineno) + ": empty instance name");
    if (!std::isfinite(score)) fail(ExitCode::Data, path, "line " + std::to_string(lineno) + ": score is not a finite number");
    bks[key] = score;
  }
  return bks;
}

OrienteeringProblem top_problem(const TopInstance& inst) {
  std::vector<OrienteeringProblem::Node> customers;
  for (size_t i = 1; i + 1 < inst.points.size(); ++i)
    customers.push_back({inst.points[i].x, inst.points[i].y, inst.points[i].score});
  std::vector<OrienteeringVehicle> vehicles(inst.vehicles);
  for (auto& v : vehicles) {
    v.start_x = inst.points.front().x, v.start_y = inst.points.front().y;
    v.has_end = true;
    v.end_x = inst.points.back().x, v.end_y = inst.points.back().y;
    v.budget.max_length = inst.tmax;
  }
  OrienteeringProblem p(std::move(customers), std::move(vehicles));
  // Truncated distances: the matrix is filled through an oracle (used only while building
  // it; the instance outlives nothing here, so the oracle is dropped right after).
  if (inst.truncated_distances) p.set_detour_oracle(std::make_shared<TruncatedDistances>(inst));
  p.build_matrix();
  if (inst.truncated_distances) p.set_detour_oracle(nullptr);
  p.build_neighbours(p.node_count());  // complete, sorted by distance
  return p;
}

double top_route_length(const TopInstance& inst, const std::vector<int>& route) {
  auto d = [&](int a, int b) { return top_distance(inst, a, b); };
  int prev = 0;
  double len = 0;
  for (int i : route) len += d(prev, i), prev = i;
  return len + d(prev, int(inst.points.size()) - 1);
}

TopResult solve_top(const TopInstance& inst, const OrienteeringOptions& options) {
  TopResult r;
  if (inst.points.size() < 2) return r;
  OrienteeringProblem p = top_problem(inst);
  OrienteeringSolution init;
  init.routes.assign(inst.vehicles, {});
  OrienteeringSolution s = solve_orienteering(p, init, options, &r.stats);
  r.score = s.score;
  for (auto& route : s.routes) {
    std::vector<int> pts;
    for (int u : route) pts.push_back(u + 1);
    r.lengths.push_back(top_route_length(inst, pts));
    r.routes.push_back(std::move(pts));
  }
  return r;
}

}  // namespace heatcover::plan
