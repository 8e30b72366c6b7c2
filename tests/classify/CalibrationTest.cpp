// Platt sigmoids, pairwise coupling, calibrated pairwise SVMs, the novelty test, the
// choice of cells to label next and the model warnings, on small synthetic data.
#include "classify/Calibration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "classify/Classify.hpp"
#include "classify/Suggest.hpp"
#include "classify/Svm.hpp"

using namespace heatcover;
using namespace heatcover::classify;

TEST(Platt, RecoversAKnownSigmoid) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3, 3), coin(0, 1);
  PlattSigmoid truth;
  truth.a = -2.0;
  truth.b = 0.5;
  std::vector<double> f;
  std::vector<uint8_t> y;
  for (int i = 0; i < 4000; ++i) {
    f.push_back(u(rng));
    y.push_back(coin(rng) < truth.probability(f.back()));
  }
  const PlattSigmoid fit = fit_platt(f, y);
  EXPECT_NEAR(fit.a, truth.a, 0.3);
  EXPECT_NEAR(fit.b, truth.b, 0.3);
  // One class only: the smoothed prior, whatever the decision value.
  const PlattSigmoid flat = fit_platt({-1, 0, 1}, {0, 0, 0});
  EXPECT_DOUBLE_EQ(flat.probability(-5), flat.probability(5));
  EXPECT_LT(flat.probability(0), 0.3);
}

TEST(PairwiseCoupling, RecoversConsistentProbabilities) {
  const std::vector<double> p = {0.6, 0.3, 0.1};
  std::vector<std::vector<double>> r(3, std::vector<double>(3, 0.5));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) r[size_t(i)][size_t(j)] = p[size_t(i)] / (p[size_t(i)] + p[size_t(j)]);
  const std::vector<double> q = couple_pairwise(r, {1, 1, 1});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(q[size_t(i)], p[size_t(i)], 0.01);
  // An inactive class gets 0 and the others still sum to 1.
  const std::vector<double> q2 = couple_pairwise(r, {1, 0, 1});
  EXPECT_EQ(q2[1], 0.0);
  EXPECT_NEAR(q2[0] + q2[2], 1.0, 1e-9);
  EXPECT_NEAR(q2[0], 0.6 / 0.7, 0.01);
}

TEST(ConfidenceMap, IsotonicFitRecoversAnOverconfidentScoreAndKeepsTheClass) {
  // Confidence c is right with probability c^2 (overconfident everywhere but at 1).
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.34, 1.0), coin(0, 1);
  std::vector<double> c;
  std::vector<uint8_t> right;
  for (int i = 0; i < 6000; ++i) {
    c.push_back(u(rng));
    right.push_back(coin(rng) < c.back() * c.back());
  }
  const ConfidenceMap m = fit_confidence_map(c, right);
  ASSERT_GE(m.x.size(), 5u);
  for (size_t k = 1; k < m.x.size(); ++k) {
    EXPECT_GT(m.x[k], m.x[k - 1]);
    EXPECT_GE(m.y[k], m.y[k - 1]);
  }
  for (double v : {0.45, 0.6, 0.75, 0.9}) EXPECT_NEAR(m.map(v), v * v, 0.06) << v;
  // Applied to probability rows: the top class keeps its rank, the rows still sum to 1.
  cv::Mat p = (cv::Mat_<float>(3, 3) << 0.6f, 0.3f, 0.1f, 0.2f, 0.45f, 0.35f, 0.05f, 0.05f, 0.9f);
  const cv::Mat before = p.clone();
  m.apply(p);
  for (int r = 0; r < 3; ++r) {
    int a = 0, b = 0;
    cv::minMaxIdx(before.row(r), nullptr, nullptr, nullptr, &a);
    cv::minMaxIdx(p.row(r), nullptr, nullptr, nullptr, &b);
    EXPECT_EQ(a, b) << r;
    EXPECT_NEAR(cv::sum(p.row(r))[0], 1.0, 1e-5);
  }
  // Mapped, but never below the share at which the runner-up (0.3 of the 0.4 left) ties.
  EXPECT_NEAR(p.at<float>(0, 0), std::max(m.map(0.6), 0.3 / 0.7 + 1e-4), 1e-6);
  EXPECT_LT(p.at<float>(0, 0), 0.6f);  // overconfident: lowered
  // The second row: 0.45 maps near 0.2, below the runner-up's share; the class stays.
  EXPECT_GT(p.at<float>(1, 1), p.at<float>(1, 2));
  // Too few samples: the identity.
  EXPECT_TRUE(fit_confidence_map({0.5, 0.9}, {0, 1}).empty());
  EXPECT_DOUBLE_EQ(ConfidenceMap{}.map(0.37), 0.37);
}

