// The change features of classify/ChangeFeatures.hpp and the checks of a --before image.
#include "classify/ChangeFeatures.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "classify/VhrFeatures.hpp"
#include "core/Error.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::classify {
namespace {

constexpr int kBlocks = 4;
constexpr int kHist = 16;

struct Planes {
  cv::Mat grey, r, g, b, grad;  // CV_32F strips in [0, 1]
};

// The planes of a row, resampled to ppc samples per cell when px has another number.
Planes planes(const geo::CellRowPixels& px, const BandLayout& layout, int ppc) {
  const int h = px.ppc, w = px.cols * px.ppc;
  const size_t plane = size_t(h) * w;
  auto band = [&](int k) {
    cv::Mat m(h, w, CV_32F);
    const float s = float(layout.scale);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        m.at<float>(y, x) = std::clamp(px.values[size_t(k) * plane + size_t(y) * w + x] * s, 0.0f, 1.0f);
    return m;
  };
  Planes p;
  if (layout.has_colour()) {
    p.r = band(layout.roles.red);
    p.g = band(layout.roles.green);
    p.b = band(layout.roles.blue);
    p.grey = (p.r + p.g + p.b) / 3.0f;
  } else {
    p.grey = band(layout.roles.gray >= 0 ? layout.roles.gray : 0);
  }
  if (px.ppc != ppc)
    for (cv::Mat* m : {&p.r, &p.g, &p.b, &p.grey})
      if (!m->empty()) cv::resize(cv::Mat(*m), *m, cv::Size(px.cols * ppc, ppc), 0, 0, cv::INTER_AREA);
  cv::Mat gx, gy;
  cv::Sobel(p.grey, gx, CV_32F, 1, 0, 3, 0.25, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(p.grey, gy, CV_32F, 0, 1, 3, 0.25, 0.0, cv::BORDER_REPLICATE);
  cv::magnitude(gx, gy, p.grad);
  return p;
}

// Best normalised correlation of post (less a margin m) with pre at every shift within m,
// and that shift; a flat patch on either side correlates 0.
double best_match(const cv::Mat& post, const cv::Mat& pre, int m, cv::Point* shift = nullptr) {
  if (post.rows <= 2 * m + 2 || post.cols <= 2 * m + 2) return 0;
  const cv::Mat templ = post(cv::Rect(m, m, post.cols - 2 * m, post.rows - 2 * m));
  cv::Scalar mean, sd, pmean, psd;
  cv::meanStdDev(templ, mean, sd);
  cv::meanStdDev(pre, pmean, psd);
  if (sd[0] < 1e-4 || psd[0] < 1e-4) return 0;
  cv::Mat score;
  cv::matchTemplate(pre, templ, score, cv::TM_CCOEFF_NORMED);
  double best = 0;
  cv::Point at;
  cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
  if (shift) *shift = at;
  return std::isfinite(best) ? best : 0.0;
}

std::array<double, 10> lbp_hist(const cv::Mat& grey) {
  static const int dy[8] = {-1, -1, -1, 0, 1, 1, 1, 0}, dx[8] = {-1, 0, 1, 1, 1, 0, -1, -1};
  std::array<double, 10> h{};
  double n = 0;
  for (int y = 1; y + 1 < grey.rows; ++y)
    for (int x = 1; x + 1 < grey.cols; ++x) {
      const float c = grey.at<float>(y, x);
      int code = 0, transitions = 0;
      for (int k = 0; k < 8; ++k)
        if (grey.at<float>(y + dy[k], x + dx[k]) >= c) code |= 1 << k;
      for (int b = 0; b < 8; ++b) transitions += ((code >> b) & 1) != ((code >> ((b + 1) % 8)) & 1);
      h[size_t(transitions <= 2 ? __builtin_popcount(unsigned(code)) : 9)] += 1;
      ++n;
    }
  for (double& v : h) v /= std::max(1.0, n);
  return h;
}

// Histogram of the standardised values (16 bins over -3..3 standard deviations).
std::array<double, kHist> z_hist(const cv::Mat& grey) {
  cv::Scalar mean, sd;
  cv::meanStdDev(grey, mean, sd);
  std::array<double, kHist> h{};
  const double s = std::max(1e-6, sd[0]);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      const double z = (grey.at<float>(y, x) - mean[0]) / s;
      h[size_t(std::clamp(int((z + 3.0) / 6.0 * kHist), 0, kHist - 1))] += 1;
    }
  for (double& v : h) v /= double(grey.total());
  return h;
}

template <size_t N>
double chi2(const std::array<double, N>& a, const std::array<double, N>& b) {
  double d = 0;
  for (size_t i = 0; i < N; ++i)
    if (a[i] + b[i] > 1e-12) d += (a[i] - b[i]) * (a[i] - b[i]) / (a[i] + b[i]);
  return 0.5 * d;
}

double share_above(const cv::Mat& m, double t) { return double(cv::countNonZero(m > t)) / double(m.total()); }

double tarp_share(const Planes& p, const cv::Rect& cell) {
  if (p.b.empty()) return 0;
  const cv::Mat b = p.b(cell), r = p.r(cell), g = p.g(cell);
  const cv::Mat tarp = (b > r + 0.12f) & (b > g + 0.04f) & (b > 0.25f);
  return double(cv::countNonZero(tarp)) / double(cell.area());
}

double mean_of(const cv::Mat& m) { return cv::mean(m)[0]; }

}  // namespace

