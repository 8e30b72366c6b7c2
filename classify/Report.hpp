#pragma once
// --report REPORT.json: what the classifier learnt and how well (JSON via GDAL's
// CPLJSONDocument): labelled cells per class, k-fold cross-validated accuracy, per-class
// precision and recall, the confusion matrix, the chosen C and gamma, timings.
#include <string>

namespace heatcover::classify {

struct ClassifyOptions;
struct ClassifyResult;

std::string report_json(const ClassifyResult& result, const ClassifyOptions& options,
                        const std::string& profile_name);

}  // namespace heatcover::classify