TEST(ConfidenceMap, OneRegionsLuckDoesNotBendTheMap) {
  // Out-of-fold scores come in regions: 40 regions of 15 cells, each region at one
  // confidence, its cells right at that rate give or take a region's own luck (calibrated
  // on average, lumpy region by region). Blocks of 20 cells follow single regions; blocks of
  // a sixth of the cells average several, and the map stays nearer the identity. Eight
  // draws of such labels.
  auto worst = [](const ConfidenceMap& m) {
    double w = 0;
    for (double v = 0.35; v <= 0.95; v += 0.05) w = std::max(w, std::abs(m.map(v) - v));
    return w;
  };
  double coarse_sum = 0, fine_sum = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.3, 1.0), coin(0, 1), luck(-0.3, 0.3);
    std::vector<double> c;
    std::vector<uint8_t> right;
    for (int region = 0; region < 40; ++region) {
      const double conf = u(rng), rate = std::clamp(conf + luck(rng), 0.0, 1.0);
      for (int i = 0; i < 15; ++i) {
        c.push_back(conf + 1e-4 * i);
        right.push_back(coin(rng) < rate);
      }
    }
    const ConfidenceMap coarse = fit_confidence_map(c, right), fine = fit_confidence_map(c, right, 20, 0);
    ASSERT_FALSE(coarse.empty()) << seed;
    EXPECT_LE(coarse.x.size(), 6u) << seed;
    EXPECT_GT(fine.x.size(), coarse.x.size()) << seed;
    coarse_sum += worst(coarse);
    fine_sum += worst(fine);
  }
  // Measured: 0.079 against 0.120 (the largest |map(v) - v| over v, averaged over the draws).
  EXPECT_LT(coarse_sum, 0.8 * fine_sum) << coarse_sum / 8 << " against " << fine_sum / 8;
  EXPECT_LT(coarse_sum / 8, 0.1);
}

TEST(Reliability, EqualWidthAndEqualMassBins) {
  // 20 cells: 10 at confidence 0.95 (9 right), 10 at 0.55 (5 right).
  cv::Mat p(20, 2, CV_32F);
  std::vector<int> y;
  for (int i = 0; i < 20; ++i) {
    const float c = i < 10 ? 0.95f : 0.55f;
    p.at<float>(i, 0) = c;
    p.at<float>(i, 1) = 1 - c;
    y.push_back(i < 10 ? (i < 9 ? 0 : 1) : (i < 15 ? 0 : 1));
  }
  const Reliability r = reliability(p, y);
  ASSERT_EQ(r.bins.size(), 10u);
  EXPECT_EQ(r.bins[9].cells, 10);
  EXPECT_EQ(r.bins[5].cells, 10);
  EXPECT_NEAR(r.mean_bin_gap, (0.05 + 0.05) / 2, 1e-6);
  EXPECT_NEAR(r.ece, 0.05, 1e-6);
  ASSERT_EQ(r.mass_bins.size(), 10u);
  for (const auto& b : r.mass_bins) EXPECT_EQ(b.cells, 2);
}

