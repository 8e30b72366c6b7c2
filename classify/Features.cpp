#include "classify/Features.hpp"

#include "classify/VhrFeatures.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace heatcover::classify {
namespace {

// Uniform LBP(8,1): codes with at most two 0/1 transitions map to their number of ones
// (0..8), every other code to bin 9.
std::array<uint8_t, 256> make_uniform_lbp_table() {
  std::array<uint8_t, 256> t{};
  for (int code = 0; code < 256; ++code) {
    int transitions = 0;
    for (int b = 0; b < 8; ++b) transitions += ((code >> b) & 1) != ((code >> ((b + 1) % 8)) & 1);
    t[size_t(code)] = transitions <= 2 ? uint8_t(__builtin_popcount(unsigned(code))) : uint8_t(9);
  }
  return t;
}
const std::array<uint8_t, 256> kUniformLbp = make_uniform_lbp_table();
constexpr int kLbpBins = 10;
constexpr int kInvariants = 5;
constexpr int kOrientationShape = 3;  // peak, beside-peak and perpendicular shares

struct Moments {
  double sum = 0, sum2 = 0;
  int n = 0;
  void add(double v) {
    sum += v;
    sum2 += v * v;
    ++n;
  }
  double mean() const { return n ? sum / n : 0.0; }
  double stddev() const {
    if (n < 2) return 0.0;
    const double m = mean();
    return std::sqrt(std::max(0.0, sum2 / n - m * m));
  }
};

// The row strip as an RGB float image in [0, 1] (channels in B,G,R order for OpenCV).
cv::Mat strip_bgr(const geo::CellRowPixels& px, const BandLayout& layout) {
  const int h = px.ppc, w = px.cols * px.ppc;
  cv::Mat bgr(h, w, CV_32FC3);
  int r = layout.roles.red, g = layout.roles.green, b = layout.roles.blue;
  if (!layout.has_colour()) {
    const int grey = layout.roles.gray >= 0 ? layout.roles.gray : 0;
    r = g = b = grey;
  }
  const float s = static_cast<float>(layout.scale);
  const size_t plane = size_t(h) * w;
  for (int y = 0; y < h; ++y) {
    auto* row = bgr.ptr<cv::Vec3f>(y);
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      row[x] = cv::Vec3f(std::clamp(px.values[size_t(b) * plane + i] * s, 0.0f, 1.0f),
                         std::clamp(px.values[size_t(g) * plane + i] * s, 0.0f, 1.0f),
                         std::clamp(px.values[size_t(r) * plane + i] * s, 0.0f, 1.0f));
    }
  }
  return bgr;
}

}  // namespace

int base_feature_count(const BandLayout& layout, const FeatureOptions& o) {
  return 6 + o.hue_bins + 4 + 2 + o.orientation_bins + kLbpBins + (layout.has_nir() ? 5 : 0) +
         (layout.colour_invariants(o.invariants) ? kInvariants : 0) +
         (o.orientation_shape ? kOrientationShape : 0) + (o.vhr ? vhr_feature_count() : 0);
}

std::vector<std::string> base_feature_names(const BandLayout& layout, const FeatureOptions& o) {
  std::vector<std::string> n = {"L_mean", "a_mean", "b_mean", "L_std", "a_std", "b_std"};
  for (int i = 0; i < o.hue_bins; ++i) n.push_back("hue_hist_" + std::to_string(i));
  for (const char* s : {"S_mean", "S_std", "V_mean", "V_std", "grad_mean", "grad_std"}) n.push_back(s);
  for (int i = 0; i < o.orientation_bins; ++i) n.push_back("grad_orient_" + std::to_string(i));
  for (int i = 0; i < kLbpBins; ++i) n.push_back("lbp_" + std::to_string(i));
  if (layout.has_nir())
    for (const char* s : {"ndvi_mean", "ndvi_std", "ndwi_mean", "ndwi_std", "nir_mean"}) n.push_back(s);
  if (layout.colour_invariants(o.invariants))
    for (const char* s : {"chroma_r_mean", "chroma_g_mean", "ngrdi_mean", "ngrdi_std", "nbrdi_mean"}) n.push_back(s);
  if (o.orientation_shape)
    for (const char* s : {"grad_orient_peak", "grad_orient_beside_peak", "grad_orient_perpendicular"}) n.push_back(s);
  if (o.vhr)
    for (const auto& v : vhr_feature_names()) n.push_back(v);
  return n;
}

