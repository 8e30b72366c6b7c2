#include "classify/Standardiser.hpp"

#include <cmath>

namespace heatcover::classify {

Standardiser Standardiser::fit(const cv::Mat& samples) {
  CV_Assert(samples.type() == CV_32F && samples.rows > 0);
  Standardiser s;
  s.mean.create(1, samples.cols, CV_32F);
  s.stddev.create(1, samples.cols, CV_32F);
  for (int j = 0; j < samples.cols; ++j) {
    double sum = 0, sum2 = 0;
    for (int i = 0; i < samples.rows; ++i) {
      const double v = samples.at<float>(i, j);
      sum += v;
      sum2 += v * v;
    }
    const double m = sum / samples.rows;
    const double var = std::max(0.0, sum2 / samples.rows - m * m);
    const double sd = std::sqrt(var);
    s.mean.at<float>(0, j) = float(m);
    s.stddev.at<float>(0, j) = sd > 1e-6 * std::max(1.0, std::fabs(m)) ? float(sd) : 1.0f;
  }
  return s;
}

cv::Mat Standardiser::apply(const cv::Mat& samples) const {
  CV_Assert(samples.type() == CV_32F && samples.cols == mean.cols);
  cv::Mat out(samples.rows, samples.cols, CV_32F);
  for (int i = 0; i < samples.rows; ++i) {
    const float* in = samples.ptr<float>(i);
    float* o = out.ptr<float>(i);
    const float* m = mean.ptr<float>(0);
    const float* sd = stddev.ptr<float>(0);
    for (int j = 0; j < samples.cols; ++j) o[j] = (in[j] - m[j]) / sd[j];
  }
  return out;
}

}  // namespace heatcover::classify