namespace {
// Three overlapping Gaussian classes in 4-D, in 10 groups ("regions") each.
void blobs(cv::Mat& x, std::vector<int>& y, std::vector<int>& group, int per_class, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  x.create(3 * per_class, 4, CV_32F);
  y.clear();
  group.clear();
  for (int i = 0; i < 3 * per_class; ++i) {
    const int k = i % 3;
    for (int d = 0; d < 4; ++d) x.at<float>(i, d) = noise(rng) + (d == k ? 1.5f : 0.0f);
    y.push_back(k);
    group.push_back(i / 3 % 10);
  }
}
// The blobs and their groups in 5 folds (group % 5).
std::vector<int> blobs_in_folds(cv::Mat& x, std::vector<int>& y, int per_class = 150, uint64_t seed = 7) {
  std::vector<int> group, fold;
  blobs(x, y, group, per_class, seed);
  for (int g : group) fold.push_back(g % 5);
  return fold;
}
}  // namespace

TEST(CalibratedSvm, ProbabilitiesSumToOneAndAreCalibratedOnHeldOutFolds) {
  cv::Mat x;
  std::vector<int> y;
  const std::vector<int> fold = blobs_in_folds(x, y);
  Calibration cal;
  const PairwiseModel m = train_calibrated(x, y, 3, 1.0, 0.25, true, fold, 5, &cal);
  ASSERT_EQ(m.pairs.size(), 3u);
  const cv::Mat p = m.probabilities(x);
  for (int i = 0; i < p.rows; ++i) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p.at<float>(i, k), 0.0f);
      sum += p.at<float>(i, k);
    }
    EXPECT_NEAR(sum, 1.0, 1e-4);
  }
  // Overlapping classes: about 75% right; the probabilities say so (ECE small).
  EXPECT_GT(cal.accuracy, 0.6);
  EXPECT_LT(cal.accuracy, 0.95);
  EXPECT_LT(cal.ece, 0.08);
  EXPECT_GT(cal.before_map.ece, 0.0);
  EXPECT_FALSE(m.confidence_map.empty());
  int binned = 0;
  for (const auto& b : cal.bins) binned += b.cells;
  EXPECT_EQ(binned, x.rows);
  // Same input, same output.
  Calibration again;
  const PairwiseModel m2 = train_calibrated(x, y, 3, 1.0, 0.25, true, fold, 5, &again);
  EXPECT_EQ(cv::norm(m2.probabilities(x), p, cv::NORM_INF), 0.0);
  EXPECT_EQ(again.ece, cal.ece);
}

TEST(PairWeights, EachPairsSvmWeighsTheFeaturesThatSeparateItsTwoClasses) {
  // Class 0 at (0, 0), class 1 at (2, 0), class 2 at (2, 2) in the first two features, six
  // features of noise after them: feature 0 separates the pair (0, 1) and not (1, 2),
  // feature 1 the other way round.
  std::mt19937_64 rng(11);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  const int n = 450, d = 8;
  cv::Mat x(n, d, CV_32F);
  std::vector<int> y, fold;
  for (int i = 0; i < n; ++i) {
    const int k = i % 3;
    for (int c = 0; c < d; ++c) x.at<float>(i, c) = noise(rng) * (c < 2 ? 0.6f : 1.0f);
    x.at<float>(i, 0) += k >= 1 ? 2.0f : 0.0f;
    x.at<float>(i, 1) += k == 2 ? 2.0f : 0.0f;
    y.push_back(k);
    fold.push_back(i / 3 % 5);
  }
  Calibration with, without;
  const PairwiseModel w = train_calibrated(x, y, 3, 1.0, 0.25, true, fold, 5, &with, ForestOptions{0.0}, nullptr, true);
  const PairwiseModel u = train_calibrated(x, y, 3, 1.0, 0.25, true, fold, 5, &without);
  EXPECT_TRUE(u.pair_weights.empty());
  ASSERT_EQ(w.pair_weights.size(), 3u);
  for (size_t m = 0; m < 3; ++m) {
    ASSERT_EQ(w.pair_weights[m].size(), size_t(d));
    double sq = 0;
    for (float v : w.pair_weights[m]) sq += double(v) * v;
    EXPECT_NEAR(sq / d, 1.0, 1e-4);  // sqrt(F / mean F): the mean square is 1
  }
  // class_pairs: (0, 1), (0, 2), (1, 2).
  ASSERT_EQ(w.pairs[0].i, 0);
  ASSERT_EQ(w.pairs[0].j, 1);
  ASSERT_EQ(w.pairs[2].i, 1);
  ASSERT_EQ(w.pairs[2].j, 2);
  const auto& w01 = w.pair_weights[0];
  const auto& w12 = w.pair_weights[2];
  EXPECT_GT(w01[0], 2 * w01[1]);
  EXPECT_GT(w12[1], 2 * w12[0]);
  for (int c = 2; c < d; ++c) {
    EXPECT_LT(w01[size_t(c)], 0.5f * w01[0]) << c;
    EXPECT_LT(w12[size_t(c)], 0.5f * w12[1]) << c;
  }
  // The weights reach the decision values: the probabilities differ from the unweighted
  // model's, still sum to 1, and the held-out folds are classified at least as well.
  const cv::Mat pw = w.probabilities(x), pu = u.probabilities(x);
  EXPECT_GT(cv::norm(pw, pu, cv::NORM_INF), 1e-3);
  for (int i = 0; i < pw.rows; ++i) EXPECT_NEAR(cv::sum(pw.row(i))[0], 1.0, 1e-4);
  EXPECT_GE(with.accuracy, without.accuracy);
  EXPECT_GT(with.accuracy, 0.85);
  // Reproducible.
  const PairwiseModel w2 = train_calibrated(x, y, 3, 1.0, 0.25, true, fold, 5, nullptr, ForestOptions{0.0}, nullptr, true);
  EXPECT_EQ(cv::norm(w2.probabilities(x), pw, cv::NORM_INF), 0.0);
}

