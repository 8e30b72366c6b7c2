#include "classify/Calibration.hpp"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "classify/Svm.hpp"

namespace heatcover::classify {
namespace {

// Samples with each column multiplied by its weight (empty weights: the samples as they are).
cv::Mat scaled(const cv::Mat& x, const std::vector<float>& w) {
  if (w.empty()) return x;
  CV_Assert(int(w.size()) == x.cols);
  cv::Mat out = x.clone();
  for (int r = 0; r < out.rows; ++r) {
    float* p = out.ptr<float>(r);
    for (int c = 0; c < out.cols; ++c) p[c] *= w[size_t(c)];
  }
  return out;
}

// Decision values of a pair's SVM, on the samples scaled by the pair's feature weights.
std::vector<float> raw_decisions(const cv::ml::SVM& svm, const cv::Mat& samples,
                                 const std::vector<float>& weights = {}) {
  std::vector<float> out(size_t(samples.rows), 0.0f);
  if (samples.rows == 0) return out;
  cv::Mat raw;
  svm.predict(scaled(samples, weights), raw, cv::ml::StatModel::RAW_OUTPUT);
  for (int i = 0; i < samples.rows; ++i) out[size_t(i)] = raw.at<float>(i);
  return out;
}

struct PairFit {
  cv::Ptr<cv::ml::SVM> svm;
  std::vector<float> weights;  // empty: unweighted
};

// Binary SVM of class i (1) against class j (0) on the samples of those two classes;
// null when either is absent. With weighted, its features are scaled by their Fisher
// scores on those samples (fisher_weights of the two classes).
PairFit fit_pair(const cv::Mat& x, const std::vector<int>& y, const ClassPair& pr, double c, double gamma,
                 bool balance, bool weighted) {
  std::vector<int> idx, y01;
  int pos = 0;
  for (size_t k = 0; k < y.size(); ++k)
    if (y[k] == pr.i || y[k] == pr.j) {
      idx.push_back(int(k));
      y01.push_back(y[k] == pr.i ? 1 : 0);
      pos += y[k] == pr.i;
    }
  if (pos == 0 || pos == int(idx.size())) return {};
  PairFit fit;
  const cv::Mat xp = select_rows(x, idx);
  if (weighted) fit.weights = fisher_weights(xp, y01, 2);
  fit.svm = fit_svm(scaled(xp, fit.weights), y01, 2, c, gamma, balance);
  return fit;
}

}  // namespace

cv::Ptr<cv::ml::RTrees> fit_forest(const cv::Mat& x, const std::vector<int>& y, int n_classes,
                                   const ForestOptions& o, bool balance) {
  std::vector<int> count(size_t(n_classes), 0);
  for (int v : y) ++count[size_t(v)];
  int present = 0;
  for (int k : count) present += k > 0;
  if (present < 2 || o.trees < 1) return nullptr;
  auto rf = cv::ml::RTrees::create();
  rf->setMaxDepth(o.max_depth);
  rf->setMinSampleCount(o.min_samples);
  rf->setRegressionAccuracy(0);
  rf->setUseSurrogates(false);
  rf->setCVFolds(0);
  rf->setUse1SERule(false);
  rf->setTruncatePrunedTree(false);
  rf->setActiveVarCount(0);  // sqrt(D)
  rf->setCalculateVarImportance(false);
  rf->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, o.trees, 0));
  if (balance) {
    // One prior per class present, in label order (what OpenCV indexes them by).
    cv::Mat priors(1, present, CV_32F);
    int k = 0;
    for (int c = 0; c < n_classes; ++c)
      if (count[size_t(c)] > 0) priors.at<float>(0, k++) = float(double(y.size()) / (double(present) * count[size_t(c)]));
    rf->setPriors(priors);
  }
  cv::Mat responses(int(y.size()), 1, CV_32S);
  for (size_t i = 0; i < y.size(); ++i) responses.at<int>(int(i)) = y[i];
  // OpenCV 4.6's forest draws its bootstrap samples and split features from the calling
  // thread's cv::theRNG(): seeded here (and restored after), so the forest depends on its
  // data and options only, not on what ran before on this thread.
  cv::RNG& thread_rng = cv::theRNG();
  const cv::RNG saved = thread_rng;
  thread_rng = cv::RNG(o.seed);
  rf->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, responses));
  thread_rng = saved;
  return rf;
}

cv::Mat forest_probabilities(const cv::ml::RTrees& forest, const cv::Mat& samples, int n_classes) {
  cv::Mat p(samples.rows, n_classes, CV_32F, cv::Scalar(0));
  if (samples.rows == 0) return p;
  cv::Mat votes;  // first row: the class labels; then one row of vote counts per sample
  forest.getVotes(samples, votes, 0);
  for (int r = 0; r < samples.rows; ++r) {
    double total = 0;
    for (int c = 0; c < votes.cols; ++c) total += votes.at<int>(r + 1, c);
    if (total <= 0) continue;
    for (int c = 0; c < votes.cols; ++c) {
      const int label = votes.at<int>(0, c);
      if (label >= 0 && label < n_classes) p.at<float>(r, label) = float(votes.at<int>(r + 1, c) / total);
    }
  }
  return p;
}

