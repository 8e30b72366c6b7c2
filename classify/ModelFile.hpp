#pragma once
// The saved classifier: one OpenCV FileStorage file (YAML, or JSON when the name ends in
// .json) holding a format tag and version, the band layout it was trained on, the feature
// options, the class names, the standardisation and the SVM. Loading checks the version,
// and check_compatible refuses an image whose bands differ from the training image's.
#include <opencv2/ml.hpp>

#include <string>
#include <vector>

#include "classify/Calibration.hpp"
#include "classify/Features.hpp"
#include "classify/Standardiser.hpp"

namespace heatcover::classify {

// Version 2: calibrated pairwise SVMs (Platt sigmoids, coupled) and the novelty reference
// replace version 1's single multi-class SVM; version 1 files are refused with a hint.
constexpr int kModelFormatVersion = 2;

struct ClassifierModel {
  int version = kModelFormatVersion;
  BandLayout layout;               // bands, roles and value scale of the training image
  std::string data_type;           // GDAL type of the training image ("Byte", "UInt16")
  FeatureOptions features;
  int cnn_dims = 0;                // > 0 when deep features from --cnn were appended
  int cnn_input_size = 0;
  std::string profile;             // heat profile used at training time (informative)
  std::vector<std::string> class_names;  // SVM label k -> class name
  Standardiser standardiser;
  double c = 0, gamma = 0;
  PairwiseModel pairwise;  // one SVM + Platt sigmoid per pair of classes
  NoveltyModel novelty;    // labelled standardised features and the unknown threshold
};

// Writes to path (the caller passes AtomicOutput's temporary path; display_path names the
// target in errors). Throws Error(Output).
void save_model(const ClassifierModel& model, const std::string& path,
                const std::string& display_path);
// Throws Error(Input) when unreadable, Error(Data) when not a heatcover model or of an
// unsupported version.
ClassifierModel load_model(const std::string& path);

// Throws Error(Data) naming both files when the image's bands do not match the model's.
void check_compatible(const ClassifierModel& model, const BandLayout& image,
                      const std::string& model_path, const std::string& image_path);

// "4 bands (R,G,B,NIR)" for messages.
std::string describe_layout(const BandLayout& layout);

}  // namespace heatcover::classify