TEST(Forest, VoteSharesBlendAndCalibrateOnHeldOutFolds) {
  cv::Mat x;
  std::vector<int> y;
  const std::vector<int> fold = blobs_in_folds(x, y);
  // The forest alone: vote shares sum to 1 and mostly name the true class.
  ForestOptions fo;
  const auto rf = fit_forest(x, y, 3, fo, true);
  ASSERT_TRUE(rf);
  const cv::Mat v = forest_probabilities(*rf, x, 3);
  int right = 0;
  for (int i = 0; i < v.rows; ++i) {
    EXPECT_NEAR(cv::sum(v.row(i))[0], 1.0, 1e-5);
    cv::Point top;
    cv::minMaxLoc(v.row(i), nullptr, nullptr, nullptr, &top);
    right += top.x == y[size_t(i)];
  }
  EXPECT_GT(right, int(0.9 * v.rows));  // its own training cells
  // One class only: no forest.
  EXPECT_FALSE(fit_forest(x.rowRange(0, 3), std::vector<int>(3, 1), 3, fo, true));
  // The blend: a weighted mean, renormalised.
  cv::Mat a = (cv::Mat_<float>(1, 3) << 1, 0, 0), b = (cv::Mat_<float>(1, 3) << 0, 0.5f, 0.5f);
  blend_probabilities(a, b, 0.25);
  EXPECT_NEAR(a.at<float>(0, 0), 0.75, 1e-6);
  EXPECT_NEAR(a.at<float>(0, 1), 0.125, 1e-6);
  // In the calibrated model: the forest is kept with its weight, the probabilities sum to
  // 1, differ from the SVMs' alone, are calibrated on the folds and are reproducible.
  Calibration cal, svm_only;
  const PairwiseModel m = train_calibrated(x, y, 3, 1.0, 0.25, true, fold, 5, &cal, fo);
  const PairwiseModel s = train_calibrated(x, y, 3, 1.0, 0.25, true, fold, 5, &svm_only);
  ASSERT_TRUE(m.forest);
  EXPECT_DOUBLE_EQ(m.forest_weight, 0.5);
  EXPECT_FALSE(s.forest);
  const cv::Mat p = m.probabilities(x);
  for (int i = 0; i < p.rows; ++i) EXPECT_NEAR(cv::sum(p.row(i))[0], 1.0, 1e-4);
  EXPECT_GT(cv::norm(p, s.probabilities(x), cv::NORM_INF), 1e-3);
  EXPECT_GT(cal.accuracy, 0.6);
  EXPECT_LT(cal.ece, 0.1);
  Calibration again;
  const PairwiseModel m2 = train_calibrated(x, y, 3, 1.0, 0.25, true, fold, 5, &again, fo);
  EXPECT_EQ(cv::norm(m2.probabilities(x), p, cv::NORM_INF), 0.0);
  EXPECT_EQ(again.ece, cal.ece);
}

