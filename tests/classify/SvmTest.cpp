#include "classify/Svm.hpp"

#include <gtest/gtest.h>

#include <random>

#include "classify/Standardiser.hpp"

using namespace heatcover::classify;

namespace {
// n points per class around separate centres in 4-D, class k centred at k*spread.
void blobs(const std::vector<int>& per_class, double spread, cv::Mat& x, std::vector<int>& y, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  int n = 0;
  for (int c : per_class) n += c;
  x.create(n, 4, CV_32F);
  y.clear();
  int i = 0;
  for (size_t k = 0; k < per_class.size(); ++k)
    for (int j = 0; j < per_class[k]; ++j, ++i) {
      for (int d = 0; d < 4; ++d) x.at<float>(i, d) = float((d == int(k % 4) ? spread : 0.0) + noise(rng));
      y.push_back(int(k));
    }
}
}  // namespace

TEST(Svm, StratifiedFoldsAreBalanced) {
  std::vector<int> labels(100, 0);
  for (int i = 70; i < 100; ++i) labels[size_t(i)] = 1;
  const auto fold = stratified_folds(labels, 2, 5, 7);
  for (int f = 0; f < 5; ++f) {
    int n0 = 0, n1 = 0;
    for (size_t i = 0; i < labels.size(); ++i)
      if (fold[i] == f) (labels[i] ? n1 : n0)++;
    EXPECT_EQ(n0 + n1, 20);
    EXPECT_GE(n1, 5);
    EXPECT_LE(n1, 7);
  }
  EXPECT_EQ(fold, stratified_folds(labels, 2, 5, 7));  // deterministic
}

TEST(Svm, GroupFoldsKeepGroupsTogether) {
  std::vector<int> labels, groups;
  for (int g = 0; g < 20; ++g)
    for (int i = 0; i < 6; ++i) {
      labels.push_back(g % 2);
      groups.push_back(g);
    }
  const auto fold = group_folds(labels, groups, 2, 5, 3);
  std::vector<int> size(5, 0);
  for (size_t i = 0; i < labels.size(); ++i) {
    EXPECT_EQ(fold[i], fold[size_t(groups[i]) * 6]) << "group " << groups[i] << " split across folds";
    ++size[size_t(fold[i])];
  }
  for (int s : size) EXPECT_EQ(s, 24);  // 4 groups of 6 per fold
  cv::Mat x(int(labels.size()), 4, CV_32F);
  cv::randn(x, 0.0, 1.0);
  for (size_t i = 0; i < labels.size(); ++i) x.at<float>(int(i), 0) += labels[i] ? 6.0f : 0.0f;
  CrossValidation cv;
  train_svm(x, labels, 2, SvmOptions{}, &cv, heatcover::no_progress(), &groups);
  EXPECT_GT(cv.accuracy, 0.95);
}

TEST(Svm, SeparableClassesGetPerfectCrossValidation) {
  cv::Mat x;
  std::vector<int> y;
  blobs({40, 40, 40}, 12.0, x, y);
  const Standardiser s = Standardiser::fit(x);
  CrossValidation cv;
  const TrainedSvm t = train_svm(s.apply(x), y, 3, SvmOptions{}, &cv);
  EXPECT_DOUBLE_EQ(cv.accuracy, 1.0);
  EXPECT_EQ(cv.folds, 5);
  EXPECT_EQ(cv.candidates, 54);  // 9 C x 6 gamma
  ASSERT_EQ(cv.confusion.size(), 3u);
  EXPECT_EQ(cv.confusion[1][1], 40);
  EXPECT_GT(t.c, 0);
  EXPECT_GT(t.gamma, 0);
  const auto pred = predict_svm(*t.svm, s.apply(x));
  EXPECT_EQ(pred, y);
}

TEST(Svm, OverlappingClassesScoreBelowOneAndMetricsAgree) {
  cv::Mat x;
  std::vector<int> y;
  blobs({60, 60}, 1.5, x, y, 3);
  CrossValidation cv;
  train_svm(Standardiser::fit(x).apply(x), y, 2, SvmOptions{}, &cv);
  EXPECT_LT(cv.accuracy, 1.0);
  EXPECT_GT(cv.accuracy, 0.6);
  // Recall recomputed from the confusion matrix.
  const double r0 = double(cv.confusion[0][0]) / (cv.confusion[0][0] + cv.confusion[0][1]);
  EXPECT_DOUBLE_EQ(cv.recall[0], r0);
  const double p1 = double(cv.confusion[1][1]) / (cv.confusion[0][1] + cv.confusion[1][1]);
  EXPECT_DOUBLE_EQ(cv.precision[1], p1);
  int total = 0;
  for (const auto& row : cv.confusion)
    for (int v : row) total += v;
  EXPECT_EQ(total, 120);
}

TEST(Svm, ClassWeightsRescueTheMinorityClass) {
  // 300 vs 12 overlapping samples: unweighted, the minority class is mostly swallowed.
  cv::Mat x;
  std::vector<int> y;
  blobs({300, 12}, 2.0, x, y, 11);
  const cv::Mat xs = Standardiser::fit(x).apply(x);
  SvmOptions o;
  o.c_values = {1};
  o.gamma_factors = {1};
  CrossValidation weighted, plain;
  train_svm(xs, y, 2, o, &weighted);
  o.balance_classes = false;
  train_svm(xs, y, 2, o, &plain);
  EXPECT_GT(weighted.recall[1], plain.recall[1]);
}

TEST(Standardiser, ZeroMeanUnitVarianceAndConstantColumns) {
  cv::Mat x = (cv::Mat_<float>(4, 2) << 1, 5, 2, 5, 3, 5, 4, 5);
  const Standardiser s = Standardiser::fit(x);
  const cv::Mat z = s.apply(x);
  EXPECT_FLOAT_EQ(s.mean.at<float>(0, 0), 2.5f);
  EXPECT_FLOAT_EQ(s.stddev.at<float>(0, 1), 1.0f);  // constant column
  EXPECT_FLOAT_EQ(z.at<float>(0, 1), 0.0f);
  double sum2 = 0;
  for (int i = 0; i < 4; ++i) sum2 += z.at<float>(i, 0) * z.at<float>(i, 0);
  EXPECT_NEAR(sum2 / 4, 1.0, 1e-6);
}
