#pragma once
// Detection in the mission record (docs/detection.md). Two plain tables, created with the
// first mission planned with a detection model (records without one stay as they are):
//   mission_detection  mission, model, pod, sweep_width_m, sweep_width_by_class (JSON),
//                      subject, expected_reward (E), pos (POS, subject one)
//   detection_pass     mission, uav, sortie, seq, row, col, pod, pod_cum (one row per pass)
//   detection_coverage (view) row, col, passes, pod_cum (the largest a plan reported)
// Over the record, a mission without a detection model counts its passes with POD 1.
#include <string>
#include <vector>

#include "export/RoutesGeoJson.hpp"

class GDALDataset;

namespace heatcover::out {

// Inside append_mission's transaction: the mission's detection rows (nothing without a model).
void append_detection(GDALDataset* ds, long long mission, const RoutesDocument& routes, const std::string& path);

// E and POS per mission (recorded E: what the plan added given its --covered passes; a
// mission without a model: E = R, POS not known) and their running sums over the missions.
struct DetectionProgress {
  long long mission = 0;
  std::string model;  // "pod", "sweep_width" or "" (POD 1)
  std::string subject;
  double expected_reward = 0, pos = -1;
  double day_expected_reward = 0, day_pos = -1;
};
// Empty when no mission of the record has a detection model.
std::vector<DetectionProgress> record_detection_progress(const std::string& record_path);

// Per cell passed over all missions (missions in order, waypoints planned after a later
// mission's --resume time left out as in the coverage view): passes and PODcum.
struct CellDetection {
  int row = 0, col = 0;
  int passes = 0;
  double pod_cum = 0;
};
std::vector<CellDetection> record_cell_detection(const std::string& record_path);

// The last mission's detection subject ("one" or "many"; "many" without a model).
std::string record_subject(const std::string& record_path);

}  // namespace heatcover::out