TEST(SpatialStep, NeighboursPullALoneCellAndTheCalibrationSeesIt) {
  // Three cells: the first has two neighbours that say class 1, the last none.
  const cv::Mat p = (cv::Mat_<float>(3, 2) << 0.8f, 0.2f, 0.0f, 1.0f, 0.6f, 0.4f);
  const cv::Mat q = (cv::Mat_<float>(2, 2) << 0.0f, 1.0f, 0.2f, 0.8f);
  const cv::Mat s = smooth_with_neighbours(p, q, {{0, 1}, {1}, {}}, 0.5);
  EXPECT_NEAR(s.at<float>(0, 0), 0.5 * 0.8 + 0.5 * 0.1, 1e-6);  // 0.45: class 1 wins now
  EXPECT_NEAR(s.at<float>(0, 1), 0.5 * 0.2 + 0.5 * 0.9, 1e-6);
  EXPECT_NEAR(s.at<float>(1, 0), 0.1, 1e-6);
  EXPECT_NEAR(s.at<float>(2, 0), 0.6, 1e-6);  // no neighbour: unchanged
  EXPECT_EQ(cv::norm(smooth_with_neighbours(p, q, {{0, 1}, {1}, {}}, 0.0), p, cv::NORM_INF), 0.0);

  // In the calibration: samples on a line, each with its two line neighbours as context
  // (rows of the context = the samples themselves). Groups of 5 consecutive samples share
  // a class, so the neighbours mostly agree.
  std::mt19937_64 rng(3);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  const int n = 300;
  cv::Mat x(n, 3, CV_32F);
  std::vector<int> y, fold;
  for (int i = 0; i < n; ++i) {
    const int k = (i / 5) % 3;
    for (int d = 0; d < 3; ++d) x.at<float>(i, d) = noise(rng) + (d == k ? 1.2f : 0.0f);
    y.push_back(k);
    fold.push_back((i / 15) % 5);
  }
  SpatialContext ctx;
  ctx.weight = 0.3;
  ctx.x = x;
  for (int i = 0; i < n; ++i) {
    std::vector<int> nb;
    if (i > 0) nb.push_back(i - 1);
    if (i + 1 < n) nb.push_back(i + 1);
    ctx.neighbours.push_back(nb);
  }
  Calibration with, without, zero;
  const PairwiseModel a = train_calibrated(x, y, 3, 1.0, 0.3, true, fold, 5, &with, ForestOptions{0.0}, &ctx);
  const PairwiseModel b = train_calibrated(x, y, 3, 1.0, 0.3, true, fold, 5, &without);
  EXPECT_DOUBLE_EQ(a.neighbour_weight, 0.3);
  EXPECT_DOUBLE_EQ(b.neighbour_weight, 0.0);
  // Neighbours of one class help: more right on the held-out folds, and the map is fitted
  // on the smoothed probabilities (a different map).
  EXPECT_GT(with.accuracy, without.accuracy);
  EXPECT_NE(a.confidence_map.x, b.confidence_map.x);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(cv::sum(with.oof_probabilities.row(i))[0], 1.0, 1e-4);
  // Weight 0: the same as no context at all.
  ctx.weight = 0;
  const PairwiseModel c = train_calibrated(x, y, 3, 1.0, 0.3, true, fold, 5, &zero, ForestOptions{0.0}, &ctx);
  EXPECT_EQ(zero.mean_bin_gap, without.mean_bin_gap);
  EXPECT_EQ(cv::norm(c.probabilities(x), b.probabilities(x), cv::NORM_INF), 0.0);
}

