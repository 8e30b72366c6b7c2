#include "classify/CnnFeatures.hpp"

#include <opencv2/imgproc.hpp>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::classify {

CnnFeatures::CnnFeatures(const CnnOptions& options) : options_(options) {
  const DefaultStage stage("classify");
  if (options_.input_size < 8 || options_.input_size > 1024)
    fail(ExitCode::Usage, "", "--cnn-size must be between 8 and 1024 pixels");
  try {
    net_ = cv::dnn::readNetFromONNX(options_.model_path);
  } catch (const cv::Exception& e) {
    fail(ExitCode::Input, options_.model_path,
         std::string("cannot load the ONNX network: ") + e.err);
  }
  if (net_.empty()) fail(ExitCode::Input, options_.model_path, "cannot load the ONNX network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

cv::Mat CnnFeatures::features(const std::vector<cv::Mat>& rgb_images) {
  if (rgb_images.empty()) return cv::Mat(0, dims_, CV_32F);
  const int s = options_.input_size;
  // blobFromImages computes (pixel - mean) * scale: mean is the ImageNet mean and scale
  // uses the average ImageNet standard deviation (0.226), a close match to per-channel
  // normalisation.
  const cv::Scalar mean(0.485 * 255, 0.456 * 255, 0.406 * 255);
  cv::Mat blob = cv::dnn::blobFromImages(rgb_images, 1.0 / (255.0 * 0.226), cv::Size(s, s), mean,
                                         false, false, CV_32F);
  cv::Mat out;
  try {
    net_.setInput(blob);
    out = net_.forward();
  } catch (const cv::Exception& e) {
    fail(ExitCode::Data, options_.model_path,
         "the network failed on " + std::to_string(s) + " x " + std::to_string(s) +
             " inputs (set --cnn-size to its input size): " + e.err);
  }
  const int n = int(rgb_images.size());
  cv::Mat flat = out.reshape(1, n);
  if (flat.type() != CV_32F) flat.convertTo(flat, CV_32F);
  if (dims_ == 0) dims_ = flat.cols;
  if (flat.cols != dims_)
    fail(ExitCode::Data, options_.model_path, "the network's output size changed between batches");
  return flat.clone();
}

}  // namespace heatcover::classify
