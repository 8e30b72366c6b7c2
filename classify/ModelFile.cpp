#include "classify/ModelFile.hpp"

#include <opencv2/core/persistence.hpp>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"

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

void save_model(const ClassifierModel& m, const std::string& path, const std::string& display_path,
                const std::string& stage) {
  const bool json = file_extension(display_path) == "json";
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE |
                                 (json ? cv::FileStorage::FORMAT_JSON : cv::FileStorage::FORMAT_YAML));
    if (!fs.isOpened()) fail(ExitCode::Output, stage, display_path, "cannot create the model file");
    fs << "format" << kFormatTag;
    fs << "version" << kModelFormatVersion;
    fs << "bands" << m.layout.bands;
    fs << "band_roles" << "{"
       << "red" << m.layout.roles.red << "green" << m.layout.roles.green << "blue" << m.layout.roles.blue
       << "nir" << m.layout.roles.nir << "gray" << m.layout.roles.gray << "}";
    fs << "value_scale" << m.layout.scale;
    fs << "data_type" << m.data_type;
    fs << "features" << "{"
       << "hue_bins" << m.features.hue_bins << "orientation_bins" << m.features.orientation_bins
       << "context" << int(m.features.context) << "window" << int(m.features.window)
       << "line_length_px" << m.features.line_length_px
       << "max_pixels_per_cell" << m.features.max_pixels_per_cell << "cnn_dims" << m.cnn_dims
       << "cnn_input_size" << m.cnn_input_size << "}";
    fs << "profile" << m.profile;
    fs << "class_names" << "[";
    for (const auto& n : m.class_names) fs << n;
    fs << "]";
    fs << "standardise_mean" << m.standardiser.mean;
    fs << "standardise_std" << m.standardiser.stddev;
    fs << "C" << m.c << "gamma" << m.gamma;
    fs << "svm" << "{";
    m.svm->write(fs);
    fs << "}";
    fs.release();
  } catch (const cv::Exception& e) {
    fail(ExitCode::Output, stage, display_path, std::string("cannot write the model: ") + e.what());
  }
}

ClassifierModel load_model(const std::string& path, const std::string& stage) {
  ClassifierModel m;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) fail(ExitCode::Input, stage, path, "cannot open the model file");
    std::string tag;
    fs["format"] >> tag;
    if (tag != kFormatTag) fail(ExitCode::Data, stage, path, "not a heatcover classifier model");
    fs["version"] >> m.version;
    if (m.version != kModelFormatVersion)
      fail(ExitCode::Data, stage, path,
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
    // Models saved before the window features existed have no such key: without them.
    m.features.window = !f["window"].empty() && int(f["window"]) != 0;
    if (!f["line_length_px"].empty()) f["line_length_px"] >> m.features.line_length_px;
    // Models saved before the cap read every pixel.
    m.features.max_pixels_per_cell = 0;
    if (!f["max_pixels_per_cell"].empty()) f["max_pixels_per_cell"] >> m.features.max_pixels_per_cell;
    f["cnn_dims"] >> m.cnn_dims;
    f["cnn_input_size"] >> m.cnn_input_size;
    fs["profile"] >> m.profile;
    for (const auto& n : fs["class_names"]) m.class_names.push_back(std::string(n));
    fs["standardise_mean"] >> m.standardiser.mean;
    fs["standardise_std"] >> m.standardiser.stddev;
    fs["C"] >> m.c;
    fs["gamma"] >> m.gamma;
    m.svm = cv::ml::SVM::create();
    m.svm->read(fs["svm"]);
  } catch (const cv::Exception& e) {
    fail(ExitCode::Data, stage, path, std::string("cannot read the model: ") + e.what());
  }
  if (!m.svm || !m.svm->isTrained() || m.class_names.size() < 2 || m.standardiser.mean.empty() ||
      m.standardiser.mean.size() != m.standardiser.stddev.size() || m.features.hue_bins < 1 ||
      m.features.orientation_bins < 1 || m.layout.bands < 1)
    fail(ExitCode::Data, stage, path, "incomplete or damaged model file");
  if (m.svm->getVarCount() != m.standardiser.mean.cols)
    fail(ExitCode::Data, stage, path, "damaged model file: SVM and standardisation sizes differ");
  return m;
}

void check_compatible(const ClassifierModel& m, const BandLayout& image, const std::string& model_path,
                      const std::string& image_path, const std::string& stage) {
  const bool same = m.layout.bands == image.bands && m.layout.has_nir() == image.has_nir() &&
                    m.layout.has_colour() == image.has_colour();
  if (!same)
    fail(ExitCode::Data, stage, image_path,
         "has " + describe_layout(image) + " but the model " + model_path + " was trained on " +
             describe_layout(m.layout) + "; train a model for this image (--labels)");
}

}  // namespace heatcover::classify