cv::Mat row_features(const geo::CellRowPixels& px, const BandLayout& layout,
                     const FeatureOptions& o, std::vector<float>* valid_fraction) {
  const int ppc = px.ppc, cols = px.cols, w = cols * ppc;
  const int dims = base_feature_count(layout, o);
  cv::Mat out(cols, dims, CV_32F, cv::Scalar(0));
  if (valid_fraction) valid_fraction->assign(size_t(cols), 0.0f);
  if (cols == 0 || ppc == 0) return out;

  const cv::Mat bgr = strip_bgr(px, layout);
  cv::Mat lab, hsv;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);  // L in [0,100], a/b about [-127,127]
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);  // H in [0,360), S and V in [0,1]
  cv::Mat lightness(ppc, w, CV_32F);
  cv::extractChannel(lab, lightness, 0);
  lightness /= 100.0f;
  cv::Mat gx, gy, magnitude, angle;
  cv::Sobel(lightness, gx, CV_32F, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(lightness, gy, CV_32F, 0, 1, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::cartToPolar(gx, gy, magnitude, angle, true);
  cv::Mat padded;
  cv::copyMakeBorder(lightness, padded, 1, 1, 1, 1, cv::BORDER_REPLICATE);

  const bool nir = layout.has_nir();
  const bool inv = layout.colour_invariants(o.invariants);
  const size_t plane = size_t(ppc) * w;
  const float s = static_cast<float>(layout.scale);
  static const int dy[8] = {-1, -1, -1, 0, 1, 1, 1, 0};
  static const int dx[8] = {-1, 0, 1, 1, 1, 0, -1, -1};

  for (int c = 0; c < cols; ++c) {
    Moments L, A, B, S, V, G, ndvi, ndwi, nirm, cr, cg, ngr, nbr;
    std::vector<double> hue(size_t(o.hue_bins), 0.0), orient(size_t(o.orientation_bins), 0.0);
    std::array<double, kLbpBins> lbp{};
    double grad_total = 0;
    for (int y = 0; y < ppc; ++y) {
      for (int xi = 0; xi < ppc; ++xi) {
        if (!px.is_valid(c, y, xi)) continue;
        const int x = c * ppc + xi;
        const cv::Vec3f l = lab.at<cv::Vec3f>(y, x);
        const cv::Vec3f h = hsv.at<cv::Vec3f>(y, x);
        L.add(l[0]);
        A.add(l[1]);
        B.add(l[2]);
        S.add(h[1]);
        V.add(h[2]);
        const int hb = std::min(o.hue_bins - 1, int(h[0] / 360.0f * o.hue_bins));
        hue[size_t(hb)] += h[1];
        const float m = magnitude.at<float>(y, x);
        G.add(m);
        grad_total += m;
        const float a = std::fmod(angle.at<float>(y, x), 180.0f);
        orient[size_t(std::min(o.orientation_bins - 1, int(a / 180.0f * o.orientation_bins)))] += m;
        const float centre = padded.at<float>(y + 1, x + 1);
        int code = 0;
        for (int k = 0; k < 8; ++k)
          if (padded.at<float>(y + 1 + dy[k], x + 1 + dx[k]) >= centre) code |= 1 << k;
        lbp[kUniformLbp[size_t(code)]] += 1;
        if (inv) {
          const cv::Vec3f p = bgr.at<cv::Vec3f>(y, x);  // B, G, R in [0, 1]
          const float sum = p[0] + p[1] + p[2];
          cr.add(sum > 1e-6f ? p[2] / sum : 1.0f / 3.0f);
          cg.add(sum > 1e-6f ? p[1] / sum : 1.0f / 3.0f);
          ngr.add(p[1] + p[2] > 1e-6f ? (p[1] - p[2]) / (p[1] + p[2]) : 0.0f);
          nbr.add(p[0] + p[2] > 1e-6f ? (p[0] - p[2]) / (p[0] + p[2]) : 0.0f);
        }
        if (nir) {
          const size_t i = size_t(y) * w + x;
          const float vn = px.values[size_t(layout.roles.nir) * plane + i] * s;
          const float vr = px.values[size_t(layout.roles.red) * plane + i] * s;
          const float vg = px.values[size_t(layout.roles.green) * plane + i] * s;
          ndvi.add(vn + vr > 1e-6f ? (vn - vr) / (vn + vr) : 0.0f);
          ndwi.add(vg + vn > 1e-6f ? (vg - vn) / (vg + vn) : 0.0f);
          nirm.add(vn);
        }
      }
    }
    const int n = L.n;
    if (valid_fraction) (*valid_fraction)[size_t(c)] = float(n) / float(ppc * ppc);
    if (n == 0) continue;
    float* f = out.ptr<float>(c);
    int k = 0;
    // Scaled so that every group has values of order 1 before standardisation.
    f[k++] = float(L.mean() / 100.0);
    f[k++] = float(A.mean() / 100.0);
    f[k++] = float(B.mean() / 100.0);
    f[k++] = float(L.stddev() / 100.0);
    f[k++] = float(A.stddev() / 100.0);
    f[k++] = float(B.stddev() / 100.0);
    for (double v : hue) f[k++] = float(v / n);
    f[k++] = float(S.mean());
    f[k++] = float(S.stddev());
    f[k++] = float(V.mean());
    f[k++] = float(V.stddev());
    f[k++] = float(G.mean());
    f[k++] = float(G.stddev());
    for (double v : orient) f[k++] = float(grad_total > 1e-9 ? v / grad_total : 0.0);
    for (double v : lbp) f[k++] = float(v / n);
    if (nir) {
      f[k++] = float(ndvi.mean());
      f[k++] = float(ndvi.stddev());
      f[k++] = float(ndwi.mean());
      f[k++] = float(ndwi.stddev());
      f[k++] = float(nirm.mean());
    }
    if (inv) {
      f[k++] = float(cr.mean());
      f[k++] = float(cg.mean());
      f[k++] = float(ngr.mean());
      f[k++] = float(ngr.stddev());
      f[k++] = float(nbr.mean());
    }
    if (o.orientation_shape) {
      // The histogram seen from its largest bin (the first, on ties): rotating the cell
      // moves the bins but not these shares.
      const size_t nb = orient.size();
      const size_t top = size_t(std::max_element(orient.begin(), orient.end()) - orient.begin());
      const double t = grad_total > 1e-9 ? grad_total : 1.0;
      f[k++] = float(orient[top] / t);
      f[k++] = float((orient[(top + 1) % nb] + orient[(top + nb - 1) % nb]) / t);
      f[k++] = float(orient[(top + nb / 2) % nb] / t);
    }
  }
  if (o.vhr) {
    const int v = vhr_feature_count();
    vhr_row_features(lightness, px).copyTo(out.colRange(dims - v, dims));
  }
  return out;
}

std::vector<cv::Mat> row_cell_images(const geo::CellRowPixels& px, const BandLayout& layout) {
  const cv::Mat bgr = strip_bgr(px, layout);
  std::vector<cv::Mat> out;
  out.reserve(size_t(px.cols));
  for (int c = 0; c < px.cols; ++c) {
    cv::Mat cell = bgr(cv::Rect(c * px.ppc, 0, px.ppc, px.ppc));
    cv::Mat rgb8;
    cv::cvtColor(cell, rgb8, cv::COLOR_BGR2RGB);
    rgb8.convertTo(rgb8, CV_8UC3, 255.0);
    out.push_back(rgb8);
  }
  return out;
}

std::vector<int> usable_neighbours(int i, int rows, int cols, const std::vector<uint8_t>& usable) {
  std::vector<int> out;
  const int r = i / cols, c = i % cols;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (!dr && !dc) continue;
      const int rr = r + dr, cc = c + dc;
      if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
      if (usable[size_t(rr * cols + cc)]) out.push_back(rr * cols + cc);
    }
  return out;
}

