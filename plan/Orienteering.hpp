#pragma once
// A point-based team orienteering problem (TOP): nodes with a position and a score, a
// fleet of vehicles each with its own start node, an optional fixed end node and a
// budget on route length and/or time (length x time_per_length + visits x time_per_visit).
// Both the Chao TOP benchmark (points) and the Heat-Graph (one node per rewarding cell)
// are expressed in this model, so one optimiser serves both.
//
// Node ids: customers first (0 .. customer_count-1), then two depot nodes per vehicle
// (start, end). A vehicle without a fixed end gets a "free" end node whose distance to
// every node is 0, so the same route code handles open paths and closed tours.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace heatcover::plan {

struct OrienteeringBudget {
  double max_length = std::numeric_limits<double>::infinity();
  double max_time = std::numeric_limits<double>::infinity();
  double time_per_length = 0;  // seconds per unit of length (cell size / speed)
  double time_per_visit = 0;   // hover seconds per visited node
  int base_visits = 0;         // visits counted before the first customer (the launch cell)

  // Same tolerance as plan::Budget::fits.
  bool fits(double length, int visits) const {
    constexpr double eps = 1e-9;
    const int v = visits + base_visits;
    return length <= max_length + eps * (1 + max_length) &&
           length * time_per_length + v * time_per_visit <= max_time + eps * (1 + max_time);
  }
};

struct OrienteeringVehicle {
  double start_x = 0, start_y = 0;
  bool has_end = false;  // false: the route may end anywhere (open path)
  double end_x = 0, end_y = 0;
  OrienteeringBudget budget;
};

// Distance between two located nodes when the straight line is not always the answer (a
// grid with no-fly cells): the length of the path a vehicle would fly. Implementations
// cache; the straight length must be returned whenever the straight segment is allowed.
class DetourOracle {
 public:
  virtual ~DetourOracle() = default;
  virtual double length(int a, int b) const = 0;
  // A new oracle over the same nodes for another thread (its own cache), or nullptr when
  // this one may be shared between threads as it is.
  virtual std::shared_ptr<const DetourOracle> for_another_thread() const { return nullptr; }
};

class OrienteeringProblem {
 public:
  struct Node {
    double x = 0, y = 0, score = 0;
  };

  OrienteeringProblem(std::vector<Node> customers, std::vector<OrienteeringVehicle> vehicles);

  int customer_count() const { return customers_; }
  int vehicle_count() const { return int(vehicles_.size()); }
  int node_count() const { return int(nodes_.size()); }
  const Node& node(int id) const { return nodes_[id]; }
  const OrienteeringVehicle& vehicle(int k) const { return vehicles_[k]; }
  int start_node(int k) const { return customers_ + 2 * k; }
  int end_node(int k) const { return customers_ + 2 * k + 1; }
  bool is_customer(int id) const { return id < customers_; }
  bool is_free_end(int id) const { return free_end_[id] != 0; }
  double score(int id) const { return nodes_[id].score; }

  // Travel length between two nodes (0 to or from a free end).
  [[gnu::always_inline]] double dist(int a, int b) const {
    if (a == b || free_end_[a] || free_end_[b]) return 0;
    if (!matrix_.empty()) return matrix_[size_t(a) * nodes_.size() + b];
    return located_dist(a, b);
  }

  // Straight-line distance (a lower bound of dist), 0 to or from a free end.
  double straight_dist(int a, int b) const;

  // Dense matrix of all distances (small instances, e.g. TOP): fastest lookups.
  void build_matrix();
  // Obstacles: distances become detours where the straight line is not clear.
  void set_detour_oracle(std::shared_ptr<const DetourOracle> oracle) { oracle_ = std::move(oracle); }
  const std::shared_ptr<const DetourOracle>& detour_oracle() const { return oracle_; }
  // Candidate lists: for each located node, up to k nearest located nodes (customers and
  // depots) within max_radius; k >= node_count() gives complete lists.
  void build_neighbours(int k, double max_radius = std::numeric_limits<double>::infinity());
  // Empty until build_neighbours is called.
  const std::vector<int>& neighbours(int id) const {
    static const std::vector<int> none;
    return neighbours_.empty() ? none : neighbours_[id];
  }
  // True unless build_neighbours was called with a k below the node count: the search
  // then tries every route position instead of those next to neighbours.
  bool neighbours_complete() const { return complete_; }

