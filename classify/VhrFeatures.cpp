// The VHR texture and shape features of classify/VhrFeatures.hpp (OpenCV filters on one row
// strip, statistics per cell over its valid pixels).
#include "classify/VhrFeatures.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "geo/Gdal.hpp"

namespace heatcover::classify {
namespace {

constexpr int kLbp = 10;
constexpr std::array<double, 3> kEdge = {0.05, 0.1, 0.2};
constexpr std::array<double, 5> kMbiShare = {0.05, 0.1, 0.2, 0.4, 0.6};

int uniform_lbp(int code) {
  int transitions = 0;
  for (int b = 0; b < 8; ++b) transitions += ((code >> b) & 1) != ((code >> ((b + 1) % 8)) & 1);
  return transitions <= 2 ? __builtin_popcount(unsigned(code)) : 9;
}

// Mean over 4 directions and the lengths of the white top-hats (bright structures shorter
// than the line in some direction: roofs) and the mean of the dark top-hats.
void top_hats(const cv::Mat& grey, int ppc, cv::Mat& mbi, cv::Mat& dark) {
  mbi = cv::Mat::zeros(grey.size(), CV_32F);
  dark = cv::Mat::zeros(grey.size(), CV_32F);
  int used = 0;
  for (double share : kMbiShare) {
    const int len = std::max(3, int(std::lround(share * ppc)) | 1);
    cv::Mat horizontal = cv::Mat::ones(1, len, CV_8U), vertical = cv::Mat::ones(len, 1, CV_8U);
    cv::Mat diag = cv::Mat::eye(len, len, CV_8U), anti;
    cv::flip(diag, anti, 1);
    cv::Mat white_min, dark_min;
    bool first = true;
    for (const cv::Mat* se : {&horizontal, &vertical, &diag, &anti}) {
      cv::Mat open, close;
      cv::morphologyEx(grey, open, cv::MORPH_OPEN, *se, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
      cv::morphologyEx(grey, close, cv::MORPH_CLOSE, *se, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
      const cv::Mat white = grey - open, black = close - grey;
      mbi += white;
      if (first) {
        dark_min = black.clone();
        first = false;
      } else {
        dark_min = cv::min(dark_min, black);
      }
    }
    dark += dark_min;
    ++used;
  }
  mbi /= float(4 * used);
  dark /= float(used);
}

}  // namespace

double vhr_value_gain(const std::string& image, int band, double scale) {
  // The mean of a 256 x 256 decimated read (no statistics are computed into the image's
  // side files).
  geo::DatasetPtr ds = geo::open_raster(image);
  GDALRasterBand* b = ds->GetRasterBand(band + 1);
  if (!b) return 1.0;
  std::vector<float> v(size_t(256) * 256);
  if (b->RasterIO(GF_Read, 0, 0, ds->GetRasterXSize(), ds->GetRasterYSize(), v.data(), 256, 256, GDT_Float32, 0, 0,
                  nullptr) != CE_None) {
    CPLErrorReset();
    return 1.0;
  }
  double sum = 0;
  for (float x : v) sum += x;
  const double m = sum / double(v.size()) * scale;
  return m > 1e-6 && m < 0.2 ? 0.4 / m : 1.0;
}

int vhr_feature_count() { return kLbp + int(kEdge.size()) + 3 + 5 + 2; }

std::vector<std::string> vhr_feature_names() {
  std::vector<std::string> n;
  for (int i = 0; i < kLbp; ++i) n.push_back("vhr_lbp2_" + std::to_string(i));
  for (const char* s : {"vhr_edges_005", "vhr_edges_010", "vhr_edges_020", "vhr_coherence_mean",
                        "vhr_coherence_weighted", "vhr_coherence_cell", "vhr_mbi_mean", "vhr_mbi_std",
                        "vhr_mbi_share_005", "vhr_mbi_share_010", "vhr_dark_tophat_mean", "vhr_laplacian_mean",
                        "vhr_dark_share"})
    n.push_back(s);
  return n;
}

cv::Mat vhr_row_features(const cv::Mat& grey, const geo::CellRowPixels& px) {
  const int ppc = px.ppc, cols = px.cols;
  cv::Mat out(cols, vhr_feature_count(), CV_32F, cv::Scalar(0));
  if (cols == 0 || ppc < 4) return out;
  cv::Mat gx, gy, lap, padded;
  cv::Sobel(grey, gx, CV_32F, 1, 0, 3, 0.25, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(grey, gy, CV_32F, 0, 1, 3, 0.25, 0.0, cv::BORDER_REPLICATE);
  cv::Laplacian(grey, lap, CV_32F, 1, 1.0, 0.0, cv::BORDER_REPLICATE);
  // Structure tensor over a window of about 1/16 of the cell side.
  const double sigma = std::max(1.0, ppc / 16.0);
  cv::Mat jxx, jyy, jxy;
  cv::GaussianBlur(gx.mul(gx), jxx, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  cv::GaussianBlur(gy.mul(gy), jyy, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  cv::GaussianBlur(gx.mul(gy), jxy, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  // The top-hats on a half-resolution copy when the cells are large (the lines shorten
  // with it, so the ground lengths stay), read back at each pixel's half-resolution sample.
  const int step = ppc >= 32 ? 2 : 1;
  cv::Mat mbi, dark, small = grey;
  if (step > 1) cv::resize(grey, small, cv::Size(grey.cols / step, grey.rows / step), 0, 0, cv::INTER_AREA);
  top_hats(small, ppc / step, mbi, dark);
  cv::copyMakeBorder(grey, padded, 2, 2, 2, 2, cv::BORDER_REPLICATE);
  static const int dy[8] = {-2, -1, 0, 1, 2, 1, 0, -1};
  static const int dx[8] = {0, 1, 2, 1, 0, -1, -2, -1};
  for (int c = 0; c < cols; ++c) {
    std::array<double, kLbp> lbp{};
    std::array<double, 3> edges{};
    double n = 0, coh = 0, coh_w = 0, energy = 0, sxx = 0, syy = 0, sxy = 0, m1 = 0, m2 = 0, mbi5 = 0, mbi10 = 0,
           dk = 0, lp = 0, darkp = 0;
    for (int y = 0; y < ppc; ++y)
      for (int xi = 0; xi < ppc; ++xi) {
        if (!px.is_valid(c, y, xi)) continue;
        const int x = c * ppc + xi;
        ++n;
        const float centre = padded.at<float>(y + 2, x + 2);
        int code = 0;
        for (int k = 0; k < 8; ++k)
          if (padded.at<float>(y + 2 + dy[k], x + 2 + dx[k]) >= centre) code |= 1 << k;
        lbp[size_t(uniform_lbp(code))] += 1;
        const double g = std::hypot(gx.at<float>(y, x), gy.at<float>(y, x));
        for (size_t e = 0; e < kEdge.size(); ++e) edges[e] += g > kEdge[e];
        const double a = jxx.at<float>(y, x), b = jyy.at<float>(y, x), d = jxy.at<float>(y, x);
        const double tr = a + b, diff = std::sqrt((a - b) * (a - b) + 4 * d * d);
        const double co = tr > 1e-9 ? diff / tr : 0.0;
        coh += co;
        coh_w += co * tr;
        energy += tr;
        sxx += gx.at<float>(y, x) * gx.at<float>(y, x);
        syy += gy.at<float>(y, x) * gy.at<float>(y, x);
        sxy += gx.at<float>(y, x) * gy.at<float>(y, x);
        const int ys = std::min(mbi.rows - 1, y / step), xs = std::min(mbi.cols - 1, x / step);
        const double m = mbi.at<float>(ys, xs);
        m1 += m;
        m2 += m * m;
        mbi5 += m > 0.05;
        mbi10 += m > 0.1;
        dk += dark.at<float>(ys, xs);
        lp += std::abs(lap.at<float>(y, x));
        darkp += centre < 0.15f;
      }
    if (n == 0) continue;
    float* f = out.ptr<float>(c);
    int k = 0;
    for (double v : lbp) f[k++] = float(v / n);
    for (double v : edges) f[k++] = float(v / n);
    f[k++] = float(coh / n);
    f[k++] = float(energy > 1e-12 ? coh_w / energy : 0.0);
    const double tr = sxx + syy;
    f[k++] = float(tr > 1e-12 ? std::sqrt((sxx - syy) * (sxx - syy) + 4 * sxy * sxy) / tr : 0.0);
    const double mean = m1 / n;
    f[k++] = float(mean);
    f[k++] = float(std::sqrt(std::max(0.0, m2 / n - mean * mean)));
    f[k++] = float(mbi5 / n);
    f[k++] = float(mbi10 / n);
    f[k++] = float(dk / n);
    f[k++] = float(lp / n);
    f[k++] = float(darkp / n);
  }
  return out;
}

}  // namespace heatcover::classify