cv::Mat add_context(const cv::Mat& base, int rows, int cols, const std::vector<uint8_t>& usable) {
  CV_Assert(base.rows == rows * cols && base.type() == CV_32F);
  const int d = base.cols;
  cv::Mat out(base.rows, 2 * d, CV_32F, cv::Scalar(0));
  base.copyTo(out.colRange(0, d));
  std::vector<double> acc(static_cast<size_t>(d));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      std::fill(acc.begin(), acc.end(), 0.0);
      const int i = r * cols + c;
      const std::vector<int> nb = usable_neighbours(i, rows, cols, usable);
      for (int j : nb) {
        const float* f = base.ptr<float>(j);
        for (int k = 0; k < d; ++k) acc[size_t(k)] += f[k];
      }
      const int n = int(nb.size());
      float* o = out.ptr<float>(i) + d;
      const float* self = base.ptr<float>(i);
      for (int k = 0; k < d; ++k) o[k] = n ? float(acc[size_t(k)] / n) : self[k];
    }
  }
  return out;
}

}  // namespace heatcover::classify

// ---- window (multi-scale shape) features -------------------------------------------------
namespace heatcover::classify {
namespace {

// One channel of a row strip (L* in [0, 1], or NDVI) plus its validity, stacked for the
// rows above, at and below the current row (3 ppc tall; missing rows are invalid).
struct WindowStrip {
  cv::Mat lightness, ndvi, a, b;  // CV_32F, 3ppc x cols*ppc
  cv::Mat valid;                  // CV_8U
};

void fill_rows(const geo::CellRowPixels* px, const BandLayout& layout, int y0, WindowStrip& s) {
  if (!px) return;
  const int ppc = px->ppc, w = px->cols * ppc;
  const cv::Mat bgr = strip_bgr(*px, layout);
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  const size_t plane = size_t(ppc) * w;
  const float sc = static_cast<float>(layout.scale);
  for (int y = 0; y < ppc; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      if (!px->valid[i]) continue;
      const cv::Vec3f l = lab.at<cv::Vec3f>(y, x);
      s.lightness.at<float>(y0 + y, x) = l[0] / 100.0f;
      s.a.at<float>(y0 + y, x) = l[1] / 100.0f;
      s.b.at<float>(y0 + y, x) = l[2] / 100.0f;
      s.valid.at<uint8_t>(y0 + y, x) = 1;
      if (layout.has_nir()) {
        const float vn = px->values[size_t(layout.roles.nir) * plane + i] * sc;
        const float vr = px->values[size_t(layout.roles.red) * plane + i] * sc;
        s.ndvi.at<float>(y0 + y, x) = vn + vr > 1e-6f ? (vn - vr) / (vn + vr) : 0.0f;
      }
    }
  }
}

double quantile(std::vector<float>& v, double q) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

// Coherence of the summed structure tensor: 1 = every gradient along one direction.
double coherence(double jxx, double jyy, double jxy) {
  const double tr = jxx + jyy;
  return tr > 1e-12 ? std::sqrt((jxx - jyy) * (jxx - jyy) + 4 * jxy * jxy) / tr : 0.0;
}

constexpr float kEdgeThreshold = 0.25f;  // Sobel magnitude on L* in [0, 1]: a clear edge
constexpr float kTopHatThreshold = 0.08f;  // a blob 8 L* units brighter than its surround

}  // namespace

