#include "geo/BandLayout.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/Text.hpp"

namespace heatcover::geo {
namespace {


bool looks_like_nir(GDALRasterBand& b) {
  const std::string d = lower(b.GetDescription() ? b.GetDescription() : "");
  return d == "nir" || d.find("near") != std::string::npos || d.find("nir") != std::string::npos;
}

}  // namespace

BandLayout band_layout(GDALDataset& ds) {
  BandLayout out;
  const int n = ds.GetRasterCount();
  for (int b = 1; b <= n; ++b) {
    if (ds.GetRasterBand(b)->GetColorInterpretation() == GCI_AlphaBand && out.alpha_band == 0)
      out.alpha_band = b;
    else
      out.colour_bands.push_back(b);
  }
  if (out.alpha_band) out.roles.alpha = out.alpha_band - 1;
  const int nc = static_cast<int>(out.colour_bands.size());
  bool tagged = false;
  for (int i = 0; i < nc; ++i) {
    const GDALColorInterp ci = ds.GetRasterBand(out.colour_bands[i])->GetColorInterpretation();
    if (ci == GCI_RedBand && out.roles.red < 0) out.roles.red = i, tagged = true;
    if (ci == GCI_GreenBand && out.roles.green < 0) out.roles.green = i, tagged = true;
    if (ci == GCI_BlueBand && out.roles.blue < 0) out.roles.blue = i, tagged = true;
  }
  if (tagged) {
    out.roles_reason = "colour interpretation";
    for (int i = 0; i < nc && out.roles.nir < 0; ++i)
      if (looks_like_nir(*ds.GetRasterBand(out.colour_bands[i]))) out.roles.nir = i;
    // A 4th untagged band after R,G,B is near infrared (the usual RGBN order).
    if (out.roles.nir < 0 && nc >= 4) {
      const GDALColorInterp ci = ds.GetRasterBand(out.colour_bands[3])->GetColorInterpretation();
      if (ci == GCI_Undefined || ci == GCI_GrayIndex) {
        out.roles.nir = 3;
        out.roles_reason = "colour interpretation; untagged band 4 read as NIR";
      }
    }
  } else if (nc >= 4) {
    out.roles = BandRoles{0, 1, 2, 3, -1, out.roles.alpha};
    out.roles_reason = "untagged: " + std::to_string(nc) + " bands read as R,G,B,NIR";
  } else if (nc == 3) {
    out.roles = BandRoles{0, 1, 2, -1, -1, out.roles.alpha};
    out.roles_reason = "untagged: 3 bands read as R,G,B";
  } else {
    out.roles.gray = 0;
    out.roles_reason = nc == 1 ? "1 band read as gray" : "untagged: band 1 read as gray";
  }

  // Validity: GDAL's mask band covers alpha, no-data and per-dataset masks alike.
  GDALRasterBand* b1 = ds.GetRasterBand(out.colour_bands.empty() ? 1 : out.colour_bands[0]);
  const int flags = b1->GetMaskFlags();
  int has_nodata = 0;
  const double nodata = b1->GetNoDataValue(&has_nodata);
  if (flags & GMF_ALPHA)
    out.mask_kind = "alpha band " + std::to_string(out.alpha_band ? out.alpha_band : ds.GetRasterCount());
  else if (flags & GMF_NODATA) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", nodata);
    out.mask_kind = std::string("no-data value ") + (has_nodata ? buf : "?") +
                    " (a pixel is invalid when every colour band holds it)";
  } else if (flags & GMF_PER_DATASET)
    out.mask_kind = "per-dataset mask band";
  else
    out.mask_kind = "none: all pixels inside the image are valid";
  return out;
}

double value_scale(GDALDataset& ds, const BandLayout& layout) {
  GDALRasterBand* b1 = ds.GetRasterBand(layout.colour_bands.empty() ? 1 : layout.colour_bands[0]);
  const GDALDataType t = b1->GetRasterDataType();
  if (t == GDT_Byte) return 1.0 / 255.0;
  if (const char* nbits = b1->GetMetadataItem("NBITS", "IMAGE_STRUCTURE")) {
    const int bits = std::atoi(nbits);
    if (bits > 0 && bits < 32 && !GDALDataTypeIsFloating(t)) return 1.0 / (std::pow(2.0, bits) - 1);
  }
  double max_value = 0;
  for (int b : layout.colour_bands) {
    double mm[2] = {0, 0};
    if (ds.GetRasterBand(b)->ComputeRasterMinMax(TRUE, mm) == CE_None)
      max_value = std::max(max_value, mm[1]);
  }
  CPLErrorReset();
  if (GDALDataTypeIsFloating(t) && max_value <= 1.0) return 1.0;
  return max_value > 0 ? 1.0 / max_value : 1.0;
}

}  // namespace heatcover::geo