void blend_probabilities(cv::Mat& p, const cv::Mat& q, double w) {
  CV_Assert(p.rows == q.rows && p.cols == q.cols && p.type() == CV_32F && q.type() == CV_32F);
  for (int r = 0; r < p.rows; ++r) {
    float* a = p.ptr<float>(r);
    const float* b = q.ptr<float>(r);
    double sum = 0;
    for (int k = 0; k < p.cols; ++k) sum += (1.0 - w) * a[k] + w * b[k];
    if (sum <= 0) continue;
    for (int k = 0; k < p.cols; ++k) a[k] = float(((1.0 - w) * a[k] + w * b[k]) / sum);
  }
}

cv::Mat smooth_with_neighbours(const cv::Mat& p, const cv::Mat& q, const std::vector<std::vector<int>>& nb,
                               double w) {
  CV_Assert(size_t(p.rows) == nb.size() && p.type() == CV_32F && q.type() == CV_32F && q.cols == p.cols);
  cv::Mat out = p.clone();
  if (w <= 0) return out;
  std::vector<double> acc(size_t(p.cols));
  for (int r = 0; r < p.rows; ++r) {
    if (nb[size_t(r)].empty()) continue;
    std::fill(acc.begin(), acc.end(), 0.0);
    for (int j : nb[size_t(r)]) {
      const float* v = q.ptr<float>(j);
      for (int k = 0; k < p.cols; ++k) acc[size_t(k)] += v[k];
    }
    const double m = double(nb[size_t(r)].size());
    const float* a = p.ptr<float>(r);
    float* o = out.ptr<float>(r);
    for (int k = 0; k < p.cols; ++k) o[k] = float((1.0 - w) * a[k] + w * acc[size_t(k)] / m);
  }
  return out;
}

double PlattSigmoid::probability(double f) const {
  const double z = a * f + b;
  return z >= 0 ? std::exp(-z) / (1.0 + std::exp(-z)) : 1.0 / (1.0 + std::exp(z));
}

PlattSigmoid fit_platt(const std::vector<double>& f, const std::vector<uint8_t>& positive) {
  const size_t n = f.size();
  double prior1 = 0;
  for (uint8_t p : positive) prior1 += p != 0;
  const double prior0 = double(n) - prior1;
  PlattSigmoid s;
  s.a = 0;
  s.b = std::log((prior0 + 1.0) / (prior1 + 1.0));
  if (n == 0 || prior1 == 0 || prior0 == 0) return s;  // constant: the smoothed prior
  const double hi = (prior1 + 1.0) / (prior1 + 2.0), lo = 1.0 / (prior0 + 2.0);
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) t[i] = positive[i] ? hi : lo;
  auto objective = [&](double a, double b) {
    double v = 0;
    for (size_t i = 0; i < n; ++i) {
      const double z = f[i] * a + b;
      v += z >= 0 ? t[i] * z + std::log1p(std::exp(-z)) : (t[i] - 1.0) * z + std::log1p(std::exp(z));
    }
    return v;
  };
  double fval = objective(s.a, s.b);
  for (int it = 0; it < 100; ++it) {
    double h11 = 1e-12, h22 = 1e-12, h21 = 0, g1 = 0, g2 = 0;
    for (size_t i = 0; i < n; ++i) {
      const double z = f[i] * s.a + s.b;
      double p, q;
      if (z >= 0) {
        p = std::exp(-z) / (1.0 + std::exp(-z));
        q = 1.0 / (1.0 + std::exp(-z));
      } else {
        p = 1.0 / (1.0 + std::exp(z));
        q = std::exp(z) / (1.0 + std::exp(z));
      }
      const double d2 = p * q;
      h11 += f[i] * f[i] * d2;
      h22 += d2;
      h21 += f[i] * d2;
      const double d1 = t[i] - p;
      g1 += f[i] * d1;
      g2 += d1;
    }
    if (std::fabs(g1) < 1e-5 && std::fabs(g2) < 1e-5) break;
    const double det = h11 * h22 - h21 * h21;
    const double da = -(h22 * g1 - h21 * g2) / det, db = -(-h21 * g1 + h11 * g2) / det;
    const double gd = g1 * da + g2 * db;
    double step = 1;
    while (step >= 1e-10) {
      const double na = s.a + step * da, nb = s.b + step * db;
      const double nf = objective(na, nb);
      if (nf < fval + 1e-4 * step * gd) {
        s.a = na;
        s.b = nb;
        fval = nf;
        break;
      }
      step /= 2;
    }
    if (step < 1e-10) break;
  }
  return s;
}

std::vector<ClassPair> class_pairs(int n) {
  std::vector<ClassPair> out;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) out.push_back({i, j});
  return out;
}

