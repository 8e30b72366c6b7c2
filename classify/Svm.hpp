#pragma once
// The RBF-kernel SVM (cv::ml::SVM, C-SVC) and the choice of C and gamma by stratified
// k-fold cross-validation on the labelled cells. Class imbalance is handled with class
// weights inversely proportional to the class frequencies (cv::ml::SVM::setClassWeights).
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <cstdint>
#include <vector>

#include "core/Progress.hpp"

namespace heatcover::classify {

struct SvmOptions {
  int folds = 5;
  // Candidate C values and gamma values; gamma is given as a multiple of 1/D (D = feature
  // count), the usual scale for standardised features.
  std::vector<double> c_values = {0.1, 0.3, 1, 3, 10, 30, 100, 300, 1000};
  std::vector<double> gamma_factors = {0.01, 0.03, 0.1, 0.3, 1, 3};
  bool balance_classes = true;
  // Each pair's SVM (the calibrated one-vs-one model, classify/Calibration.hpp) on the
  // standardised features scaled by their Fisher scores on that pair's two classes.
  bool pair_weights = true;
  // Folds are made of square blocks of block_cells x block_cells cells (0 = cell by cell).
  // Neighbouring labelled cells share most of their context features; splitting them
  // across folds inflates the accuracy and favours over-fitted C/gamma.
  int block_cells = 0;
  // Folds made of whole labelled regions (connected cells of one class: a polygon, a run
  // of road points); overrides block_cells. The held-out region is never seen, the way a
  // cell nobody labelled is not.
  bool region_folds = true;
  // The (C, gamma) pair with the best balanced accuracy over the folds wins (ties: better
  // accuracy, then smaller C). Plain accuracy first lets a small class (roads, ponds) go
  // unpredicted for a point of accuracy: leave-one-region-out on Haiti 85.9% -> 87.7%.
  bool select_balanced = true;
  uint64_t seed = 20100112;  // fold assignment; fixed for reproducible reports
};

// Cross-validated scores of the chosen (C, gamma).
struct CrossValidation {
  int folds = 0;
  // The scores that chose (C, gamma): over the grouped folds (labelled regions or blocks)
  // when groups were given, else the same as accuracy / balanced_accuracy. A held-out
  // region is what a cell nobody labelled looks like, so this is the generalisation
  // estimate; accuracy below is the usual cell-wise k-fold of the chosen pair.
  bool grouped = false;
  double selection_accuracy = 0, selection_balanced_accuracy = 0;
  double accuracy = 0;           // share of labelled cells predicted right when held out
  double balanced_accuracy = 0;  // mean per-class recall
  std::vector<std::vector<int>> confusion;  // [true class][predicted class]
  std::vector<double> precision, recall;    // per class (NaN-free: 0 when undefined)
  double c = 0, gamma = 0;
  int candidates = 0;            // (C, gamma) pairs tried
};

struct TrainedSvm {
  cv::Ptr<cv::ml::SVM> svm;
  double c = 0, gamma = 0;
  std::vector<int> fold;  // the fold of each sample in the (C, gamma) search
  int folds = 0;
};

// samples: N x D standardised CV_32F; labels in [0, n_classes). Picks C and gamma by
// k-fold CV (highest balanced accuracy, ties to higher accuracy, then smaller C; see
// select_balanced), reports
// the scores in *cv, then trains the final model on every sample.
// groups (optional, one id per sample): samples of one group always share a fold
// (labelled regions or spatial blocks of cells, so neighbouring cells of one labelled
// polygon -- which share most of their window and context features -- never sit on both
// sides of a split). With groups the choice uses the grouped folds, and *cv also gets the
// cell-wise k-fold scores of the chosen pair (accuracy, confusion, precision, recall).
TrainedSvm train_svm(const cv::Mat& samples, const std::vector<int>& labels, int n_classes,
                     const SvmOptions& options, CrossValidation* cv,
                     const ProgressFn& progress = no_progress(),
                     const std::vector<int>* groups = nullptr);

// One SVM with fixed C and gamma (class weights from the labels when balance is true).
cv::Ptr<cv::ml::SVM> fit_svm(const cv::Mat& samples, const std::vector<int>& labels,
                             int n_classes, double c, double gamma, bool balance);

// The rows idx of samples, in that order (CV_32F).
cv::Mat select_rows(const cv::Mat& samples, const std::vector<int>& idx);

// Predicted class index per row.
std::vector<int> predict_svm(const cv::ml::SVM& svm, const cv::Mat& samples);

// Stratified fold index per sample (deterministic for a seed).
std::vector<int> stratified_folds(const std::vector<int>& labels, int n_classes, int folds,
                                  uint64_t seed);
// Group k-fold: whole groups go to folds, shuffled, each to the fold that has the fewest
// samples of the group's majority class so far (approximate stratification).
std::vector<int> group_folds(const std::vector<int>& labels, const std::vector<int>& groups,
                             int n_classes, int folds, uint64_t seed);

}  // namespace heatcover::classify