TEST(Novelty, FarCellsAreBeyondTheThresholdLabelledOnesAreNot) {
  cv::Mat x;
  std::vector<int> y;
  const std::vector<int> fold = blobs_in_folds(x, y, 60, 11);
  const NoveltyModel nm = fit_novelty(x, fold);
  ASSERT_GT(nm.threshold, 0);
  cv::Mat far(5, 4, CV_32F, cv::Scalar(12.0f));
  for (float d : nm.distance(far)) EXPECT_GT(d, nm.threshold);
  int beyond = 0;
  for (float d : nm.distance(x)) beyond += d > nm.threshold;
  EXPECT_EQ(beyond, 0);  // a labelled cell is its own nearest neighbour
}

TEST(Novelty, FisherWeightsMeasureDistanceInTheFeaturesThatSeparateTheClasses) {
  // Feature 0 tells two classes apart (means -2 and +2, spread 0.3); feature 1 varies as
  // much in both classes (spread 1) and says nothing of the class.
  std::mt19937 rng(5);
  std::normal_distribution<float> narrow(0.0f, 0.3f), wide(0.0f, 1.0f);
  const int n = 200;
  cv::Mat x(n, 2, CV_32F);
  std::vector<int> y, fold;
  for (int i = 0; i < n; ++i) {
    y.push_back(i % 2);
    fold.push_back((i / 2) % 5);
    x.at<float>(i, 0) = (i % 2 ? 2.0f : -2.0f) + narrow(rng);
    x.at<float>(i, 1) = wide(rng);
  }
  const std::vector<float> w = fisher_weights(x, y, 2);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_GT(w[0], 5 * w[1]);
  EXPECT_NEAR(w[0] * w[0] + w[1] * w[1], 2.0, 1e-4);  // mean squared scale 1
  const NoveltyModel plain = fit_novelty(x, fold);
  const NoveltyModel weighted = fit_novelty(x, fold, 5, 0.99, w);
  EXPECT_EQ(weighted.weights, w);
  // A cell of class 1 whose noise feature lies far out: unknown to the plain distance,
  // known to the weighted one.
  cv::Mat odd_noise = (cv::Mat_<float>(1, 2) << 2.0f, 6.0f);
  EXPECT_GT(plain.distance(odd_noise)[0], plain.threshold);
  EXPECT_LT(weighted.distance(odd_noise)[0], weighted.threshold);
  // Far out in the feature that separates the classes: unknown to both.
  cv::Mat odd_class = (cv::Mat_<float>(1, 2) << 9.0f, 0.0f);
  EXPECT_GT(plain.distance(odd_class)[0], plain.threshold);
  EXPECT_GT(weighted.distance(odd_class)[0], weighted.threshold);
  // Labelled cells (each its own nearest neighbour) are beyond the 99th percentile of the
  // held-out distances about as rarely as that says.
  int beyond = 0;
  for (float d : weighted.distance(x)) beyond += d > weighted.threshold;
  EXPECT_LE(beyond, n / 100);
}

namespace {
// A 20 x 20 grid of 40 m cells, and candidates where every cell is usable, unlabelled,
// known and at confidence 0.9.
geo::CellGrid grid_20() {
  geo::CellGrid g;
  g.rows = 20;
  g.cols = 20;
  g.cell_size_m = 40;
  return g;
}

SuggestCandidates plain_candidates() {
  SuggestCandidates c;
  c.usable.assign(400, 1);
  c.labelled.assign(400, 0);
  c.unknown.assign(400, 0);
  c.confidence.assign(400, 0.9f);
  return c;
}
}  // namespace