int window_feature_count(const BandLayout& layout) { return int(window_feature_names(layout).size()); }

std::vector<std::string> window_feature_names(const BandLayout& layout) {
  std::vector<std::string> n = {"cell_L_p10", "cell_L_p50", "cell_L_p90", "cell_edge_density",
                                "cell_coherence", "cell_tophat_mean", "cell_tophat_fraction",
                                "cell_line_mean", "cell_line_excess", "cell_line_dominance",
                                "win_L_mean", "win_L_std", "win_L_p10", "win_L_p90", "win_a_mean",
                                "win_b_mean", "win_edge_density", "win_coherence", "win_tophat_fraction",
                                "win_line_excess", "win_line_dominance"};
  if (layout.has_nir())
    for (const char* s : {"cell_ndvi_p10", "cell_ndvi_p50", "cell_ndvi_p90", "win_ndvi_mean", "win_ndvi_std"})
      n.push_back(s);
  return n;
}

cv::Mat window_features(const geo::CellRowPixels* prev, const geo::CellRowPixels& cur,
                        const geo::CellRowPixels* next, const BandLayout& layout,
                        const FeatureOptions& o) {
  const int ppc = cur.ppc, cols = cur.cols, w = cols * ppc, h = 3 * ppc;
  const int dims = window_feature_count(layout);
  cv::Mat out(cols, dims, CV_32F, cv::Scalar(0));
  if (cols == 0 || ppc == 0) return out;
  WindowStrip s;
  s.lightness = cv::Mat(h, w, CV_32F, cv::Scalar(0));
  s.ndvi = cv::Mat(h, w, CV_32F, cv::Scalar(0));
  s.a = cv::Mat(h, w, CV_32F, cv::Scalar(0));
  s.b = cv::Mat(h, w, CV_32F, cv::Scalar(0));
  s.valid = cv::Mat(h, w, CV_8U, cv::Scalar(0));
  fill_rows(prev, layout, 0, s);
  fill_rows(&cur, layout, ppc, s);
  fill_rows(next, layout, 2 * ppc, s);

  cv::Mat gx, gy;
  cv::Sobel(s.lightness, gx, CV_32F, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(s.lightness, gy, CV_32F, 0, 1, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
  // Small bright blobs (houses): white top-hat with a 3 x 3 square.
  cv::Mat opened, tophat;
  cv::morphologyEx(s.lightness, opened, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  tophat = s.lightness - opened;
  // Bright long lines (roads): opening with a line element in 4 directions; the largest
  // response survives along a road of any of these directions, not on blobs.
  const int len = std::max(3, o.line_length_px | 1);
  std::array<cv::Mat, 4> lines;
  {
    cv::Mat hor = cv::Mat::ones(1, len, CV_8U), ver = cv::Mat::ones(len, 1, CV_8U);
    cv::Mat diag = cv::Mat::eye(len, len, CV_8U), anti;
    cv::flip(diag, anti, 1);
    const cv::Mat se[4] = {hor, ver, diag, anti};
    for (int k = 0; k < 4; ++k)
      cv::morphologyEx(s.lightness, lines[size_t(k)], cv::MORPH_OPEN, se[k], {-1, -1}, 1, cv::BORDER_REPLICATE);
  }
  cv::Mat line_max = lines[0].clone();
  for (int k = 1; k < 4; ++k) cv::max(line_max, lines[size_t(k)], line_max);
  // Background lightness: what a line stands out from.
  cv::Mat background;
  cv::morphologyEx(s.lightness, background, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {len, len}));

  struct Acc {
    std::vector<float> l, nd;
    double sl = 0, sl2 = 0, sa = 0, sb = 0, snd = 0, snd2 = 0;
    double jxx = 0, jyy = 0, jxy = 0, top = 0, line = 0, excess = 0;
    std::array<double, 4> dir{};
    int n = 0, edges = 0, tophats = 0;
  };
  auto add = [&](Acc& a, int y, int x) {
    const float l = s.lightness.at<float>(y, x);
    a.l.push_back(l);
    a.sl += l;
    a.sl2 += double(l) * l;
    a.sa += s.a.at<float>(y, x);
    a.sb += s.b.at<float>(y, x);
    const float nd = s.ndvi.at<float>(y, x);
    a.nd.push_back(nd);
    a.snd += nd;
    a.snd2 += double(nd) * nd;
    const double dx = gx.at<float>(y, x), dy = gy.at<float>(y, x);
    a.jxx += dx * dx;
    a.jyy += dy * dy;
    a.jxy += dx * dy;
    a.edges += std::sqrt(dx * dx + dy * dy) > kEdgeThreshold;
    const float t = tophat.at<float>(y, x);
    a.top += t;
    a.tophats += t > kTopHatThreshold;
    const float lm = line_max.at<float>(y, x);
    a.line += lm;
    a.excess += std::max(0.0f, lm - background.at<float>(y, x));
    for (int k = 0; k < 4; ++k) a.dir[size_t(k)] += lines[size_t(k)].at<float>(y, x) - background.at<float>(y, x);
    ++a.n;
  };
  auto dominance = [](const Acc& a) {
    const auto [lo, hi] = std::minmax_element(a.dir.begin(), a.dir.end());
    return a.n ? (*hi - *lo) / a.n : 0.0;
  };

  for (int c = 0; c < cols; ++c) {
    Acc cell, win;
    for (int y = 0; y < h; ++y) {
      for (int x = std::max(0, (c - 1) * ppc); x < std::min(w, (c + 2) * ppc); ++x) {
        if (!s.valid.at<uint8_t>(y, x)) continue;
        add(win, y, x);
        if (y >= ppc && y < 2 * ppc && x >= c * ppc && x < (c + 1) * ppc) add(cell, y, x);
      }
    }
    if (cell.n == 0) continue;
    float* f = out.ptr<float>(c);
    int k = 0;
    const double cn = cell.n, wn = win.n;
    f[k++] = float(quantile(cell.l, 0.1));
    f[k++] = float(quantile(cell.l, 0.5));
    f[k++] = float(quantile(cell.l, 0.9));
    f[k++] = float(cell.edges / cn);
    f[k++] = float(coherence(cell.jxx, cell.jyy, cell.jxy));
    f[k++] = float(cell.top / cn);
    f[k++] = float(cell.tophats / cn);
    f[k++] = float(cell.line / cn);
    f[k++] = float(cell.excess / cn);
    f[k++] = float(dominance(cell));
    const double wm = win.sl / wn;
    f[k++] = float(wm);
    f[k++] = float(std::sqrt(std::max(0.0, win.sl2 / wn - wm * wm)));
    f[k++] = float(quantile(win.l, 0.1));
    f[k++] = float(quantile(win.l, 0.9));
    f[k++] = float(win.sa / wn);
    f[k++] = float(win.sb / wn);
    f[k++] = float(win.edges / wn);
    f[k++] = float(coherence(win.jxx, win.jyy, win.jxy));
    f[k++] = float(win.tophats / wn);
    f[k++] = float(win.excess / wn);
    f[k++] = float(dominance(win));
    if (layout.has_nir()) {
      f[k++] = float(quantile(cell.nd, 0.1));
      f[k++] = float(quantile(cell.nd, 0.5));
      f[k++] = float(quantile(cell.nd, 0.9));
      const double nm = win.snd / wn;
      f[k++] = float(nm);
      f[k++] = float(std::sqrt(std::max(0.0, win.snd2 / wn - nm * nm)));
    }
  }
  return out;
}

}  // namespace heatcover::classify
