#pragma once
// Feature standardisation (z-scores) fitted on the labelled cells and stored in the model
// file, so prediction applies exactly the transformation the SVM was trained with.
#include <opencv2/core.hpp>

namespace heatcover::classify {

struct Standardiser {
  cv::Mat mean;    // 1 x D, CV_32F
  cv::Mat stddev;  // 1 x D, CV_32F; constant features get 1 so they map to 0

  static Standardiser fit(const cv::Mat& samples);  // N x D CV_32F
  cv::Mat apply(const cv::Mat& samples) const;      // N x D -> N x D
  int dims() const { return mean.cols; }
};

}  // namespace heatcover::classify
