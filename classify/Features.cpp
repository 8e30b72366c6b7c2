#include "classify/Features.hpp"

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
  return 6 + o.hue_bins + 4 + 2 + o.orientation_bins + kLbpBins + (layout.has_nir() ? 5 : 0);
}

std::vector<std::string> base_feature_names(const BandLayout& layout, const FeatureOptions& o) {
  std::vector<std::string> n = {"L_mean", "a_mean", "b_mean", "L_std", "a_std", "b_std"};
  for (int i = 0; i < o.hue_bins; ++i) n.push_back("hue_hist_" + std::to_string(i));
  for (const char* s : {"S_mean", "S_std", "V_mean", "V_std", "grad_mean", "grad_std"}) n.push_back(s);
  for (int i = 0; i < o.orientation_bins; ++i) n.push_back("grad_orient_" + std::to_string(i));
  for (int i = 0; i < kLbpBins; ++i) n.push_back("lbp_" + std::to_string(i));
  if (layout.has_nir())
    for (const char* s : {"ndvi_mean", "ndvi_std", "ndwi_mean", "ndwi_std", "nir_mean"}) n.push_back(s);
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
  const size_t plane = size_t(ppc) * w;
  const float s = static_cast<float>(layout.scale);
  static const int dy[8] = {-1, -1, -1, 0, 1, 1, 1, 0};
  static const int dx[8] = {-1, 0, 1, 1, 1, 0, -1, -1};

  for (int c = 0; c < cols; ++c) {
    Moments L, A, B, S, V, G, ndvi, ndwi, nirm;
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

cv::Mat add_context(const cv::Mat& base, int rows, int cols, const std::vector<uint8_t>& usable) {
  CV_Assert(base.rows == rows * cols && base.type() == CV_32F);
  const int d = base.cols;
  cv::Mat out(base.rows, 2 * d, CV_32F, cv::Scalar(0));
  base.copyTo(out.colRange(0, d));
  std::vector<double> acc(static_cast<size_t>(d));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      std::fill(acc.begin(), acc.end(), 0.0);
      int n = 0;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if (!dr && !dc) continue;
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
          const int j = rr * cols + cc;
          if (!usable[size_t(j)]) continue;
          const float* f = base.ptr<float>(j);
          for (int k = 0; k < d; ++k) acc[size_t(k)] += f[k];
          ++n;
        }
      }
      const int i = r * cols + c;
      float* o = out.ptr<float>(i) + d;
      const float* self = base.ptr<float>(i);
      for (int k = 0; k < d; ++k) o[k] = n ? float(acc[size_t(k)] / n) : self[k];
    }
  }
  return out;
}

}  // namespace heatcover::classify