 private:
  // Inline: the search evaluates hundreds of thousands of distances per second.
  [[gnu::always_inline]] double located_dist(int a, int b) const {
    if (oracle_) return oracle_->length(a, b);
    const double dx = nodes_[a].x - nodes_[b].x, dy = nodes_[a].y - nodes_[b].y;
    if (dx == 0 || dy == 0) return std::fabs(dx + dy);  // exact like plan::step_length
    return std::sqrt(dx * dx + dy * dy);
  }

  int customers_ = 0;
  std::vector<Node> nodes_;
  std::vector<uint8_t> free_end_;
  std::vector<OrienteeringVehicle> vehicles_;
  std::vector<double> matrix_;
  std::vector<std::vector<int>> neighbours_;
  bool complete_ = true;
  std::shared_ptr<const DetourOracle> oracle_;
};

// A solution: per vehicle the customer ids in visiting order (depots implicit).
struct OrienteeringSolution {
  std::vector<std::vector<int>> routes;
  double score = 0;
};

// Length and visits of one route recomputed from scratch (start, customers, end).
double orienteering_route_length(const OrienteeringProblem& p, int vehicle, const std::vector<int>& route);
// True when every route fits its budget and no customer appears twice.
bool orienteering_feasible(const OrienteeringProblem& p, const OrienteeringSolution& s);
double orienteering_score(const OrienteeringProblem& p, const OrienteeringSolution& s);

struct OrienteeringOptions {
  uint64_t seed = 1;
  double time_limit_s = 2.0;  // <= 0: no time limit (max_iterations must be set)
  long max_iterations = -1;   // -1: until the time limit
  // Called about every 50 ms with the fraction of the time/iteration budget used; returns
  // false to stop (the best solution so far is returned).
  std::function<bool(double)> keep_going;
  // threads > 1 on sparse neighbour lists (grids): parallel proposals inside one annealing
  // run: with max_iterations (plan/orienteering/Proposals.cpp) each step, every worker
  // perturbs a copy of the current solution (worker k seeded seed + k), and the best
  // proposal, then any others that changed other routes, go through the acceptance;
  // max_iterations counts steps of `threads` perturbations each. With a time limit alone
  // (Async.cpp) the workers perturb and submit without waiting for each other (not
  // reproducible). On complete lists (TOP) or with exchange_every > 0: independent searches
  // (plan/orienteering/Parallel.cpp), max_iterations per worker; without a time limit,
  // every exchange_every iterations (a barrier) each worker k > 0 whose best is worse than
  // the best of all continues from that one (ties to the lowest worker); worker 0 is the
  // one-thread search and never takes another's plan, so at a fixed --iterations they
  // never return less than threads = 1; with a time limit the exchange never waits. Either
  // way a fixed (seed, iterations, threads) gives the same solution on every run, and
  // keep_going is called from worker 0 (the calling thread) only.
  int threads = 1;
  long exchange_every = 0;  // > 0: independent workers exchanging every this many iterations
  // Grids, threads > 1, max_iterations >= 0: the asynchronous proposals (as with a time
  // limit alone) stopping after max_iterations x threads perturbations; not reproducible
  // (tuning: the quality of the asynchronous search at a count of perturbations, whatever
  // the machine's load).
  bool asynchronous = false;
  // Internal (set by the parallel driver on each worker): called at the top of
  // iterations exchange_every, 2 x exchange_every, ... with the worker's best solution
  // and its length; returns true after replacing both with the solution to continue from.
  std::function<bool(long iteration, OrienteeringSolution& best, double& best_length)> exchange;
};

struct OrienteeringStats {
  long iterations = 0;
  double seconds = 0;
  double initial_score = 0;
  int threads = 1;       // workers that ran (iterations: their perturbations, summed)
  long adoptions = 0;    // independent workers: times one continued from another's best;
                         // proposals: proposals taken beside the first of their step
};

// Iterated local search with destroy/repair perturbations and simulated-annealing
// acceptance (plan/orienteering/: one file per phase, Driver.cpp the loop): starts from
// `initial` (may be empty routes; must be feasible), returns the best feasible solution
// found, never worse than `initial`. Deterministic for a given seed and iteration count
// (and thread count: options.threads > 1 runs the parallel search).
OrienteeringSolution solve_orienteering(const OrienteeringProblem& p, const OrienteeringSolution& initial,
                                        const OrienteeringOptions& options,
                                        OrienteeringStats* stats = nullptr);

}  // namespace heatcover::plan
