// heatcover classify IMAGE (--labels LABELS | --model MODEL) -o HEAT.tif, or
// heatcover classify --landcover LC.tif [--table TABLE.csv] -o HEAT.tif (classify/Classify.hpp).
#include "classify/Classify.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Units.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"

namespace heatcover::cli {

int classify_command(int argc, char** argv) {
  CommonOptions common;
  classify::ClassifyOptions o;
  std::string cell_size = "40m", reduce = "majority";
  bool no_context = false, no_window = false, cv_cells = false, no_balance = false;
  po::options_description desc("Options");
  desc.add_options()
      ("image", po::value(&o.image), "input raster (GeoTIFF or anything GDAL reads)")
      ("output,o", po::value(&o.output), "heat raster (GeoTIFF, one pixel per cell; - = stdout, streamable)")
      ("labels", po::value(&o.labels), "hand labels: points or polygons in any OGR vector format and CRS")
      ("class-field", po::value(&o.label_options.class_field)->default_value("class"), "label field holding the class name")
      ("labels-layer", po::value(&o.label_options.layer), "layer of LABELS to read (default: the first)")
      ("model", po::value(&o.model_in), "classify with a model saved by --save-model (no labels needed)")
      ("save-model", po::value(&o.model_out), "save the trained model (OpenCV FileStorage: .yml, or .json)")
      ("profile", po::value(&o.profile)->default_value("fire"), "class -> heat: fire, flood, earthquake or a class,heat CSV file")
      ("report", po::value(&o.report), "write REPORT.json: labelled cells per class, cross-validated accuracy, confusion matrix, C, gamma")
      ("classes-out", po::value(&o.classes_out), "write the cells with class, heat, reward, labelled (.gpkg, .geojson, ...; -of sets the format)")
      ("cells", po::value(&o.cells), "reuse the cell grid written by heatcover tile (default: tile IMAGE here)")
      ("cell-size", po::value(&cell_size), "cell side on the ground when tiling here (default 40m)")
      ("t_srs", po::value(&o.grid.target_srs), "grid CRS when tiling here (projected, metres)")
      ("min-valid", po::value(&o.min_valid_fraction)->default_value(0.5), "cells with a smaller share of valid pixels get no-data")
      ("folds", po::value(&o.svm.folds)->default_value(5), "k of the k-fold cross-validation that chooses C and gamma")
      ("cv-cells", po::bool_switch(&cv_cells), "choose C and gamma with folds of single cells instead of whole labelled regions")
      ("cv-block", po::value(&o.svm.block_cells)->default_value(o.svm.block_cells), "cross-validation folds made of blocks of N x N cells (0 = single cells)")
      ("seed", po::value(&o.svm.seed)->default_value(o.svm.seed), "seed of the fold assignment")
      ("no-context", po::bool_switch(&no_context), "do not append the neighbour-cell features")
      ("no-window", po::bool_switch(&no_window), "do not append the 3 x 3-cell window shape features")
      ("no-balance", po::bool_switch(&no_balance), "do not weight classes by inverse frequency")
      ("cnn", po::value(&o.cnn_model), "ONNX network whose output is appended to the features (OpenCV DNN)")
      ("cnn-size", po::value(&o.cnn_input_size)->default_value(224), "input side of the --cnn network in pixels")
      ("landcover", po::value(&o.landcover), "heat from a land-cover raster instead of IMAGE (no training)")
      ("table", po::value(&o.table)->default_value("worldcover"), "land-cover code -> heat: worldcover or a code,heat[,name] CSV file")
      ("reduce", po::value(&reduce), "land-cover codes in a cell -> heat: majority (default), mean (of heats) or max");
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("image", 1);
  const ParsedArgs args = parse("classify", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("classify", "[options] IMAGE (--labels LABELS | --model MODEL) -o HEAT.tif\n"
               "       heatcover classify [options] --landcover LC.tif [--table TABLE.csv] -o HEAT.tif",
               "Classifies every cell of IMAGE (per-cell colour, texture, NIR-index and neighbour\n"
               "features, RBF SVM with C and gamma chosen by cross-validation on the labelled cells)\n"
               "and maps each class to a heat by --profile. A cell is labelled by a point inside it\n"
               "or a polygon covering at least half of it. With --landcover the heat comes from an\n"
               "existing land-cover raster through a code -> heat table. Writes HEAT.tif: band 1\n"
               "heat (Float32, no-data -1), band 2 class index (class names as category names and\n"
               "CLASS_<i> metadata).\n"
               "-co options go to the GeoTIFF driver; -of sets the --classes-out format.",
               desc);
    return 0;
  }
  o.grid.cell_size_m = parse_length_m(cell_size, "--cell-size");
  if (!(o.grid.cell_size_m > 0))
    fail(ExitCode::Usage, "classify", "", "--cell-size must be positive, got '" + cell_size + "'");
  o.grid.stage = "classify";
  if (!reduce.empty()) o.landcover_options.reduce = classify::parse_reduce(reduce);
  if (args.vm.count("reduce") && o.landcover.empty())
    fail(ExitCode::Usage, "classify", "", "--reduce applies to --landcover only");
  if (args.vm["table"].defaulted() == false && o.landcover.empty())
    fail(ExitCode::Usage, "classify", "", "--table applies to --landcover only (use --profile for labels)");
  o.features.context = !no_context;
  o.features.window = !no_window;
  o.svm.region_folds = !cv_cells;
  o.svm.balance_classes = !no_balance;
  o.classes_format = common.output_format;
  o.creation_options = common.creation_options;
  o.overwrite = common.overwrite;
  const classify::ClassifyResult r = classify::run_classify(o, make_progress(common));
  log_info("classify", r.summary + " -> " + (o.output == "-" ? std::string("stdout") : o.output));
  return 0;
}

}  // namespace heatcover::cli