TEST(Suggest, UnknownFirstLeastConfidentNextSpreadAndNeverLabelled) {
  const geo::CellGrid g = grid_20();
  SuggestCandidates c = plain_candidates();
  // A low-confidence patch in one corner; labelled cells with the lowest confidence.
  for (int r = 0; r < 5; ++r)
    for (int col = 0; col < 5; ++col) c.confidence[size_t(r * 20 + col)] = 0.3f + 0.01f * float(r + col);
  c.labelled[0] = 1;
  c.confidence[0] = 0.0f;
  c.unknown[size_t(19 * 20 + 19)] = 1;
  const std::vector<int> s = suggest_cells(g, c, 10);
  ASSERT_EQ(s.size(), 10u);
  EXPECT_EQ(s[0], 19 * 20 + 19);  // the unknown cell first
  for (int i : s) EXPECT_EQ(c.labelled[size_t(i)], 0);
  // Spread: not ten neighbours of the low-confidence patch.
  int in_patch = 0;
  for (int i : s) in_patch += i / 20 < 5 && i % 20 < 5;
  EXPECT_LE(in_patch, 4);  // at most 4 fit in 5 x 5 cells at the spacing 0.5 sqrt(400 / 10)
  for (size_t a = 0; a < s.size(); ++a)
    for (size_t b = a + 1; b < s.size(); ++b) {
      const int dr = s[a] / 20 - s[b] / 20, dc = s[a] % 20 - s[b] % 20;
      EXPECT_GE(dr * dr + dc * dc, 9) << s[a] << " " << s[b];
    }
  EXPECT_EQ(suggest_cells(g, c, 10), s);  // deterministic
  // More than the spacing allows: the spacing shrinks until N cells are found.
  EXPECT_EQ(suggest_cells(g, c, 399).size(), 399u);
}

TEST(Suggest, ASecondPlaceOfALonelyClassComesFirstSpreadAndThenTheRest) {
  const geo::CellGrid g = grid_20();
  SuggestCandidates c = plain_candidates();
  c.unknown[size_t(19 * 20 + 19)] = 1;
  // The sought class is likeliest in a patch at rows 10-12, cols 10-12 (the centre cell
  // most), and at a labelled cell, which is never suggested.
  c.second_place.assign(400, 0.01f);
  for (int r = 10; r <= 12; ++r)
    for (int col = 10; col <= 12; ++col) c.second_place[size_t(r * 20 + col)] = 0.5f;
  c.second_place[size_t(11 * 20 + 11)] = 0.7f;
  c.labelled[size_t(5 * 20 + 5)] = 1;
  c.second_place[size_t(5 * 20 + 5)] = 0.9f;
  c.second_place_count = 2;
  int sought = -1;
  const std::vector<int> s = suggest_cells(g, c, 10, &sought);
  ASSERT_EQ(s.size(), 10u);
  EXPECT_EQ(sought, 2);
  EXPECT_EQ(s[0], 11 * 20 + 11);
  // The second is the next likeliest outside the spacing (0.5 sqrt(400 / 10) = 3.2 cells),
  // not a neighbour of the first: the whole patch is nearer than that, so a 0.01 cell.
  const int dr = s[1] / 20 - 11, dc = s[1] % 20 - 11;
  EXPECT_GE(dr * dr + dc * dc, 10) << s[1];
  EXPECT_EQ(s[2], 19 * 20 + 19);  // then the unknown cell, as without a sought class
  for (int i : s) EXPECT_NE(i, 5 * 20 + 5);
  // Without second_place the choice is the plain one, and says none was sought.
  SuggestCandidates plain = c;
  plain.second_place.clear();
  const std::vector<int> p = suggest_cells(g, plain, 10, &sought);
  EXPECT_EQ(sought, 0);
  EXPECT_EQ(p[0], 19 * 20 + 19);
  EXPECT_EQ(suggest_cells(g, c, 10), s);  // deterministic
}

