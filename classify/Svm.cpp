#include "classify/Svm.hpp"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <string>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::classify {
namespace {

struct Score {
  std::vector<std::vector<int>> confusion;
  double accuracy = 0, balanced = 0;
};

Score score_of(const std::vector<std::vector<int>>& confusion) {
  Score s;
  s.confusion = confusion;
  long long right = 0, total = 0;
  double recall_sum = 0;
  int present = 0;
  for (size_t t = 0; t < confusion.size(); ++t) {
    long long row = 0;
    for (int v : confusion[t]) row += v;
    right += confusion[t][t];
    total += row;
    if (row > 0) {
      recall_sum += double(confusion[t][t]) / double(row);
      ++present;
    }
  }
  s.accuracy = total ? double(right) / double(total) : 0.0;
  s.balanced = present ? recall_sum / present : 0.0;
  return s;
}

}  // namespace

cv::Mat select_rows(const cv::Mat& samples, const std::vector<int>& idx) {
  cv::Mat out(int(idx.size()), samples.cols, CV_32F);
  for (size_t i = 0; i < idx.size(); ++i) samples.row(idx[i]).copyTo(out.row(int(i)));
  return out;
}

std::vector<int> stratified_folds(const std::vector<int>& labels, int n_classes, int folds,
                                  uint64_t seed) {
  std::vector<int> fold(labels.size(), 0);
  std::mt19937_64 rng(seed);
  int next = 0;  // continue the round-robin across classes so fold sizes stay even
  for (int k = 0; k < n_classes; ++k) {
    std::vector<int> members;
    for (size_t i = 0; i < labels.size(); ++i)
      if (labels[i] == k) members.push_back(int(i));
    std::shuffle(members.begin(), members.end(), rng);
    for (int i : members) fold[size_t(i)] = (next++) % folds;
  }
  return fold;
}

std::vector<int> group_folds(const std::vector<int>& labels, const std::vector<int>& groups,
                             int n_classes, int folds, uint64_t seed) {
  std::map<int, std::vector<int>> members;
  for (size_t i = 0; i < groups.size(); ++i) members[groups[i]].push_back(int(i));
  std::vector<std::pair<int, std::vector<int>>> order(members.begin(), members.end());
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  // Larger groups first so the greedy balance has small ones left to even things out.
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
  std::vector<std::vector<int>> per_fold(size_t(folds), std::vector<int>(size_t(n_classes), 0));
  std::vector<int> size(size_t(folds), 0);
  std::vector<int> fold(labels.size(), 0);
  for (const auto& [group, idx] : order) {
    (void)group;
    std::vector<int> count(size_t(n_classes), 0);
    for (int i : idx) ++count[size_t(labels[size_t(i)])];
    const int major = int(std::max_element(count.begin(), count.end()) - count.begin());
    int best = 0;
    for (int f = 1; f < folds; ++f)
      if (per_fold[size_t(f)][size_t(major)] < per_fold[size_t(best)][size_t(major)] ||
          (per_fold[size_t(f)][size_t(major)] == per_fold[size_t(best)][size_t(major)] && size[size_t(f)] < size[size_t(best)]))
        best = f;
    for (int i : idx) {
      fold[size_t(i)] = best;
      ++per_fold[size_t(best)][size_t(labels[size_t(i)])];
      ++size[size_t(best)];
    }
  }
  return fold;
}

cv::Ptr<cv::ml::SVM> fit_svm(const cv::Mat& samples, const std::vector<int>& labels,
                             int n_classes, double c, double gamma, bool balance) {
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setC(c);
  svm->setGamma(gamma);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100000, 1e-5));
  if (balance) {
    // OpenCV orders the weights by the sorted class labels present in the training set.
    std::vector<int> count(size_t(n_classes), 0);
    for (int l : labels) ++count[size_t(l)];
    int present = 0;
    for (int n : count) present += n > 0;
    cv::Mat w(1, present, CV_64F);
    int j = 0;
    for (int k = 0; k < n_classes; ++k)
      if (count[size_t(k)] > 0)
        w.at<double>(0, j++) = double(labels.size()) / (double(present) * count[size_t(k)]);
    svm->setClassWeights(w);
  }
  cv::Mat responses(int(labels.size()), 1, CV_32S);
  for (size_t i = 0; i < labels.size(); ++i) responses.at<int>(int(i)) = labels[i];
  svm->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
  return svm;
}

