#pragma once
// Calibrated class probabilities and the novelty ("unknown terrain") test: one RBF SVM per
// pair of classes (features scaled per pair by their Fisher scores), Platt sigmoids on the
// pairs' decision values, pairwise coupling into class probabilities (Wu, Lin & Weng 2004),
// then a monotone confidence map; novelty is the Fisher-weighted distance to the 5 nearest
// labelled cells against a threshold.
// The one idea: every calibration is fitted on out-of-fold values over whole labelled
// regions, so the probabilities say how often the model is right on terrain it has not seen.
// The method: docs/classifier.md; how it came to be: docs/experiments/file-comments.md.
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <cstdint>
#include <vector>

namespace heatcover::classify {

struct PlattSigmoid {
  double a = -1, b = 0;
  double probability(double decision) const;
};

// Fits A, B to decision values f and 0/1 targets (Newton with backtracking).
PlattSigmoid fit_platt(const std::vector<double>& decision, const std::vector<uint8_t>& positive);

// Top-label recalibration: confidence (largest class probability) -> the accuracy seen
// at that confidence on held-out regions, piecewise linear between the knots of an
// isotonic (pool-adjacent-violators) fit, constant beyond them. The most probable class
// gets the mapped confidence and the other classes share the rest in their old
// proportions, so the most probable class of a cell never changes. Empty = identity.
struct ConfidenceMap {
  std::vector<double> x, y;  // knots: x ascending, y non-decreasing, both in [0, 1]
  bool empty() const { return x.empty(); }
  double map(double confidence) const;
  // In place, every row (class probabilities summing to 1) of a CV_32F matrix.
  void apply(cv::Mat& probabilities) const;
};

// Isotonic fit of right (0/1) on confidence; blocks of fewer than min_cells cells, or of
// fewer than N / max_blocks (0 = no such bound), are pooled with a neighbour, block
// accuracies are smoothed as (right + 1) / (cells + 2). The out-of-fold confidences of one
// labelled region are alike and right or wrong together, so a block of 20 cells is often one
// region's luck; blocks of a sixth of the cells span several regions (on the bundled labels
// the region-fold calibration error went 0.061 -> 0.040 on Haiti and 0.121 -> 0.024 on
// Swellendam, BENCHMARKS.md). Fewer than 2 * min_cells samples: the identity (empty map).
// Deterministic.
ConfidenceMap fit_confidence_map(const std::vector<double>& confidence, const std::vector<uint8_t>& right,
                                 int min_cells = 20, int max_blocks = 6);

// A random forest (cv::ml::RTrees) beside the SVMs: its vote shares are averaged with the
// coupled SVM probabilities, p = (1 - weight) p_svm + weight p_forest, before the
// recalibration map (which is fitted on the averaged out-of-fold probabilities, the forest
// of each fold trained without that fold like the SVMs). Trees split on sqrt(D) random
// features; class priors N / (K n_k) when classes are balanced. The generator is seeded
// with `seed` at every training, so the forest is the same on every run and for any
// thread count.
struct ForestOptions {
  double weight = 0.5;  // share of the forest in the average; 0 = the SVMs alone
  int trees = 100;
  int max_depth = 20;
  int min_samples = 2;  // smallest node that is split further
  uint64_t seed = 20100112;
};

// Null when fewer than two classes are present. Deterministic.
cv::Ptr<cv::ml::RTrees> fit_forest(const cv::Mat& samples, const std::vector<int>& labels, int n_classes,
                                   const ForestOptions& options, bool balance);
// rows x n_classes CV_32F vote shares (rows sum to 1; classes the forest never saw get 0).
cv::Mat forest_probabilities(const cv::ml::RTrees& forest, const cv::Mat& samples, int n_classes);
// In place: p = (1 - weight) p + weight q, rows renormalised to sum 1.
void blend_probabilities(cv::Mat& p, const cv::Mat& q, double weight);

// Spatial step: each cell's class probabilities averaged with its neighbours',
// p_i <- (1 - weight) p_i + weight mean_j p_j over the usable 8-neighbours j (a cell without
// any keeps its own), before the recalibration map. Neighbouring 40 m cells are mostly of one
// class (a housing block, a field); a one-cell-wide road between roofs loses some of its
// support, so the weight stays small.
// rows of p: the cells; neighbour_p: the rows neighbours[r] index; returns a new matrix.
cv::Mat smooth_with_neighbours(const cv::Mat& p, const cv::Mat& neighbour_p,
                               const std::vector<std::vector<int>>& neighbours, double weight);

// The neighbours of the labelled samples, for the spatial step in the calibration: the
// standardised features of every usable cell next to a labelled one (rows of x) and, per
// labelled sample, the rows of x of its usable 8-neighbours.
struct SpatialContext {
  double weight = 0;  // 0: no spatial step
  cv::Mat x;
  std::vector<std::vector<int>> neighbours;
};

struct ClassPair {
  int i = 0, j = 0;  // the SVM says i (positive) against j
};

struct PairwiseModel {
  int classes = 0;
  std::vector<ClassPair> pairs;            // i < j, for every pair of classes
  std::vector<cv::Ptr<cv::ml::SVM>> svms;  // one per pair; null = a class of the pair is absent
  std::vector<PlattSigmoid> sigmoids;      // one per pair
  // Per pair, the scale of each standardised feature in its SVM: sqrt(F / mean F), F the
  // feature's Fisher score on the pair's two classes (fisher_weights). Empty (and in older
  // model files): every SVM on the standardised features as they are.
  std::vector<std::vector<float>> pair_weights;
  ConfidenceMap confidence_map;            // recalibration of the coupled probabilities
  cv::Ptr<cv::ml::RTrees> forest;          // null: the SVMs alone (and in older model files)
  double forest_weight = 0;                // share of the forest (ForestOptions::weight)
  double neighbour_weight = 0;             // the spatial step's weight (applied by the caller)
  // rows x pairs CV_32F raw decision values (0 for absent pairs).
  cv::Mat decisions(const cv::Mat& samples) const;
  // rows x classes CV_32F coupled (averaged with the forest's votes, then recalibrated)
  // probabilities (sum 1).
  // map = false: without the recalibration map (for a caller that applies the spatial step
  // first: smooth_with_neighbours, then confidence_map.apply).
  cv::Mat probabilities(const cv::Mat& samples, bool map = true) const;
};

// Every pair (i < j) of n classes.
std::vector<ClassPair> class_pairs(int n_classes);

// Coupled class probabilities from pairwise decision values and sigmoids; pairs with
// present[m] == 0 are left out, and classes in no present pair get probability 0.
cv::Mat probabilities_from(const cv::Mat& decisions, const std::vector<ClassPair>& pairs,
                           const std::vector<PlattSigmoid>& sigmoids, const std::vector<uint8_t>& present,
                           int n_classes);

// Wu, Lin & Weng (2004) method 2: class probabilities from r[i][j] = P(i | i or j) over the
// classes with active[i] != 0.
std::vector<double> couple_pairwise(const std::vector<std::vector<double>>& r, const std::vector<uint8_t>& active);

struct ReliabilityBin {
  double lo = 0, hi = 0;
  int cells = 0;
  double mean_confidence = 0, accuracy = 0;
};

// Reliability of probabilities against true labels: 10 equal-width confidence bins and
// 10 equal-mass bins (cells sorted by confidence, split into tenths).
struct Reliability {
  double ece = 0;           // sum over bins of (cells / N) |accuracy - confidence|
  double mean_bin_gap = 0;  // mean over non-empty bins of |accuracy - confidence|
  double mean_bin_gap_equal_mass = 0;  // the same over 10 equal-mass bins
  double brier = 0;         // mean squared error of the probability vector
  std::vector<ReliabilityBin> bins, mass_bins;
};
Reliability reliability(const cv::Mat& probabilities, const std::vector<int>& labels);

// The Reliability part: of the recalibrated probabilities (nested cross-fitting, see above).
struct Calibration : Reliability {
  int folds = 0;
  // Region-fold scores of the calibrated classifier (argmax of the probabilities).
  double accuracy = 0, balanced_accuracy = 0;
  std::vector<std::vector<int>> confusion;  // [true][predicted]
  std::vector<double> precision, recall;
  // The same before the recalibration map (coupled Platt probabilities, cross-fitted).
  Reliability before_map;
  // Out-of-fold (cross-fitted, recalibrated) probabilities of each labelled sample, N x K.
  cv::Mat oof_probabilities;
};

// Trains the pairwise model on all samples and calibrates it on the folds (fold id per
// sample, 0..folds-1). With forest.weight > 0 a forest is trained too (one per fold for the
// out-of-fold probabilities, one on all samples for the model). With spatial (weight > 0)
// the out-of-fold probabilities get the spatial step, each fold's neighbours scored by that
// fold's models, so the map and the reported calibration include it. With pair_weights
// each pair's SVM is trained on Fisher-scaled features (PairwiseModel::pair_weights), in
// every fold from that fold's training cells. Deterministic.
PairwiseModel train_calibrated(const cv::Mat& samples, const std::vector<int>& labels, int n_classes,
                          double c, double gamma, bool balance, const std::vector<int>& fold,
                          int folds, Calibration* calibration,
                          const ForestOptions& forest = ForestOptions{0.0},
                          const SpatialContext* spatial = nullptr, bool pair_weights = false);

struct NoveltyModel {
  int k = 5;
  double threshold = 0;  // distances above it are unknown
  cv::Mat reference;     // labelled standardised features, N x D CV_32F (weighted)
  std::vector<float> weights;  // per-feature scale of the distance (empty = all 1)
  // Mean distance to the k nearest reference rows, per sample row.
  std::vector<float> distance(const cv::Mat& samples) const;
  bool empty() const { return reference.empty(); }
};

// reference = labelled standardised samples; fold as for the calibration.
NoveltyModel fit_novelty(const cv::Mat& samples, const std::vector<int>& fold, int k = 5,
                         double quantile = 0.99, const std::vector<float>& weights = {});
// Per-feature Fisher scores (between-class over within-class variance) of labelled samples,
// as distance scales sqrt(score / mean score).
std::vector<float> fisher_weights(const cv::Mat& samples, const std::vector<int>& labels, int n_classes);

}  // namespace heatcover::classify