TEST(Suggest, SecondPlaceScoresSeekOnlyClassesOfOneRegionAwayFromTheirLabels) {
  geo::CellGrid g;
  g.rows = 10;
  g.cols = 10;
  g.cell_size_m = 40;
  // Class 0 labelled in two regions, class 1 (the pond) in one, at row 0, col 0-1.
  std::vector<int> label_of_cell(100, -1);
  label_of_cell[0] = label_of_cell[1] = 1;
  label_of_cell[55] = label_of_cell[99] = 0;
  // Every cell usable but the last row; p(class 1) grows with the cell index.
  std::vector<int> usable_index;
  for (int i = 0; i < 90; ++i) usable_index.push_back(i);
  cv::Mat p(90, 2, CV_32F);
  for (int i = 0; i < 90; ++i) {
    p.at<float>(i, 1) = 0.001f * float(i);
    p.at<float>(i, 0) = 1.0f - p.at<float>(i, 1);
  }
  SecondPlace s = second_place_scores(g, label_of_cell, p, usable_index, {2, 1});
  EXPECT_EQ(s.classes, 1);
  ASSERT_EQ(s.score.size(), 100u);
  EXPECT_EQ(s.score[0], 0.0f);               // labelled
  EXPECT_EQ(s.score[2 * 10 + 3], 0.0f);      // two cells from the pond's labels
  EXPECT_EQ(s.class_of[2 * 10 + 3], -1);
  EXPECT_FLOAT_EQ(s.score[2 * 10 + 4], 0.024f);  // three cells away
  EXPECT_EQ(s.class_of[2 * 10 + 4], 1);
  EXPECT_FLOAT_EQ(s.score[3 * 10], 0.030f);  // three rows below
  EXPECT_EQ(s.score[55], 0.0f);              // labelled (class 0)
  EXPECT_EQ(s.score[95], 0.0f);              // not usable
  // Class 0's regions are two: with both classes in two regions nothing is sought.
  s = second_place_scores(g, label_of_cell, p, usable_index, {2, 2});
  EXPECT_EQ(s.classes, 0);
  EXPECT_TRUE(s.score.empty());
}

TEST(ModelWarnings, NamesChanceLevelAndOneClassEverywhere) {
  ClassifyOptions o;
  ClassifyResult r;
  r.trained = true;
  r.model_classes = {"building", "tree"};
  r.calibration.balanced_accuracy = 0.55;  // chance is 0.5; 1.5 x chance = 0.75
  r.predicted_per_class = {990, 10};
  const std::vector<std::string> w = model_warnings(r, o);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("not clearly better than chance"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("55.0%"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("'building' for 99.0%"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("labels"), std::string::npos) << w[1];
  r.calibration.balanced_accuracy = 0.9;
  r.predicted_per_class = {600, 400};
  EXPECT_TRUE(model_warnings(r, o).empty());
}

TEST(ModelWarnings, NameAClassOfOneRegionAndAClassTheFoldsMostlyMiss) {
  ClassifyOptions o;
  ClassifyResult r;
  r.trained = true;
  r.model_classes = {"building", "road", "tree", "water"};
  r.calibration.balanced_accuracy = 0.7;
  r.predicted_per_class = {400, 200, 300, 100};
  r.regions_per_class = {4, 3, 5, 1};
  // rows = labelled class: road found in 9 of 20 (10 read as building), water never.
  r.calibration.confusion = {{50, 3, 2, 0}, {10, 9, 1, 0}, {1, 0, 60, 0}, {0, 0, 4, 0}};
  std::vector<std::string> w = model_warnings(r, o);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("region folds find 'road' in 9 of its 20 labelled cells (45.0%; 10 read as 'building')"),
            std::string::npos)
      << w[0];
  EXPECT_NE(w[1].find("'water' is labelled in one region only (4 cells)"), std::string::npos) << w[1];
  EXPECT_NE(w[1].find("second place"), std::string::npos) << w[1];
  // Half found is not "fewer than half"; a second water region lifts its warning.
  r.calibration.confusion[1] = {9, 10, 1, 0};
  r.regions_per_class[3] = 2;
  r.calibration.confusion[3] = {0, 0, 1, 3};
  EXPECT_TRUE(model_warnings(r, o).empty());
  // A second region that the folds still miss is named as such.
  r.calibration.confusion[3] = {0, 0, 4, 0};
  w = model_warnings(r, o);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("find 'water' in 0 of its 4 labelled cells (0.0%; 4 read as 'tree')"), std::string::npos)
      << w[0];
}