std::vector<int> predict_svm(const cv::ml::SVM& svm, const cv::Mat& samples) {
  std::vector<int> out(size_t(samples.rows), 0);
  if (samples.rows == 0) return out;
  cv::Mat pred;
  svm.predict(samples, pred);
  for (int i = 0; i < samples.rows; ++i) out[size_t(i)] = cvRound(pred.at<float>(i));
  return out;
}

TrainedSvm train_svm(const cv::Mat& samples, const std::vector<int>& labels, int n_classes,
                     const SvmOptions& o, CrossValidation* cv, const ProgressFn& progress,
                     const std::vector<int>* groups) {
  const DefaultStage stage("classify");
  const int n = samples.rows;
  const int dims = samples.cols;
  std::vector<int> count(size_t(n_classes), 0);
  for (int l : labels) ++count[size_t(l)];
  int smallest = n;
  for (int c : count)
    if (c > 0) smallest = std::min(smallest, c);
  // Each class should appear in every training split; fewer folds when a class is tiny.
  // Classes smaller than k appear in fewer test folds; every fold still trains on them
  // unless a class has a single cell.
  (void)smallest;
  const int folds = std::max(2, std::min(o.folds, n));
  const std::vector<int> fold = groups ? group_folds(labels, *groups, n_classes, folds, o.seed)
                                       : stratified_folds(labels, n_classes, folds, o.seed);

  std::vector<std::vector<int>> train_idx(static_cast<size_t>(folds)), test_idx(static_cast<size_t>(folds));
  for (int i = 0; i < n; ++i)
    for (int f = 0; f < folds; ++f) (fold[size_t(i)] == f ? test_idx : train_idx)[size_t(f)].push_back(i);
  std::vector<cv::Mat> train_x, test_x;
  std::vector<std::vector<int>> train_y(static_cast<size_t>(folds));
  for (int f = 0; f < folds; ++f) {
    train_x.push_back(select_rows(samples, train_idx[size_t(f)]));
    test_x.push_back(select_rows(samples, test_idx[size_t(f)]));
    for (int i : train_idx[size_t(f)]) train_y[size_t(f)].push_back(labels[size_t(i)]);
  }

  struct Candidate {
    double c, gamma;
    Score score;
  };
  std::vector<Candidate> cands;
  for (double c : o.c_values)
    for (double g : o.gamma_factors) cands.push_back({c, g / dims, {}});
  if (cands.empty()) fail(ExitCode::Usage, "", "no C / gamma candidates to try");

  std::atomic<int> done{0};
  std::mutex progress_mutex;
  std::atomic<bool> cancelled{false};
  std::string failure;
  cv::parallel_for_(cv::Range(0, int(cands.size())), [&](const cv::Range& range) {
    for (int ci = range.start; ci < range.end; ++ci) {
      if (cancelled) return;
      Candidate& cand = cands[size_t(ci)];
      try {
      std::vector<std::vector<int>> confusion(size_t(n_classes), std::vector<int>(size_t(n_classes), 0));
      for (int f = 0; f < folds; ++f) {
        if (test_idx[size_t(f)].empty()) continue;
        auto svm = fit_svm(train_x[size_t(f)], train_y[size_t(f)], n_classes, cand.c, cand.gamma,
                           o.balance_classes);
        const std::vector<int> pred = predict_svm(*svm, test_x[size_t(f)]);
        for (size_t i = 0; i < pred.size(); ++i) {
          const int t = labels[size_t(test_idx[size_t(f)][i])];
          const int p = std::clamp(pred[i], 0, n_classes - 1);
          ++confusion[size_t(t)][size_t(p)];
        }
      }
      cand.score = score_of(confusion);
      } catch (const cv::Exception& e) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        failure = e.what();
        cancelled = true;
        return;
      }
      const int d = ++done;
      std::lock_guard<std::mutex> lock(progress_mutex);
      try {
        report_progress(progress, 0.95 * d / double(cands.size()), "cross-validation");
      } catch (const Error&) {
        cancelled = true;
      }
    }
  });
  if (!failure.empty()) fail(ExitCode::Internal, "", "SVM training failed: " + failure);
  if (cancelled) fail(ExitCode::Interrupted, "", "interrupted");

  const Candidate* best = &cands[0];
  for (const Candidate& c : cands) {
    const bool balanced_first = o.select_balanced;
    double da = c.score.accuracy - best->score.accuracy;
    double db = c.score.balanced - best->score.balanced;
    if (balanced_first) std::swap(da, db);
    if (da > 1e-12 || (std::fabs(da) <= 1e-12 && (db > 1e-12 || (std::fabs(db) <= 1e-12 && c.c < best->c))))
      best = &c;
  }
  Score reported = best->score;
  if (groups) {
    // Cell-wise k-fold of the chosen pair, comparable with runs without groups.
    const std::vector<int> cell_fold = stratified_folds(labels, n_classes, folds, o.seed);
    std::vector<std::vector<int>> confusion(size_t(n_classes), std::vector<int>(size_t(n_classes), 0));
    for (int f = 0; f < folds; ++f) {
      std::vector<int> tr, te, ytr;
      for (int i = 0; i < n; ++i) (cell_fold[size_t(i)] == f ? te : tr).push_back(i);
      if (te.empty()) continue;
      for (int i : tr) ytr.push_back(labels[size_t(i)]);
      auto svm = fit_svm(select_rows(samples, tr), ytr, n_classes, best->c, best->gamma, o.balance_classes);
      const std::vector<int> pred = predict_svm(*svm, select_rows(samples, te));
      for (size_t i = 0; i < pred.size(); ++i)
        ++confusion[size_t(labels[size_t(te[i])])][size_t(std::clamp(pred[i], 0, n_classes - 1))];
    }
    reported = score_of(confusion);
  }
  if (cv) {
    cv->folds = folds;
    cv->grouped = groups != nullptr;
    cv->selection_accuracy = best->score.accuracy;
    cv->selection_balanced_accuracy = best->score.balanced;
    cv->accuracy = reported.accuracy;
    cv->balanced_accuracy = reported.balanced;
    cv->confusion = reported.confusion;
    cv->c = best->c;
    cv->gamma = best->gamma;
    cv->candidates = int(cands.size());
    cv->precision.assign(size_t(n_classes), 0.0);
    cv->recall.assign(size_t(n_classes), 0.0);
    for (int k = 0; k < n_classes; ++k) {
      long long predicted = 0, actual = 0;
      for (int j = 0; j < n_classes; ++j) {
        predicted += reported.confusion[size_t(j)][size_t(k)];
        actual += reported.confusion[size_t(k)][size_t(j)];
      }
      const int tp = reported.confusion[size_t(k)][size_t(k)];
      cv->precision[size_t(k)] = predicted ? double(tp) / double(predicted) : 0.0;
      cv->recall[size_t(k)] = actual ? double(tp) / double(actual) : 0.0;
    }
  }
  TrainedSvm out;
  out.c = best->c;
  out.gamma = best->gamma;
  out.fold = fold;
  out.folds = folds;
  out.svm = fit_svm(samples, labels, n_classes, best->c, best->gamma, o.balance_classes);
  report_progress(progress, 1.0, "trained");
  return out;
}

}  // namespace heatcover::classify
