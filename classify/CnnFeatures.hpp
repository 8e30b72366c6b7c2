#pragma once
// Optional deep features: an ImageNet-style network (ONNX, e.g. DenseNet121 without its
// classifier) run through OpenCV DNN on each cell's RGB image; the flattened output is
// appended to the handcrafted features. The product works without it.
#include <opencv2/dnn.hpp>

#include <string>
#include <vector>

namespace heatcover::classify {

struct CnnOptions {
  std::string model_path;   // .onnx
  int input_size = 224;     // the network's square input side in pixels
};

class CnnFeatures {
 public:
  // Loads the network; throws Error(Input) naming the file when OpenCV cannot read it.
  explicit CnnFeatures(const CnnOptions& options);
  // One row of features per image (8-bit RGB); images are resized to the input size,
  // scaled to [0, 1] and normalised with the ImageNet mean and standard deviation.
  cv::Mat features(const std::vector<cv::Mat>& rgb_images);
  int dims() const { return dims_; }  // known after the first call
  int input_size() const { return options_.input_size; }

 private:
  CnnOptions options_;
  cv::dnn::Net net_;
  int dims_ = 0;
};

}  // namespace heatcover::classify
