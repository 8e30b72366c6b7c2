#pragma once
// Search-theory detection (docs/detection.md): the probability of detection (POD) of one
// pass over a cell, the cumulative POD over passes, the expected reward found E, the
// probability of success POS for one lost person and the heat after a search with no find.
// A pass is a launch or cover waypoint; within one route a cell gets at most one pass.
// Knows nothing of GDAL: classes are the heat raster's class indexes and names.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "plan/HeatGraph.hpp"
#include "plan/Route.hpp"

namespace heatcover::plan {

struct DetectionModel {
  enum class Kind { None, Pod, SweepWidth };
  Kind kind = Kind::None;   // None: every pass detects (POD 1), today's plans
  double pod = 1;           // Kind::Pod: one POD per pass for every cell, in (0, 1]
  // Kind::SweepWidth: one effective sweep width (m) for every cell (> 0), or, when
  // width_by_class is not empty, a width per class name; classes not listed (and cells
  // without a class) get default_sweep_width_m.
  double sweep_width_m = 0;
  std::vector<std::pair<std::string, double>> width_by_class;
  bool by_class = false;    // width_by_class (or `auto`) given: widths per class
  // The camera footprint's width on the ground (m) for the defaults (0: 2 x altitude x tan(42 deg)).
  double footprint_width_m = 0;
  bool one_subject = false; // --subject one: POS and the normalised posterior
  bool active() const { return kind != Kind::None; }
};

// --sweep-width TEXT: "30m" (one width), "auto" (the defaults per class) or
// "building=20m,tree=6m" (per class; the other classes their default). Sets model.kind.
// Throws Error(Usage) on a width that is not a positive length, an empty class or a class
// given twice.
void parse_sweep_width(const std::string& text, DetectionModel& model);
// The same from a CSV file's text: lines "class,width" (an optional header line
// "class,width", blank lines and # comments skipped); errors name path and the line.
void parse_sweep_width_csv(const std::string& csv, const std::string& path, DetectionModel& model);

// The detectability factor of a class for the defaults (a share of the footprint width):
// open ground 0.8, water 0.6, shrub and wetland 0.4 to 0.5, buildings 0.4, trees 0.15,
// unknown 0.5. Assumptions documented in docs/detection.md.
double class_detectability(const std::string& class_name);

// Koopman's exponential detection function for one track of length s across a square
// cell of side s: POD = 1 - exp(-W / s).
double pod_from_sweep_width(double sweep_width_m, double cell_size_m);

// 1 - prod(1 - pod_j).
double cumulative_pod(const std::vector<double>& pods);

// The POD of one pass over each cell (rows x cols, row-major). class_index holds 255 for
// cells without a class (or is empty). Throws Error(Usage) naming `heat_path` when a class
// of width_by_class is not one of class_names, or when the raster has no class band.
std::vector<double> cell_pods(const DetectionModel& model, size_t cells, double cell_size_m,
                              const std::vector<uint8_t>& class_index, const std::vector<std::string>& class_names,
                              const std::string& heat_path);

// POA of one subject: max(h_i, 0) / sum_j max(h_j, 0) (no-data and negative heat: 0).
std::vector<double> subject_poa(const std::vector<float>& heat);

// What the passes of a plan find, the passes taken in order of eta (ties: vehicle, seq).
struct DetectionReport {
  double expected_reward = 0;  // E added by the plan's passes: sum r_i x (PODcum_after - PODcum_before)
  double pos = 0;              // the same with POA_i (one subject)
  double pos_before = 0;       // POS of the earlier passes (--covered)
  std::vector<double> route_expected_reward, route_pos;  // per route
  // Per route and waypoint: this pass's POD and the cell's cumulative POD after it (-1 on
  // waypoints that are not a pass).
  std::vector<std::vector<double>> pod, pod_cum;
  std::vector<double> cell_pod_cum;  // per cell after the plan (earlier passes included)
  std::vector<int> cell_passes;      // passes of this plan per cell
};

// reward: r_i per cell (the paper's reward, not zeroed by --covered); pod: per pass;
// miss_before: prod(1 - POD) of earlier passes per cell (empty = 1); poa: empty unless one
// subject; eta_s: per route and waypoint, the arrival on the mission clock.
DetectionReport evaluate_detection(const HeatGraph& g, const std::vector<double>& reward, const std::vector<double>& pod,
                                   const std::vector<double>& miss_before, const std::vector<double>& poa,
                                   const Plan& plan, const std::vector<std::vector<double>>& eta_s);

// The heat after a search with no find: h_i (1 - PODcum_i); for one subject, scaled by
// 1 / (1 - POS) so the heat's total stays (Bayes), clipped to 1. No-data stays.
std::vector<float> posterior_heat(const std::vector<float>& heat, const std::vector<double>& pod_cum, bool one_subject);
// POA after a search with no find (one subject): POA_i (1 - PODcum_i) / (1 - POS); sums to 1.
std::vector<double> posterior_poa(const std::vector<double>& poa, const std::vector<double>& pod_cum);

}  // namespace heatcover::plan
