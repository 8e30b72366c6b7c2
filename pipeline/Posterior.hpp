#pragma once
// `missions RECORD --posterior -o posterior.tif`: the heat after every recorded mission
// found no one (docs/detection.md): h_i (1 - PODcum_i) per cell, PODcum over the record's
// passes (export/RecordDetection.hpp), normalised (Bayes) when the last mission's subject is
// one. Same grid, bands (class, confidence, novelty) and QGIS styles as the heat raster.
#include <string>
#include <vector>

namespace heatcover::pipeline {

struct PosteriorOptions {
  std::string record_path;
  std::string output;
  std::string heat_path;  // empty: the heat raster the record's last mission names (role heat)
  bool overwrite = false;
  std::vector<std::string> creation_options;
};

struct PosteriorResult {
  std::string heat_path;   // the prior heat read
  long cells_passed = 0;   // cells with at least one recorded pass on the grid
  bool one_subject = false;
};

// Throws Error(Data) for a record without missions or without a heat input (give
// heat_path), Error(Input) for a heat raster that cannot be read, Error(Output) when the
// output cannot be written; nothing is written then.
PosteriorResult write_posterior(const PosteriorOptions& options);

}  // namespace heatcover::pipeline
