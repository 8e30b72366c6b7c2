#pragma once
// Turns a planned mission into a mission-record entry (export/MissionRecord.hpp), for
// `plan --record` and `run`. Inputs are fingerprinted (size, SHA-256) here.
#include <string>
#include <vector>

#include "export/MissionRecord.hpp"
#include "pipeline/PlanMission.hpp"

namespace heatcover::pipeline {

struct RecordInputs {
  // role -> path ("image", "labels", "model", "landcover", "heat", "no-fly", "launch-file").
  std::vector<std::pair<std::string, std::string>> files;
};

// The plan options as a JSON object (what was asked for, in SI units).
std::string plan_options_json(const PlanOptions& options, const std::string& extra_members = "");

out::MissionRecord make_mission_record(const PlannedMission& mission, const PlanOptions& options,
                                       const RecordInputs& inputs, const std::string& options_json);

}  // namespace heatcover::pipeline
