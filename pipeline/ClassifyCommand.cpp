// heatcover classify IMAGE (--labels LABELS | --model MODEL) -o HEAT.tif, or
// heatcover classify --landcover LC.tif [--table TABLE.csv] -o HEAT.tif (classify/Classify.hpp).
#include <iostream>

#include "classify/Classify.hpp"
#include "classify/HeatProfile.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Units.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/QgisOutputs.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {

int classify_command(int argc, char** argv) {
  CommonOptions common;
  ClassifyCli c;
  classify::ClassifyOptions& o = c.options;
  bool list_profiles = false;
  po::options_description desc("Options");
  desc.add_options()("profiles", po::bool_switch(&list_profiles),
                     "list the built-in heat profiles (--profile NAME) on stdout, one a line, and exit");
  add_classify_options(desc, c, StageScope::Command);
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("image", 1);
  const ParsedArgs args = parse("classify", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("classify", "[options] IMAGE (--labels LABELS | --model MODEL) -o HEAT.tif\n"
               "       heatcover classify [options] --landcover LC.tif [--table TABLE.csv] -o HEAT.tif",
               "Classifies every cell of IMAGE (per-cell colour, texture, NIR-index and neighbour\n"
               "features, RBF SVM with C and gamma chosen by cross-validation on the labelled cells)\n"
               "and maps each class to a heat by --profile. A cell is labelled by a point inside it,\n"
               "a line crossing it or a polygon covering at least half of it. With --landcover the\n"
               "heat comes from an existing land-cover raster through a code -> heat table. Writes\n"
               "HEAT.tif: band 1 heat (Float32, no-data -1), band 2 class index (class names as\n"
               "category names and CLASS_<i> metadata; 'unknown' for terrain no label resembles),\n"
               "band 3 confidence (calibrated probability of the class), band 4 novelty (> 1 =\n"
               "unknown). The summary leads with the region-fold accuracy.\n"
               "-co options go to the GeoTIFF driver; -of sets the --classes-out format.",
               desc);
    return 0;
  }
  if (list_profiles) {
    for (const auto& name : classify::builtin_profile_names()) std::cout << name << '\n';
    return 0;
  }
  finish_classify_options(c, args.vm, common);
  classify::validate(o);  // the library's range checks (run_classify makes them too)
  const classify::ClassifyResult r = classify::run_classify(o, make_progress(common));
  pipeline::style_classify_outputs(o, r);
  log_info(r.summary + " -> " + (o.output == "-" ? std::string("stdout") : o.output));
  return 0;
}

}  // namespace heatcover::cli