std::vector<double> couple_pairwise(const std::vector<std::vector<double>>& r, const std::vector<uint8_t>& active) {
  const int k_all = int(r.size());
  std::vector<int> cls;
  for (int i = 0; i < k_all; ++i)
    if (active[size_t(i)]) cls.push_back(i);
  std::vector<double> out(size_t(k_all), 0.0);
  const int k = int(cls.size());
  if (k == 0) return out;
  if (k == 1) {
    out[size_t(cls[0])] = 1;
    return out;
  }
  std::vector<std::vector<double>> q(size_t(k), std::vector<double>(size_t(k), 0.0));
  for (int t = 0; t < k; ++t)
    for (int j = 0; j < k; ++j) {
      if (j == t) continue;
      const double rjt = r[size_t(cls[size_t(j)])][size_t(cls[size_t(t)])];
      const double rtj = r[size_t(cls[size_t(t)])][size_t(cls[size_t(j)])];
      q[size_t(t)][size_t(t)] += rjt * rjt;
      q[size_t(t)][size_t(j)] = -rjt * rtj;
    }
  std::vector<double> p(size_t(k), 1.0 / k), qp(size_t(k), 0.0);
  const double eps = 0.005 / k;
  for (int it = 0; it < std::max(100, k); ++it) {
    double pqp = 0;
    for (int t = 0; t < k; ++t) {
      qp[size_t(t)] = 0;
      for (int j = 0; j < k; ++j) qp[size_t(t)] += q[size_t(t)][size_t(j)] * p[size_t(j)];
      pqp += p[size_t(t)] * qp[size_t(t)];
    }
    double max_error = 0;
    for (int t = 0; t < k; ++t) max_error = std::max(max_error, std::fabs(qp[size_t(t)] - pqp));
    if (max_error < eps) break;
    for (int t = 0; t < k; ++t) {
      if (q[size_t(t)][size_t(t)] <= 0) continue;
      const double diff = (-qp[size_t(t)] + pqp) / q[size_t(t)][size_t(t)];
      p[size_t(t)] += diff;
      pqp = (pqp + diff * (diff * q[size_t(t)][size_t(t)] + 2 * qp[size_t(t)])) / (1 + diff) / (1 + diff);
      for (int j = 0; j < k; ++j) {
        qp[size_t(j)] = (qp[size_t(j)] + diff * q[size_t(t)][size_t(j)]) / (1 + diff);
        p[size_t(j)] /= (1 + diff);
      }
    }
  }
  double sum = 0;
  for (double v : p) sum += std::max(0.0, v);
  for (int t = 0; t < k; ++t) out[size_t(cls[size_t(t)])] = sum > 0 ? std::max(0.0, p[size_t(t)]) / sum : 1.0 / k;
  return out;
}

cv::Mat probabilities_from(const cv::Mat& d, const std::vector<ClassPair>& pairs,
                           const std::vector<PlattSigmoid>& sig, const std::vector<uint8_t>& present,
                           int n_classes) {
  cv::Mat p(d.rows, n_classes, CV_32F, cv::Scalar(0));
  std::vector<uint8_t> active(size_t(n_classes), 0);
  for (size_t m = 0; m < pairs.size(); ++m)
    if (present[m]) active[size_t(pairs[m].i)] = active[size_t(pairs[m].j)] = 1;
  std::vector<std::vector<double>> r(size_t(n_classes), std::vector<double>(size_t(n_classes), 0.5));
  for (int row = 0; row < d.rows; ++row) {
    for (size_t m = 0; m < pairs.size(); ++m) {
      if (!present[m]) continue;
      const double v = std::clamp(sig[m].probability(d.at<float>(row, int(m))), 1e-7, 1.0 - 1e-7);
      r[size_t(pairs[m].i)][size_t(pairs[m].j)] = v;
      r[size_t(pairs[m].j)][size_t(pairs[m].i)] = 1.0 - v;
    }
    const std::vector<double> pr = couple_pairwise(r, active);
    for (int k = 0; k < n_classes; ++k) p.at<float>(row, k) = float(pr[size_t(k)]);
  }
  return p;
}

