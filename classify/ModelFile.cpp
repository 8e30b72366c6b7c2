#include "classify/ModelFile.hpp"

#include <opencv2/core/persistence.hpp>

#include <cmath>

#include "core/CheckedFile.hpp"
#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Version.hpp"

namespace heatcover::classify {
namespace {
constexpr const char* kFormatTag = "heatcover-classifier";
}

std::string describe_layout(const BandLayout& l) {
  std::string roles;
  if (l.has_colour()) roles = "R,G,B";
  else if (l.roles.gray >= 0 || l.bands == 1) roles = "grey";
  if (l.has_nir()) roles += roles.empty() ? "NIR" : ",NIR";
  std::string out = std::to_string(l.bands) + (l.bands == 1 ? " band" : " bands");
  if (!roles.empty()) out += " (" + roles + ")";
  return out;
}

void save_model(const ClassifierModel& m, const std::string& path, const std::string& display_path) {
  const DefaultStage stage("classify");
  const bool json = file_extension(display_path) == "json";
  try {
    // Made in memory and written by write_file_checked: FileStorage does not report a full disk.
    cv::FileStorage fs(json ? ".json" : ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                                    (json ? cv::FileStorage::FORMAT_JSON : cv::FileStorage::FORMAT_YAML));
    if (!fs.isOpened()) fail(ExitCode::Output, display_path, "cannot create the model file");
    fs << "format" << kFormatTag;
    fs << "version" << kModelFormatVersion;
    fs << "heatcover_version" << version_string();  // which heatcover trained it (not read back)
    fs << "bands" << m.layout.bands;
    fs << "band_roles" << "{"
       << "red" << m.layout.roles.red << "green" << m.layout.roles.green << "blue" << m.layout.roles.blue
       << "nir" << m.layout.roles.nir << "gray" << m.layout.roles.gray << "}";
    fs << "value_scale" << m.layout.scale;
    fs << "data_type" << m.data_type;
    fs << "features" << "{"
       << "hue_bins" << m.features.hue_bins << "orientation_bins" << m.features.orientation_bins
       << "context" << int(m.features.context) << "invariants" << int(m.features.invariants)
       << "window" << int(m.features.window) << "orientation_shape" << int(m.features.orientation_shape)
       << "line_length_px" << m.features.line_length_px
       << "max_pixels_per_cell" << m.features.max_pixels_per_cell << "cnn_dims" << m.cnn_dims
       << "cnn_input_size" << m.cnn_input_size;
    // Written only when set, so models without them stay as they were.
    if (m.features.vhr) fs << "vhr" << 1;
    if (m.features.change) fs << "change" << 1;
    fs << "}";
    fs << "profile" << m.profile;
    fs << "class_names" << "[";
    for (const auto& n : m.class_names) fs << n;
    fs << "]";
    fs << "standardise_mean" << m.standardiser.mean;
    fs << "standardise_std" << m.standardiser.stddev;
    fs << "C" << m.c << "gamma" << m.gamma;
    fs << "pairs" << int(m.pairwise.pairs.size());
    for (size_t k = 0; k < m.pairwise.pairs.size(); ++k) {
      fs << "pair_" + std::to_string(k) << "{";
      fs << "i" << m.pairwise.pairs[k].i << "j" << m.pairwise.pairs[k].j;
      fs << "present" << int(m.pairwise.svms[k] != nullptr);
      fs << "platt_a" << m.pairwise.sigmoids[k].a << "platt_b" << m.pairwise.sigmoids[k].b;
      // The pair's feature scales (absent in older files: unweighted).
      if (k < m.pairwise.pair_weights.size() && !m.pairwise.pair_weights[k].empty())
        fs << "feature_weights" << cv::Mat(m.pairwise.pair_weights[k], true);
      if (m.pairwise.svms[k]) {
        fs << "svm" << "{";
        m.pairwise.svms[k]->write(fs);
        fs << "}";
      }
      fs << "}";
    }
    // Recalibration of the coupled probabilities (absent in older files: none).
    fs << "confidence_map_x" << m.pairwise.confidence_map.x;
    fs << "confidence_map_y" << m.pairwise.confidence_map.y;
    // The forest averaged with the SVMs (absent in older files: the SVMs alone).
    if (m.pairwise.forest && m.pairwise.forest_weight > 0) {
      fs << "forest_weight" << m.pairwise.forest_weight;
      fs << "forest" << "{";
      m.pairwise.forest->write(fs);
      fs << "}";
    }
    // The spatial step's weight (absent in older files: none).
    if (m.pairwise.neighbour_weight > 0) fs << "neighbour_weight" << m.pairwise.neighbour_weight;
    fs << "novelty_k" << m.novelty.k << "novelty_threshold" << m.novelty.threshold;
    fs << "novelty_reference" << m.novelty.reference;
    // The novelty distance's per-feature scales (absent in older files: unweighted).
    if (!m.novelty.weights.empty()) fs << "novelty_weights" << cv::Mat(m.novelty.weights, true);
    write_file_checked(path, fs.releaseAndGetString(), display_path);
  } catch (const cv::Exception& e) {
    fail(ExitCode::Output, display_path, std::string("cannot write the model: ") + e.what());
  }
}

ClassifierModel load_model(const std::string& path) {
  const DefaultStage stage("classify");
  ClassifierModel m;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) fail(ExitCode::Input, path, "cannot open the model file");
    std::string tag;
    fs["format"] >> tag;
    if (tag != kFormatTag) fail(ExitCode::Data, path, "not a heatcover classifier model");
    fs["version"] >> m.version;
    if (m.version == 1)
      fail(ExitCode::Data, path,
           "model format version 1 (an uncalibrated SVM) is no longer read: this build needs version 2 "
           "(calibrated probabilities, unknown-terrain test); retrain with --labels ... --save-model");
    if (m.version != kModelFormatVersion)
      fail(ExitCode::Data, path,
           "model format version " + std::to_string(m.version) + " is not supported (this build reads version " +
               std::to_string(kModelFormatVersion) + "); retrain with --save-model");
    fs["bands"] >> m.layout.bands;
    const cv::FileNode r = fs["band_roles"];
    r["red"] >> m.layout.roles.red;
    r["green"] >> m.layout.roles.green;
    r["blue"] >> m.layout.roles.blue;
    r["nir"] >> m.layout.roles.nir;
    r["gray"] >> m.layout.roles.gray;
    fs["value_scale"] >> m.layout.scale;
    fs["data_type"] >> m.data_type;
    const cv::FileNode f = fs["features"];
    int context = 1;
    f["hue_bins"] >> m.features.hue_bins;
    f["orientation_bins"] >> m.features.orientation_bins;
    f["context"] >> context;
    m.features.context = context != 0;
    // Models saved before the colour invariants existed have no such key: without them.
    m.features.invariants = !f["invariants"].empty() && int(f["invariants"]) != 0;
    // Models saved before the window features existed have no such key: without them.
    m.features.window = !f["window"].empty() && int(f["window"]) != 0;
    // Models saved before the orientation histogram's shape existed: without it.
    m.features.orientation_shape = !f["orientation_shape"].empty() && int(f["orientation_shape"]) != 0;
    if (!f["line_length_px"].empty()) f["line_length_px"] >> m.features.line_length_px;
    // Models saved before the cap read every pixel.
    m.features.max_pixels_per_cell = 0;
    if (!f["max_pixels_per_cell"].empty()) f["max_pixels_per_cell"] >> m.features.max_pixels_per_cell;
    f["cnn_dims"] >> m.cnn_dims;
    f["cnn_input_size"] >> m.cnn_input_size;
    m.features.vhr = !f["vhr"].empty() && int(f["vhr"]) != 0;
    m.features.change = !f["change"].empty() && int(f["change"]) != 0;
    fs["profile"] >> m.profile;
    for (const auto& n : fs["class_names"]) m.class_names.push_back(std::string(n));
    fs["standardise_mean"] >> m.standardiser.mean;
    fs["standardise_std"] >> m.standardiser.stddev;
    fs["C"] >> m.c;
    fs["gamma"] >> m.gamma;
    int pairs = 0;
    fs["pairs"] >> pairs;
    const int classes = int(m.class_names.size());
    if (pairs != classes * (classes - 1) / 2) fail(ExitCode::Data, path, "damaged model file: pairs");
    m.pairwise.classes = classes;
    for (int k = 0; k < pairs; ++k) {
      const cv::FileNode node = fs["pair_" + std::to_string(k)];
      if (node.empty()) fail(ExitCode::Data, path, "damaged model file: missing pair_" + std::to_string(k));
      ClassPair pr;
      node["i"] >> pr.i;
      node["j"] >> pr.j;
      if (pr.i < 0 || pr.j <= pr.i || pr.j >= classes)
        fail(ExitCode::Data, path, "damaged model file: pair_" + std::to_string(k));
      PlattSigmoid sg;
      node["platt_a"] >> sg.a;
      node["platt_b"] >> sg.b;
      cv::Ptr<cv::ml::SVM> svm;
      if (int(node["present"]) != 0) {
        svm = cv::ml::SVM::create();
        svm->read(node["svm"]);
        if (!svm->isTrained()) fail(ExitCode::Data, path, "damaged model file: pair_" + std::to_string(k));
      }
      std::vector<float> weights;
      if (!node["feature_weights"].empty()) {
        cv::Mat w;
        node["feature_weights"] >> w;
        if (w.type() != CV_32F || w.total() != size_t(m.standardiser.mean.cols))
          fail(ExitCode::Data, path, "damaged model file: pair_" + std::to_string(k) + " feature_weights");
        weights.assign(w.begin<float>(), w.end<float>());
        for (float v : weights)
          if (!std::isfinite(v) || v < 0)
            fail(ExitCode::Data, path, "damaged model file: pair_" + std::to_string(k) + " feature_weights");
        m.pairwise.pair_weights.resize(size_t(pairs));
        m.pairwise.pair_weights[size_t(k)] = std::move(weights);
      }
      m.pairwise.pairs.push_back(pr);
      m.pairwise.svms.push_back(svm);
      m.pairwise.sigmoids.push_back(sg);
    }
    if (!fs["confidence_map_x"].empty()) {
      fs["confidence_map_x"] >> m.pairwise.confidence_map.x;
      fs["confidence_map_y"] >> m.pairwise.confidence_map.y;
      const ConfidenceMap& cm = m.pairwise.confidence_map;
      bool ok = cm.x.size() == cm.y.size();
      for (size_t k = 0; ok && k < cm.x.size(); ++k)
        ok = cm.x[k] >= 0 && cm.x[k] <= 1 && cm.y[k] >= 0 && cm.y[k] <= 1 && (k == 0 || cm.x[k] > cm.x[k - 1]);
      if (!ok) fail(ExitCode::Data, path, "damaged model file: confidence_map");
    }
    if (!fs["forest"].empty()) {
      fs["forest_weight"] >> m.pairwise.forest_weight;
      m.pairwise.forest = cv::ml::RTrees::create();
      m.pairwise.forest->read(fs["forest"]);
      if (!m.pairwise.forest->isTrained() || !(m.pairwise.forest_weight > 0 && m.pairwise.forest_weight <= 1))
        fail(ExitCode::Data, path, "damaged model file: forest");
    }
    if (!fs["neighbour_weight"].empty()) {
      fs["neighbour_weight"] >> m.pairwise.neighbour_weight;
      if (!(m.pairwise.neighbour_weight >= 0 && m.pairwise.neighbour_weight < 1))
        fail(ExitCode::Data, path, "damaged model file: neighbour_weight");
    }
    fs["novelty_k"] >> m.novelty.k;
    fs["novelty_threshold"] >> m.novelty.threshold;
    fs["novelty_reference"] >> m.novelty.reference;
    if (!fs["novelty_weights"].empty()) {
      cv::Mat w;
      fs["novelty_weights"] >> w;
      if (w.type() != CV_32F || w.total() != size_t(m.novelty.reference.cols))
        fail(ExitCode::Data, path, "damaged model file: novelty_weights");
      m.novelty.weights.assign(w.begin<float>(), w.end<float>());
      for (float v : m.novelty.weights)
        if (!std::isfinite(v) || v < 0) fail(ExitCode::Data, path, "damaged model file: novelty_weights");
    }
  } catch (const cv::Exception& e) {
    fail(ExitCode::Data, path, std::string("cannot read the model: ") + e.what());
  }
  int present = 0, var_count = -1;
  for (const auto& svm : m.pairwise.svms)
    if (svm) {
      ++present;
      if (var_count >= 0 && svm->getVarCount() != var_count) var_count = -2;
      if (var_count != -2) var_count = svm->getVarCount();
    }
  if (present < 1 || m.class_names.size() < 2 || m.standardiser.mean.empty() ||
      m.standardiser.mean.size() != m.standardiser.stddev.size() || m.features.hue_bins < 1 ||
      m.features.orientation_bins < 1 || m.layout.bands < 1)
    fail(ExitCode::Data, path, "incomplete or damaged model file");
  if (var_count != m.standardiser.mean.cols ||
      (!m.novelty.reference.empty() && (m.novelty.reference.cols != var_count || m.novelty.reference.type() != CV_32F)) ||
      m.novelty.k < 1 || !(m.novelty.threshold > 0) ||
      (m.pairwise.forest && m.pairwise.forest->getVarCount() != var_count))
    fail(ExitCode::Data, path, "damaged model file: SVM, novelty and standardisation sizes differ");
  return m;
}

void check_compatible(const ClassifierModel& m, const BandLayout& image, const std::string& model_path,
                      const std::string& image_path) {
  const DefaultStage stage("classify");
  const bool same = m.layout.bands == image.bands && m.layout.has_nir() == image.has_nir() &&
                    m.layout.has_colour() == image.has_colour();
  if (!same)
    fail(ExitCode::Data, image_path,
         "has " + describe_layout(image) + " but the model " + model_path + " was trained on " +
             describe_layout(m.layout) + "; train a model for this image (--labels)");
}

}  // namespace heatcover::classify