int change_feature_count() { return 18; }

std::vector<std::string> change_feature_names() {
  return {"chg_match_grey",    "chg_match_grad",   "chg_block_match_mean", "chg_block_match_min",
          "chg_block_under_05", "chg_zdiff_at_best", "chg_grad_mean",       "chg_edges_010",
          "chg_lbp_chi2",      "chg_hist_chi2",    "chg_grey_mean",        "chg_grey_std",
          "chg_log_std_ratio", "chg_chroma_r",     "chg_chroma_b",         "chg_tarp_after",
          "chg_tarp_rise",     "chg_match_zero"};
}

cv::Mat change_row_features(const geo::CellRowPixels& post, const geo::CellRowPixels& pre, const BandLayout& layout,
                            std::vector<float>& pre_valid) {
  const int ppc = post.ppc, cols = post.cols;
  cv::Mat out(cols, change_feature_count(), CV_32F, cv::Scalar(0));
  pre_valid.assign(size_t(cols), 0.0f);
  if (cols == 0 || ppc < 8 || pre.ppc < 1 || pre.cols != cols) return out;
  const Planes a = planes(post, layout, ppc), b = planes(pre, layout, ppc);
  const int margin = std::max(1, int(std::lround(0.05 * ppc)));
  const int block = ppc / kBlocks;
  const int block_margin = std::max(1, std::min(margin, block / 4));
  for (int c = 0; c < cols; ++c) {
    int valid = 0;
    for (int y = 0; y < pre.ppc; ++y)
      for (int x = 0; x < pre.ppc; ++x) valid += pre.is_valid(c, y, x);
    pre_valid[size_t(c)] = float(valid) / float(pre.ppc * pre.ppc);
    const cv::Rect cell(c * ppc, 0, ppc, ppc);
    const cv::Mat ga = a.grey(cell), gb = b.grey(cell);
    cv::Point shift;
    const double match = best_match(ga, gb, margin, &shift);
    double block_sum = 0, block_min = 1, under = 0;
    for (int by = 0; by < kBlocks; ++by)
      for (int bx = 0; bx < kBlocks; ++bx) {
        const cv::Rect r(c * ppc + bx * block, by * block, block, block);
        const double m = best_match(a.grey(r), b.grey(r), block_margin);
        block_sum += m;
        block_min = std::min(block_min, m);
        under += m < 0.5;
      }
    // Standardised lightness difference where the cell matches best.
    const cv::Rect inner(margin, margin, ppc - 2 * margin, ppc - 2 * margin);
    cv::Mat za, zb;
    cv::Scalar ma, sa, mb, sb;
    cv::meanStdDev(ga(inner), ma, sa);
    const cv::Mat pre_at = gb(cv::Rect(shift.x, shift.y, inner.width, inner.height));
    cv::meanStdDev(pre_at, mb, sb);
    za = (ga(inner) - ma[0]) / std::max(1e-4, sa[0]);
    zb = (pre_at - mb[0]) / std::max(1e-4, sb[0]);
    cv::Scalar sda, sdb, mga, mgb;
    cv::meanStdDev(ga, mga, sda);
    cv::meanStdDev(gb, mgb, sdb);
    float* f = out.ptr<float>(c);
    int k = 0;
    f[k++] = float(match);
    f[k++] = float(best_match(a.grad(cell), b.grad(cell), margin));
    f[k++] = float(block_sum / (kBlocks * kBlocks));
    f[k++] = float(block_min);
    f[k++] = float(under / (kBlocks * kBlocks));
    f[k++] = float(mean_of(cv::abs(za - zb)));
    f[k++] = float(mean_of(a.grad(cell)) - mean_of(b.grad(cell)));
    f[k++] = float(share_above(a.grad(cell), 0.1) - share_above(b.grad(cell), 0.1));
    f[k++] = float(chi2(lbp_hist(ga), lbp_hist(gb)));
    f[k++] = float(chi2(z_hist(ga), z_hist(gb)));
    f[k++] = float(mga[0] - mgb[0]);
    f[k++] = float(sda[0] - sdb[0]);
    f[k++] = float(std::log((sda[0] + 1e-3) / (sdb[0] + 1e-3)));
    if (layout.has_colour()) {
      const double sa_sum = mean_of(a.r(cell)) + mean_of(a.g(cell)) + mean_of(a.b(cell)) + 1e-6;
      const double sb_sum = mean_of(b.r(cell)) + mean_of(b.g(cell)) + mean_of(b.b(cell)) + 1e-6;
      f[k++] = float(mean_of(a.r(cell)) / sa_sum - mean_of(b.r(cell)) / sb_sum);
      f[k++] = float(mean_of(a.b(cell)) / sa_sum - mean_of(b.b(cell)) / sb_sum);
    } else {
      k += 2;
    }
    const double tarp = tarp_share(a, cell);
    f[k++] = float(tarp);
    f[k++] = float(tarp - tarp_share(b, cell));
    // Correlation without a shift, against the best: how much the shift mattered.
    f[k++] = float(best_match(ga, gb, 0));
  }
  return out;
}