double ConfidenceMap::map(double c) const {
  if (x.empty()) return c;
  if (c <= x.front()) return y.front();
  if (c >= x.back()) return y.back();
  const size_t k = size_t(std::upper_bound(x.begin(), x.end(), c) - x.begin());  // x[k-1] <= c < x[k]
  const double t = (c - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

void ConfidenceMap::apply(cv::Mat& p) const {
  if (x.empty()) return;
  for (int row = 0; row < p.rows; ++row) {
    float* v = p.ptr<float>(row);
    const int top = int(std::max_element(v, v + p.cols) - v);
    const double c = v[top];
    double second = 0;
    for (int k = 0; k < p.cols; ++k)
      if (k != top) second = std::max(second, double(v[k]));
    const double rest = 1.0 - c;
    if (rest <= 1e-9 || second <= 0) continue;  // one class left: nothing to share
    // Never below the level at which the runner-up would overtake the top class.
    const double mapped = std::clamp(std::max(map(c), second / (rest + second) + 1e-4), 0.0, 1.0);
    const double scale = (1.0 - mapped) / rest;
    for (int k = 0; k < p.cols; ++k) v[k] = k == top ? float(mapped) : float(v[k] * scale);
  }
}

ConfidenceMap fit_confidence_map(const std::vector<double>& conf, const std::vector<uint8_t>& right, int min_cells,
                                 int max_blocks) {
  ConfidenceMap m;
  const size_t n = conf.size();
  if (n < size_t(2 * std::max(1, min_cells))) return m;
  if (max_blocks > 0) min_cells = std::max(min_cells, int(n / size_t(max_blocks)));
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return conf[a] < conf[b]; });
  struct Block {
    double sum_conf = 0, right = 0;
    int cells = 0;
    double rate() const { return right / cells; }
  };
  // Pool adjacent violators on the raw hit rate; then pool blocks smaller than min_cells.
  std::vector<Block> blocks;
  for (size_t i : order) {
    blocks.push_back({conf[i], double(right[i] != 0), 1});
    while (blocks.size() >= 2 && blocks[blocks.size() - 2].rate() >= blocks.back().rate()) {
      Block b = blocks.back();
      blocks.pop_back();
      blocks.back().sum_conf += b.sum_conf;
      blocks.back().right += b.right;
      blocks.back().cells += b.cells;
    }
  }
  for (bool merged = true; merged && blocks.size() > 1;) {
    merged = false;
    for (size_t b = 0; b < blocks.size(); ++b) {
      if (blocks[b].cells >= min_cells) continue;
      // Pool with the smaller neighbour (the last block with the one before it).
      size_t with = b + 1;
      if (b + 1 == blocks.size() || (b > 0 && blocks[b - 1].cells < blocks[b + 1].cells)) with = b - 1;
      const size_t lo = std::min(b, with), hi = std::max(b, with);
      blocks[lo].sum_conf += blocks[hi].sum_conf;
      blocks[lo].right += blocks[hi].right;
      blocks[lo].cells += blocks[hi].cells;
      blocks.erase(blocks.begin() + std::ptrdiff_t(hi));
      merged = true;
      break;
    }
  }
  for (const Block& b : blocks) {
    const double x = b.sum_conf / b.cells, y = (b.right + 1.0) / (b.cells + 2.0);
    if (!m.x.empty() && x <= m.x.back()) continue;  // equal confidences: keep the first knot
    m.x.push_back(x);
    m.y.push_back(m.y.empty() ? y : std::max(y, m.y.back()));
  }
  return m;
}

Reliability reliability(const cv::Mat& prob, const std::vector<int>& y) {
  Reliability out;
  const int n = prob.rows, k_classes = prob.cols;
  constexpr int kBins = 10;
  std::vector<double> conf(static_cast<size_t>(n));
  std::vector<uint8_t> right(static_cast<size_t>(n));
  double brier = 0;
  for (int i = 0; i < n; ++i) {
    const float* p = prob.ptr<float>(i);
    const int pred = int(std::max_element(p, p + k_classes) - p);
    conf[size_t(i)] = p[pred];
    right[size_t(i)] = pred == y[size_t(i)];
    for (int k = 0; k < k_classes; ++k) {
      const double e = p[k] - (k == y[size_t(i)] ? 1.0 : 0.0);
      brier += e * e;
    }
  }
  out.brier = n ? brier / n : 0;
  auto bin_of = [](const std::vector<size_t>& members, const std::vector<double>& c, const std::vector<uint8_t>& r,
                   double lo, double hi) {
    ReliabilityBin b;
    b.lo = lo;
    b.hi = hi;
    b.cells = int(members.size());
    for (size_t i : members) {
      b.mean_confidence += c[i];
      b.accuracy += r[i];
    }
    if (b.cells) {
      b.mean_confidence /= b.cells;
      b.accuracy /= b.cells;
    }
    return b;
  };
  std::vector<std::vector<size_t>> equal_width(kBins);
  for (int i = 0; i < n; ++i) equal_width[size_t(std::min(kBins - 1, int(conf[size_t(i)] * kBins)))].push_back(size_t(i));
  int non_empty = 0;
  for (int b = 0; b < kBins; ++b) {
    const ReliabilityBin rb = bin_of(equal_width[size_t(b)], conf, right, double(b) / kBins, double(b + 1) / kBins);
    if (rb.cells) {
      const double gap = std::fabs(rb.accuracy - rb.mean_confidence);
      out.ece += gap * rb.cells / std::max(1, n);
      out.mean_bin_gap += gap;
      ++non_empty;
    }
    out.bins.push_back(rb);
  }
  if (non_empty) out.mean_bin_gap /= non_empty;
  // Equal-mass bins: cells in confidence order (index order on ties), ten equal slices.
  std::vector<size_t> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return conf[a] < conf[b]; });
  int mass_non_empty = 0;
  for (int b = 0; b < kBins && n > 0; ++b) {
    const size_t from = size_t(b) * size_t(n) / kBins, to = size_t(b + 1) * size_t(n) / kBins;
    if (to <= from) continue;
    const std::vector<size_t> members(order.begin() + std::ptrdiff_t(from), order.begin() + std::ptrdiff_t(to));
    const ReliabilityBin rb = bin_of(members, conf, right, conf[order[from]], conf[order[to - 1]]);
    out.mean_bin_gap_equal_mass += std::fabs(rb.accuracy - rb.mean_confidence);
    ++mass_non_empty;
    out.mass_bins.push_back(rb);
  }
  if (mass_non_empty) out.mean_bin_gap_equal_mass /= mass_non_empty;
  return out;
}

