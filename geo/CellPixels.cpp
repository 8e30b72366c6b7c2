// CellPixelReader: the pixels of one row of cells at a time. Direct RasterIO windows
// when the image is in the grid CRS (resampled to ppc x ppc samples per cell when the
// pixel size does not divide the cell size); otherwise a warped VRT (GDALWarp, -of VRT)
// aligned on the cell grid, read row of cells by row of cells. Memory is one row of cells
// plus GDAL's block cache (capped here unless the user set GDAL_CACHEMAX).
#include <cpl_string.h>
#include <gdal_utils.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/GridCrs.hpp"
#include "geo/BandLayout.hpp"
#include "geo/Gdal.hpp"
#include "geo/Georef.hpp"
#include "geo/Overview.hpp"
#include "geo/PixelSampling.hpp"
#include "geo/Raster.hpp"

namespace heatcover::geo {
namespace {

constexpr GIntBig kDefaultCacheBytes = 256LL * 1024 * 1024;

void bound_block_cache() {
  if (CPLGetConfigOption("GDAL_CACHEMAX", nullptr) == nullptr &&
      GDALGetCacheMax64() > kDefaultCacheBytes)
    GDALSetCacheMax64(kDefaultCacheBytes);
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

struct CellPixelReader::Impl {
  std::string path;
  CellGrid grid;
  OpenedImage image;      // the image (and its --src-nodata VRT)
  GDALDataset* src = nullptr;
  DatasetPtr warped;      // declared after the image: closed first
  GDALDataset* read = nullptr;
  Georef georef;
  BandLayout layout;      // of the dataset actually read (the VRT when warped)
  BandRoles roles;        // of the source image
  PixelSampling sampling;
  OverviewChoice overview;  // the level read (geo/Overview.hpp); every handle opens the same
  std::vector<std::string> open_options;
  double scale = 1;
  bool mask_per_band = false;  // per-band no-data: a pixel is invalid when every band is no-data
  bool all_valid = false;
  std::vector<uint8_t> mask_tmp;

  void open_warped(const OGRSpatialReference& grid_srs) {
    const int ppc = sampling.ppc;
    // Pixels of the level read per cell side.
    const double native = std::max(sampling.native_x / overview.factor_x, sampling.native_y / overview.factor_y);
    char* wkt = nullptr;
    grid_srs.exportToWkt(&wkt);
    const std::string wkt_s = wkt ? wkt : "";
    CPLFree(wkt);
    CPLStringList args;
    for (const char* a : {"-of", "VRT", "-t_srs"}) args.AddString(a);
    args.AddString(wkt_s.c_str());
    args.AddString("-te");
    args.AddString(fmt(grid.origin_x).c_str());
    args.AddString(fmt(grid.origin_y - grid.rows * grid.cell_size_m).c_str());
    args.AddString(fmt(grid.origin_x + grid.cols * grid.cell_size_m).c_str());
    args.AddString(fmt(grid.origin_y).c_str());
    args.AddString("-ts");
    args.AddString(std::to_string(static_cast<long long>(grid.cols) * ppc).c_str());
    args.AddString(std::to_string(static_cast<long long>(grid.rows) * ppc).c_str());
    args.AddString("-r");
    args.AddString(native > 1.25 * ppc ? "average" : "bilinear");
    if (layout.alpha_band == 0) args.AddString("-dstalpha");
    // The level was chosen when the image was opened (geo/Overview.hpp).
    args.AddString("-ovr");
    args.AddString("NONE");
    args.AddString("-wo");
    args.AddString("UNIFIED_SRC_NODATA=YES");
    clear_gdal_error();
    GDALWarpAppOptions* opts = GDALWarpAppOptionsNew(args.List(), nullptr);
    if (!opts) fail(ExitCode::Internal, path, "bad warp options (" + last_gdal_error() + ")");
    GDALDatasetH in[1] = {GDALDataset::ToHandle(src)};
    int usage_error = 0;
    GDALDatasetH out = GDALWarp("", nullptr, 1, in, opts, &usage_error);
    GDALWarpAppOptionsFree(opts);
    if (!out)
      fail(ExitCode::Crs, path, "cannot reproject the image onto the cell grid (" + last_gdal_error() + ")");
    warped.reset(GDALDataset::FromHandle(out));
    read = warped.get();
    layout = band_layout(*read);
    if (layout.alpha_band == 0)
      fail(ExitCode::Internal, path, "warped image has no alpha band");
  }
};

CellPixelReader::CellPixelReader(const std::string& path, const CellGrid& grid)
    : CellPixelReader(path, grid, PixelReadOptions{}) {}

CellPixelReader::CellPixelReader(const std::string& path, const CellGrid& grid,
                                 const PixelReadOptions& options)
    : impl_(std::make_unique<Impl>()) {
  const DefaultStage stage("tile");
  init_gdal();
  bound_block_cache();
  Impl& m = *impl_;
  m.path = path;
  m.grid = grid;
  if (grid.rows <= 0 || grid.cols <= 0 || !(grid.cell_size_m > 0))
    fail(ExitCode::Internal, path, "empty cell grid");
  m.image = open_image(path, options.src_nodata);
  m.src = m.image.get();
  m.georef = checked_georef(*m.src, path);
  m.layout = band_layout(*m.src);
  m.roles = m.layout.roles;
  m.roles.alpha = -1;  // indices are into colour bands; alpha is consumed as validity
  m.scale = value_scale(*m.src, m.layout);
  const OGRSpatialReference grid_crs = geo::grid_srs(grid, path);
  m.sampling = plan_sampling(*m.src, m.georef.srs, grid_crs, grid, path);
  if (options.max_pixels_per_cell > 0) m.sampling.ppc = std::min(m.sampling.ppc, options.max_pixels_per_cell);
  // Read the coarsest overview that still gives ppc samples per cell side (and only it, so
  // RasterIO does not pick a coarser one); the grid and ppc stay, the pixels get larger.
  m.overview = choose_overview(*m.src, m.sampling);
  m.open_options = overview_open_options(m.overview);
  if (!m.open_options.empty()) {
    m.image = open_image(path, options.src_nodata, m.open_options);
    m.src = m.image.get();
    m.georef = checked_georef(*m.src, path);
    m.layout = band_layout(*m.src);
  }
  m.read = m.src;
  if (!m.sampling.same_crs) m.open_warped(grid_crs);
  const int flags = m.read->GetRasterBand(m.layout.colour_bands[0])->GetMaskFlags();
  m.all_valid = (flags & GMF_ALL_VALID) != 0;
  m.mask_per_band = !m.all_valid && !(flags & GMF_PER_DATASET);
}

CellPixelReader::~CellPixelReader() = default;

int CellPixelReader::pixels_per_cell() const { return impl_->sampling.ppc; }
int CellPixelReader::band_count() const { return static_cast<int>(impl_->layout.colour_bands.size()); }
BandRoles CellPixelReader::roles() const { return impl_->roles; }
double CellPixelReader::scale() const { return impl_->scale; }

CellRowPixels CellPixelReader::read_row(int row) {
  const DefaultStage stage("tile");
  Impl& m = *impl_;
  if (row < 0 || row >= m.grid.rows)
    fail(ExitCode::Internal, m.path, "cell row " + std::to_string(row) + " outside the grid");
  CellRowPixels out;
  out.row = row;
  out.cols = m.grid.cols;
  out.ppc = m.sampling.ppc;
  out.bands = band_count();
  const int ppc = out.ppc;
  const long long buf_w = static_cast<long long>(out.cols) * ppc;
  out.values.assign(static_cast<size_t>(out.bands) * ppc * buf_w, 0.0f);
  out.valid.assign(static_cast<size_t>(ppc) * buf_w, 0);

  // The part of this row's sample buffer that falls inside the raster being read, and
  // the (fractional) pixel window it covers.
  int bx_lo = 0, bx_hi = static_cast<int>(buf_w), by_lo = 0, by_hi = ppc;
  double win_x = 0, win_y = 0, win_w = 0, win_h = 0;
  const int W = m.read->GetRasterXSize(), H = m.read->GetRasterYSize();
  if (m.warped) {
    win_x = 0;
    win_w = static_cast<double>(buf_w);
    win_y = static_cast<double>(row) * ppc;
    win_h = ppc;
  } else {
    const auto& gt = m.georef.gt;
    const double step_x = m.grid.cell_size_m / ppc / gt[1];
    const double step_y = m.grid.cell_size_m / ppc / -gt[5];
    const double ox = (m.grid.origin_x - gt[0]) / gt[1];
    const double oy = (gt[3] - (m.grid.origin_y - row * m.grid.cell_size_m)) / -gt[5];
    // A sample is inside when its centre is inside the image.
    bx_lo = std::max(0, static_cast<int>(std::ceil(-ox / step_x - 0.5 - 1e-9)));
    bx_hi = static_cast<int>(std::min<double>(buf_w, std::ceil((W - ox) / step_x - 0.5 - 1e-9)));
    by_lo = std::max(0, static_cast<int>(std::ceil(-oy / step_y - 0.5 - 1e-9)));
    by_hi = static_cast<int>(std::min<double>(ppc, std::ceil((H - oy) / step_y - 0.5 - 1e-9)));
    if (bx_hi <= bx_lo || by_hi <= by_lo) return out;  // row entirely outside the image
    win_x = std::max(0.0, ox + bx_lo * step_x);
    win_y = std::max(0.0, oy + by_lo * step_y);
    win_w = std::min<double>(W, ox + bx_hi * step_x) - win_x;
    win_h = std::min<double>(H, oy + by_hi * step_y) - win_y;
  }
  const int nbx = bx_hi - bx_lo, nby = by_hi - by_lo;
  int x_off = static_cast<int>(std::floor(win_x + 1e-6));
  int y_off = static_cast<int>(std::floor(win_y + 1e-6));
  int x_size = std::min(W - x_off, std::max(1, static_cast<int>(std::ceil(win_x + win_w - 1e-6)) - x_off));
  int y_size = std::min(H - y_off, std::max(1, static_cast<int>(std::ceil(win_y + win_h - 1e-6)) - y_off));
  GDALRasterIOExtraArg extra;
  INIT_RASTERIO_EXTRA_ARG(extra);
  const bool exact = x_size == nbx && y_size == nby && std::fabs(win_x - x_off) < 1e-6 &&
                     std::fabs(win_y - y_off) < 1e-6;
  if (!exact) {
    extra.bFloatingPointWindowValidity = TRUE;
    extra.dfXOff = win_x;
    extra.dfYOff = win_y;
    extra.dfXSize = win_w;
    extra.dfYSize = win_h;
    extra.eResampleAlg = (x_size > nbx || y_size > nby) ? GRIORA_Average : GRIORA_NearestNeighbour;
  }

  std::vector<int> bands = m.layout.colour_bands;
  const GSpacing px = sizeof(float), line = px * buf_w, band_space = line * ppc;
  float* first = out.values.data() + static_cast<size_t>(by_lo) * buf_w + bx_lo;
  clear_gdal_error();
  if (m.read->RasterIO(GF_Read, x_off, y_off, x_size, y_size, first, nbx, nby, GDT_Float32,
                       static_cast<int>(bands.size()), bands.data(), px, line, band_space, &extra) != CE_None)
    fail(ExitCode::Input, m.path, "cannot read pixels (" + last_gdal_error() + ")");

  // Validity.
  uint8_t* vfirst = out.valid.data() + static_cast<size_t>(by_lo) * buf_w + bx_lo;
  auto read_mask = [&](GDALRasterBand* mask, uint8_t* dst) {
    if (mask->RasterIO(GF_Read, x_off, y_off, x_size, y_size, dst, nbx, nby, GDT_Byte, 1,
                       static_cast<GSpacing>(buf_w), &extra) != CE_None)
      fail(ExitCode::Input, m.path, "cannot read the validity mask (" + last_gdal_error() + ")");
  };
  if (m.warped) {
    read_mask(m.read->GetRasterBand(m.layout.alpha_band), vfirst);
  } else if (m.all_valid) {
    for (int y = 0; y < nby; ++y) std::memset(vfirst + static_cast<size_t>(y) * buf_w, 255, nbx);
  } else if (!m.mask_per_band) {
    read_mask(m.read->GetRasterBand(bands[0])->GetMaskBand(), vfirst);
  } else {
    // Per-band no-data: invalid only where every colour band is no-data.
    m.mask_tmp.assign(out.valid.size(), 0);
    uint8_t* tfirst = m.mask_tmp.data() + static_cast<size_t>(by_lo) * buf_w + bx_lo;
    for (int b : bands) {
      read_mask(m.read->GetRasterBand(b)->GetMaskBand(), tfirst);
      for (size_t i = 0; i < out.valid.size(); ++i) out.valid[i] = std::max(out.valid[i], m.mask_tmp[i]);
    }
  }
  for (auto& v : out.valid) v = v >= 128 ? 1 : 0;
  return out;
}

}  // namespace heatcover::geo