void check_before_image(const geo::RasterInfo& image, const std::string& before) {
  geo::DatasetPtr a = geo::open_raster(image.path), b = geo::open_raster(before);
  int bands_b = 0;
  for (int i = 1; i <= b->GetRasterCount(); ++i)
    bands_b += b->GetRasterBand(i)->GetColorInterpretation() != GCI_AlphaBand;
  if (bands_b != image.band_count)
    fail(ExitCode::Data, before, "has " + std::to_string(bands_b) + " bands, the image " + image.path + " has " +
                                     std::to_string(image.band_count) + ": --before needs the same bands");
  OGRSpatialReference sa, sb;
  const bool has_a = a->GetSpatialRef() != nullptr, has_b = b->GetSpatialRef() != nullptr;
  if (has_a) sa = *a->GetSpatialRef();
  if (has_b) sb = *b->GetSpatialRef();
  if (has_a != has_b || (has_a && !sa.IsSame(&sb)))
    fail(ExitCode::Crs, before, "is in another CRS than the image " + image.path + "; reproject it (gdalwarp) first");
  double ta[6], tb[6];
  if (a->GetGeoTransform(ta) != CE_None || b->GetGeoTransform(tb) != CE_None)
    fail(ExitCode::Data, before, "has no georeferencing");
  const double pa = std::hypot(ta[1], ta[2]), pb = std::hypot(tb[1], tb[2]);
  if (std::abs(pb / pa - 1.0) > 0.05) {
    char msg[200];
    std::snprintf(msg, sizeof msg, "pixel size %.4g differs from the image's %.4g (more than 5%%); resample it onto the image's grid",
                  pb, pa);
    fail(ExitCode::Data, before, msg);
  }
  auto bounds = [](GDALDataset& d, const double* t, OGREnvelope& e) {
    for (double px : {0.0, double(d.GetRasterXSize())})
      for (double py : {0.0, double(d.GetRasterYSize())}) {
        const double x = t[0] + px * t[1] + py * t[2], y = t[3] + px * t[4] + py * t[5];
        e.Merge(x, y);
      }
  };
  OGREnvelope ea, eb;
  bounds(*a, ta, ea);
  bounds(*b, tb, eb);
  const double w = std::min(ea.MaxX, eb.MaxX) - std::max(ea.MinX, eb.MinX);
  const double h = std::min(ea.MaxY, eb.MaxY) - std::max(ea.MinY, eb.MinY);
  if (!(w > 0 && h > 0)) fail(ExitCode::Data, before, "does not overlap the image " + image.path);
}

FeatureOptions prepare_image_features(FeatureOptions fo, const geo::RasterInfo& image, const std::string& before,
                                      const std::string& model_path) {
  if (model_path.empty()) {
    const double pixel = std::min(image.pixel_size_x_m, image.pixel_size_y_m);
    fo.vhr = is_vhr_pixel(pixel);
    if (fo.vhr && fo.max_pixels_per_cell == FeatureOptions{}.max_pixels_per_cell) fo.max_pixels_per_cell = kVhrPixelsPerCell;
    fo.change = !before.empty();
  } else if (fo.change && before.empty()) {
    fail(ExitCode::Usage, model_path, "the model uses change features: give the pre-event image with --before PRE.tif");
  } else if (!fo.change && !before.empty()) {
    fail(ExitCode::Usage, model_path, "the model was trained without --before; drop --before");
  }
  if (!before.empty()) check_before_image(image, before);
  fo.before = before;
  return fo;
}

}  // namespace heatcover::classify