cv::Mat PairwiseModel::decisions(const cv::Mat& samples) const {
  cv::Mat d(samples.rows, int(svms.size()), CV_32F, cv::Scalar(0));
  for (size_t m = 0; m < svms.size(); ++m) {
    if (!svms[m]) continue;
    static const std::vector<float> unweighted;
    const std::vector<float>& w = m < pair_weights.size() ? pair_weights[m] : unweighted;
    const std::vector<float> v = raw_decisions(*svms[m], samples, w);
    for (int i = 0; i < samples.rows; ++i) d.at<float>(i, int(m)) = v[size_t(i)];
  }
  return d;
}

cv::Mat PairwiseModel::probabilities(const cv::Mat& samples, bool map) const {
  std::vector<uint8_t> present(svms.size());
  for (size_t m = 0; m < svms.size(); ++m) present[m] = svms[m] != nullptr;
  cv::Mat p = probabilities_from(decisions(samples), pairs, sigmoids, present, classes);
  if (forest && forest_weight > 0) blend_probabilities(p, forest_probabilities(*forest, samples, classes), forest_weight);
  if (map) confidence_map.apply(p);
  return p;
}

PairwiseModel train_calibrated(const cv::Mat& x, const std::vector<int>& y, int n_classes, double c,
                               double gamma, bool balance, const std::vector<int>& fold, int folds,
                               Calibration* cal, const ForestOptions& forest, const SpatialContext* spatial,
                               bool pair_weights) {
  const int n = x.rows;
  PairwiseModel model;
  model.classes = n_classes;
  model.pairs = class_pairs(n_classes);
  const int n_pairs = int(model.pairs.size());
  model.svms.assign(size_t(n_pairs), nullptr);
  if (pair_weights) model.pair_weights.assign(size_t(n_pairs), {});
  std::vector<std::vector<int>> test_idx(static_cast<size_t>(folds));
  for (int i = 0; i < n; ++i) test_idx[size_t(fold[size_t(i)])].push_back(i);
  std::vector<cv::Mat> train_x(static_cast<size_t>(folds)), test_x(static_cast<size_t>(folds));
  std::vector<std::vector<int>> train_y(static_cast<size_t>(folds));
  for (int f = 0; f < folds; ++f) {
    std::vector<int> tr;
    for (int i = 0; i < n; ++i)
      if (fold[size_t(i)] != f) tr.push_back(i);
    train_x[size_t(f)] = select_rows(x, tr);
    for (int i : tr) train_y[size_t(f)].push_back(y[size_t(i)]);
    test_x[size_t(f)] = select_rows(x, test_idx[size_t(f)]);
  }
  // The spatial step: fold f's neighbour cells (rows of spatial->x, nb_rows[f]) are scored
  // by fold f's models too; nb_of[i] = positions in nb_rows[fold i] of sample i's neighbours.
  const bool use_spatial = spatial && spatial->weight > 0;
  std::vector<std::vector<int>> nb_rows(static_cast<size_t>(folds)), nb_of(use_spatial ? size_t(n) : 0);
  std::vector<cv::Mat> nb_x(static_cast<size_t>(folds)), nb_oof(static_cast<size_t>(folds));
  if (use_spatial) {
    CV_Assert(spatial->neighbours.size() == size_t(n) && spatial->x.cols == x.cols);
    for (int f = 0; f < folds; ++f) {
      std::vector<int>& rows = nb_rows[size_t(f)];
      for (int i : test_idx[size_t(f)]) rows.insert(rows.end(), spatial->neighbours[size_t(i)].begin(), spatial->neighbours[size_t(i)].end());
      std::sort(rows.begin(), rows.end());
      rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
      for (int i : test_idx[size_t(f)])
        for (int j : spatial->neighbours[size_t(i)])
          nb_of[size_t(i)].push_back(int(std::lower_bound(rows.begin(), rows.end(), j) - rows.begin()));
      nb_x[size_t(f)] = select_rows(spatial->x, rows);
      nb_oof[size_t(f)] = cv::Mat(int(rows.size()), n_pairs, CV_32F, cv::Scalar(0));
    }
  }
  // Out-of-fold decision values: fold f's cells scored by pair SVMs trained on the other
  // folds. Jobs: (fold, pair), then one per pair for the final model.
  cv::Mat oof(n, n_pairs, CV_32F, cv::Scalar(0));
  std::vector<std::vector<uint8_t>> seen(size_t(folds), std::vector<uint8_t>(size_t(n_pairs), 0));
  const int jobs = folds * n_pairs + n_pairs;
  cv::parallel_for_(cv::Range(0, jobs), [&](const cv::Range& range) {
    for (int job = range.start; job < range.end; ++job) {
      const int m = job % n_pairs;
      if (job >= folds * n_pairs) {
        PairFit fit = fit_pair(x, y, model.pairs[size_t(m)], c, gamma, balance, pair_weights);
        model.svms[size_t(m)] = fit.svm;
        if (pair_weights && fit.svm) model.pair_weights[size_t(m)] = std::move(fit.weights);
        continue;
      }
      const int f = job / n_pairs;
      if (test_idx[size_t(f)].empty()) continue;
      const PairFit fit = fit_pair(train_x[size_t(f)], train_y[size_t(f)], model.pairs[size_t(m)], c, gamma, balance,
                                   pair_weights);
      if (!fit.svm) continue;
      seen[size_t(f)][size_t(m)] = 1;
      const std::vector<float> v = raw_decisions(*fit.svm, test_x[size_t(f)], fit.weights);
      for (size_t i = 0; i < v.size(); ++i) oof.at<float>(test_idx[size_t(f)][i], m) = v[i];
      if (use_spatial && !nb_x[size_t(f)].empty()) {
        const std::vector<float> u = raw_decisions(*fit.svm, nb_x[size_t(f)], fit.weights);
        for (size_t i = 0; i < u.size(); ++i) nb_oof[size_t(f)].at<float>(int(i), m) = u[i];
      }
    }
  });
  // The forest: out-of-fold vote shares of each fold's cells from a forest trained on the
  // other folds, and the model's forest on every sample (jobs write disjoint rows).
  const bool use_forest = forest.weight > 0 && forest.trees > 0;
  cv::Mat forest_oof;
  std::vector<cv::Mat> nb_forest(static_cast<size_t>(folds));
  if (use_forest) {
    forest_oof = cv::Mat(n, n_classes, CV_32F, cv::Scalar(0));
    cv::parallel_for_(cv::Range(0, folds + 1), [&](const cv::Range& range) {
      for (int f = range.start; f < range.end; ++f) {
        if (f == folds) {
          model.forest = fit_forest(x, y, n_classes, forest, balance);
          continue;
        }
        if (test_idx[size_t(f)].empty()) continue;
        const auto rf = fit_forest(train_x[size_t(f)], train_y[size_t(f)], n_classes, forest, balance);
        if (!rf) continue;
        const cv::Mat p = forest_probabilities(*rf, test_x[size_t(f)], n_classes);
        for (size_t i = 0; i < test_idx[size_t(f)].size(); ++i) p.row(int(i)).copyTo(forest_oof.row(test_idx[size_t(f)][i]));
        if (use_spatial) nb_forest[size_t(f)] = forest_probabilities(*rf, nb_x[size_t(f)], n_classes);
      }
    });
    if (model.forest) model.forest_weight = forest.weight;
  }
  // A pair whose out-of-fold values lack one of its classes (a class labelled in a single
  // region, held out in the only fold that has it) gets the sigmoid of the final model's
  // own decision values on its training cells, flattened (A / 2): in-sample values are
  // overconfident, and with one region nothing better is known.
  std::vector<PlattSigmoid> fallback(static_cast<size_t>(n_pairs));
  for (int m = 0; m < n_pairs; ++m) {
    if (!model.svms[size_t(m)]) continue;
    const ClassPair& pr = model.pairs[size_t(m)];
    std::vector<int> idx;
    std::vector<uint8_t> pos;
    for (int i = 0; i < n; ++i)
      if (y[size_t(i)] == pr.i || y[size_t(i)] == pr.j) {
        idx.push_back(i);
        pos.push_back(y[size_t(i)] == pr.i);
      }
    const std::vector<float> v = raw_decisions(*model.svms[size_t(m)], select_rows(x, idx),
                                               pair_weights ? model.pair_weights[size_t(m)] : std::vector<float>{});
    PlattSigmoid sg = fit_platt(std::vector<double>(v.begin(), v.end()), pos);
    sg.a *= 0.5;
    fallback[size_t(m)] = sg;
  }
  // Sigmoid of pair m from the out-of-fold values of its two classes' cells whose fold
  // model knew the pair; folds ex1, ex2 >= 0 are left out (cross-fitting).
  auto fit_pair_sigmoid = [&](int m, int ex1, int ex2) {
    std::vector<double> dv;
    std::vector<uint8_t> pos;
    const ClassPair& pr = model.pairs[size_t(m)];
    for (int i = 0; i < n; ++i) {
      const int f = fold[size_t(i)];
      if (f == ex1 || f == ex2 || !seen[size_t(f)][size_t(m)]) continue;
      if (y[size_t(i)] != pr.i && y[size_t(i)] != pr.j) continue;
      dv.push_back(oof.at<float>(i, m));
      pos.push_back(y[size_t(i)] == pr.i);
    }
    bool has_pos = false, has_neg = false;
    for (uint8_t v : pos) (v ? has_pos : has_neg) = true;
    if (!has_pos || !has_neg) return fallback[size_t(m)];
    return fit_platt(dv, pos);
  };
  // Coupled probabilities of fold g's cells with sigmoids fitted without folds g and ex.
  auto fold_probabilities = [&](int g, int ex) {
    std::vector<PlattSigmoid> sig(static_cast<size_t>(n_pairs));
    for (int m = 0; m < n_pairs; ++m)
      if (seen[size_t(g)][size_t(m)]) sig[size_t(m)] = fit_pair_sigmoid(m, g, ex);
    cv::Mat p = probabilities_from(select_rows(oof, test_idx[size_t(g)]), model.pairs, sig, seen[size_t(g)], n_classes);
    if (use_forest) blend_probabilities(p, select_rows(forest_oof, test_idx[size_t(g)]), forest.weight);
    if (!use_spatial) return p;
    cv::Mat q = probabilities_from(nb_oof[size_t(g)], model.pairs, sig, seen[size_t(g)], n_classes);
    if (use_forest && !nb_forest[size_t(g)].empty()) blend_probabilities(q, nb_forest[size_t(g)], forest.weight);
    std::vector<std::vector<int>> nb;
    for (int i : test_idx[size_t(g)]) nb.push_back(nb_of[size_t(i)]);
    return smooth_with_neighbours(p, q, nb, spatial->weight);
  };
  // Confidence and hit (0/1) of each row of probabilities against the labels of cells idx.
  auto top_label = [&](const cv::Mat& p, const std::vector<int>& idx, std::vector<double>& conf,
                       std::vector<uint8_t>& right) {
    for (int r = 0; r < p.rows; ++r) {
      const float* v = p.ptr<float>(r);
      const int pred = int(std::max_element(v, v + n_classes) - v);
      conf.push_back(v[pred]);
      right.push_back(pred == y[size_t(idx[size_t(r)])]);
    }
  };
  if (use_spatial) model.neighbour_weight = spatial->weight;
  model.sigmoids.resize(size_t(n_pairs));
  for (int m = 0; m < n_pairs; ++m) model.sigmoids[size_t(m)] = fit_pair_sigmoid(m, -1, -1);
  // Cross-fitted probabilities of every fold (sigmoids without the fold itself).
  std::vector<cv::Mat> crossfit(static_cast<size_t>(folds));
  for (int f = 0; f < folds; ++f)
    if (!test_idx[size_t(f)].empty()) crossfit[size_t(f)] = fold_probabilities(f, -1);
  // The model's recalibration map: fitted on all of them.
  {
    std::vector<double> conf;
    std::vector<uint8_t> right;
    for (int f = 0; f < folds; ++f)
      if (!test_idx[size_t(f)].empty()) top_label(crossfit[size_t(f)], test_idx[size_t(f)], conf, right);
    model.confidence_map = fit_confidence_map(conf, right);
  }
  if (!cal) return model;

  Calibration& out = *cal;
  out.folds = folds;
  cv::Mat raw(n, n_classes, CV_32F, cv::Scalar(0));
  out.oof_probabilities = cv::Mat(n, n_classes, CV_32F, cv::Scalar(0));
  for (int f = 0; f < folds; ++f) {
    if (test_idx[size_t(f)].empty()) continue;
    // Nested: fold f's map is fitted on the other folds' probabilities, whose sigmoids
    // were fitted without fold f as well.
    std::vector<double> conf;
    std::vector<uint8_t> right;
    for (int g = 0; g < folds; ++g)
      if (g != f && !test_idx[size_t(g)].empty()) top_label(fold_probabilities(g, f), test_idx[size_t(g)], conf, right);
    const ConfidenceMap map_f = fit_confidence_map(conf, right);
    const cv::Mat& p = crossfit[size_t(f)];
    cv::Mat mapped = p.clone();
    map_f.apply(mapped);
    for (size_t i = 0; i < test_idx[size_t(f)].size(); ++i) {
      p.row(int(i)).copyTo(raw.row(test_idx[size_t(f)][i]));
      mapped.row(int(i)).copyTo(out.oof_probabilities.row(test_idx[size_t(f)][i]));
    }
  }
  out.before_map = reliability(raw, y);
  static_cast<Reliability&>(out) = reliability(out.oof_probabilities, y);
  out.confusion.assign(size_t(n_classes), std::vector<int>(size_t(n_classes), 0));
  for (int i = 0; i < n; ++i) {
    const float* p = out.oof_probabilities.ptr<float>(i);
    const int pred = int(std::max_element(p, p + n_classes) - p);
    ++out.confusion[size_t(y[size_t(i)])][size_t(pred)];
  }
  long long right = 0;
  double recall_sum = 0;
  int classes_present = 0;
  out.precision.assign(size_t(n_classes), 0);
  out.recall.assign(size_t(n_classes), 0);
  for (int k = 0; k < n_classes; ++k) {
    long long row = 0, colsum = 0;
    for (int j = 0; j < n_classes; ++j) {
      row += out.confusion[size_t(k)][size_t(j)];
      colsum += out.confusion[size_t(j)][size_t(k)];
    }
    const int tp = out.confusion[size_t(k)][size_t(k)];
    right += tp;
    out.precision[size_t(k)] = colsum ? double(tp) / double(colsum) : 0.0;
    out.recall[size_t(k)] = row ? double(tp) / double(row) : 0.0;
    if (row) {
      recall_sum += out.recall[size_t(k)];
      ++classes_present;
    }
  }
  out.accuracy = n ? double(right) / n : 0;
  out.balanced_accuracy = classes_present ? recall_sum / classes_present : 0;
  return model;
}

