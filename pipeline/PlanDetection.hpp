#pragma once
// The detection model in the plan stage (docs/detection.md): PODs per cell from the heat
// raster's classes, earlier passes (--covered) by POD, the plan for E, and E, POS, POD and
// PODcum in the routes document.
#include "pipeline/PlanMission.hpp"

namespace heatcover::pipeline {

// r_i, the POD of a pass per cell and POA; m.heat and m.graph read, before --covered.
void prepare_detection(PlannedMission& m, const PlanOptions& options);

// After --covered marked m.detection.passes_before: the earlier passes' miss per cell.
void apply_passes_before(PlannedMission& m);

// The plan (plan::plan_for_detection) for the fleet m.fleet (one vehicle per UAV).
plan::Plan plan_detection(PlannedMission& m, const PlanOptions& options, const ProgressFn& progress);

// After the sorties are scheduled: E, POS, POD and PODcum of the planned passes (eta order)
// into m.detection.report; a repeated cell's reward moves to its first pass in eta order.
void evaluate_passes(PlannedMission& m);

// The detection members of m.routes (after make_routes_document).
void report_detection(PlannedMission& m, const PlanOptions& options);

// The stderr lines about detection (empty without a detection option).
std::vector<std::string> detection_summary_lines(const PlannedMission& m);

}  // namespace heatcover::pipeline