std::vector<float> fisher_weights(const cv::Mat& x, const std::vector<int>& y, int k) {
  const int d = x.cols, n = x.rows;
  std::vector<double> mean(size_t(d), 0), between(size_t(d), 0), within(size_t(d), 0);
  std::vector<std::vector<double>> cm(size_t(k), std::vector<double>(size_t(d), 0));
  std::vector<int> count(size_t(k), 0);
  for (int i = 0; i < n; ++i) {
    const float* p = x.ptr<float>(i);
    ++count[size_t(y[size_t(i)])];
    for (int c = 0; c < d; ++c) cm[size_t(y[size_t(i)])][size_t(c)] += p[c], mean[size_t(c)] += p[c];
  }
  for (int c = 0; c < d; ++c) mean[size_t(c)] /= std::max(1, n);
  for (int j = 0; j < k; ++j)
    if (count[size_t(j)])
      for (int c = 0; c < d; ++c) cm[size_t(j)][size_t(c)] /= count[size_t(j)];
  for (int i = 0; i < n; ++i) {
    const float* p = x.ptr<float>(i);
    for (int c = 0; c < d; ++c) {
      const double e = p[c] - cm[size_t(y[size_t(i)])][size_t(c)];
      within[size_t(c)] += e * e;
    }
  }
  for (int j = 0; j < k; ++j)
    for (int c = 0; c < d; ++c) {
      const double e = cm[size_t(j)][size_t(c)] - mean[size_t(c)];
      between[size_t(c)] += count[size_t(j)] * e * e;
    }
  std::vector<double> score(static_cast<size_t>(d));
  double total = 0;
  for (int c = 0; c < d; ++c) total += score[size_t(c)] = between[size_t(c)] / std::max(1e-12, within[size_t(c)]);
  std::vector<float> w(size_t(d), 1.0f);
  if (!(total > 0)) return w;
  for (int c = 0; c < d; ++c) w[size_t(c)] = float(std::sqrt(score[size_t(c)] / (total / d)));
  return w;
}

std::vector<float> NoveltyModel::distance(const cv::Mat& raw) const {
  std::vector<float> out(size_t(raw.rows), 0.0f);
  if (reference.empty() || raw.rows == 0) return out;
  const cv::Mat samples = scaled(raw, weights);
  const int kk = std::min(k, reference.rows);
  constexpr int kChunk = 4096;
  for (int r0 = 0; r0 < samples.rows; r0 += kChunk) {
    const int r1 = std::min(samples.rows, r0 + kChunk);
    cv::Mat dist, nidx;
    cv::batchDistance(samples.rowRange(r0, r1), reference, dist, CV_32F, nidx, cv::NORM_L2, kk);
    for (int i = 0; i < dist.rows; ++i) {
      double s = 0;
      for (int j = 0; j < kk; ++j) s += dist.at<float>(i, j);
      out[size_t(r0 + i)] = float(s / kk);
    }
  }
  return out;
}

NoveltyModel fit_novelty(const cv::Mat& raw, const std::vector<int>& fold, int k, double quantile,
                         const std::vector<float>& weights) {
  NoveltyModel m;
  m.k = k;
  m.weights = weights;
  m.reference = weights.empty() ? raw.clone() : scaled(raw, weights);  // scaled() copies
  const cv::Mat& x = m.reference;
  int folds = 0;
  for (int f : fold) folds = std::max(folds, f + 1);
  std::vector<float> d;
  for (int f = 0; f < folds; ++f) {
    std::vector<int> in, out;
    for (int i = 0; i < x.rows; ++i) (fold[size_t(i)] == f ? in : out).push_back(i);
    if (in.empty() || out.empty()) continue;
    NoveltyModel other;
    other.k = k;
    other.reference = select_rows(x, out);
    const std::vector<float> v = other.distance(select_rows(x, in));
    d.insert(d.end(), v.begin(), v.end());
  }
  if (d.empty()) {
    m.threshold = 1e30;  // no fold structure: nothing is unknown
    return m;
  }
  std::sort(d.begin(), d.end());
  const size_t at = std::min(d.size() - 1, size_t(std::ceil(quantile * double(d.size()))) - (d.size() > 0 ? 1 : 0));
  m.threshold = d[at];
  return m;
}

}  // namespace heatcover::classify
