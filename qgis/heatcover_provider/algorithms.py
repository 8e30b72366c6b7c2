"""heatcover's subcommands as Processing algorithms. Each one builds the command line from
QGIS parameters, runs heatcover (runner.py) and hands its outputs to QGIS; the outputs carry
heatcover's own QGIS styles (heat.qml beside rasters, layer_styles in GeoPackages), so they
load styled. Lengths and durations are numbers in metres and seconds."""
import os
import re

from osgeo import ogr
from qgis.core import (QgsProcessing, QgsProcessingAlgorithm, QgsProcessingContext, QgsProcessingException,
                       QgsProcessingOutputNumber, QgsProcessingParameterBoolean,
                       QgsProcessingParameterCrs, QgsProcessingParameterEnum,
                       QgsProcessingParameterFile, QgsProcessingParameterFileDestination,
                       QgsProcessingParameterFolderDestination, QgsProcessingParameterMultipleLayers,
                       QgsProcessingParameterNumber,
                       QgsProcessingParameterRasterDestination, QgsProcessingParameterRasterLayer,
                       QgsProcessingParameterVectorDestination, QgsProcessingParameterVectorLayer,
                       QgsProcessingParameterString)

from .runner import export_formats, planner_names, run_heatcover

PROFILES = ["fire", "flood", "earthquake", "damage"]
FIRMWARES = ["ardupilot", "px4"]


def first_layer_name(path):
    """Name of the first layer of a vector file (None when OGR cannot open it)."""
    ds = ogr.Open(path)
    return ds.GetLayer(0).GetName() if ds is not None and ds.GetLayerCount() else None


def layer_path(layer):
    """(path, layer name or None) of a file-based QGIS layer."""
    if layer is None:
        return None, None
    src = layer.source()
    path, _, rest = src.partition("|")
    name = None
    m = re.search(r"layername=([^|]+)", rest)
    if m:
        name = m.group(1)
    return path, name


class HeatcoverAlgorithm(QgsProcessingAlgorithm):
    NAME = ""
    DISPLAY = ""
    HELP = ""

    def name(self):
        return self.NAME

    def displayName(self):  # noqa: N802
        return self.DISPLAY

    def group(self):
        return "heatcover"

    def groupId(self):  # noqa: N802
        return "heatcover"

    def shortHelpString(self):  # noqa: N802
        return self.HELP

    def createInstance(self):  # noqa: N802
        return type(self)()

    def flags(self):
        # heatcover runs in its own process: safe off the main thread, cancelable.
        return super().flags() | QgsProcessingAlgorithm.FlagSupportsBatch

    # helpers ------------------------------------------------------------------------
    def _raster(self, parameters, name, context):
        layer = self.parameterAsRasterLayer(parameters, name, context)
        return layer_path(layer)[0] if layer else None

    def _vector(self, parameters, name, context):
        return layer_path(self.parameterAsVectorLayer(parameters, name, context))

    def _number(self, parameters, name, context):
        if parameters.get(name) is None:
            return None
        return self.parameterAsDouble(parameters, name, context)

    def _load(self, context, path, name, output_name):
        details = QgsProcessingContext.LayerDetails(name, context.project(), output_name)
        context.addLayerToLoadOnCompletion(path, details)


def add_classify_parameters(alg, image_optional):
    alg.addParameter(QgsProcessingParameterRasterLayer("IMAGE", "Image (GeoTIFF or any GDAL raster)",
                                                       optional=image_optional))
    alg.addParameter(QgsProcessingParameterVectorLayer("LABELS", "Labels (points/polygons with a class field)",
                                                       [QgsProcessing.TypeVectorAnyGeometry], optional=True))
    alg.addParameter(QgsProcessingParameterMultipleLayers(
        "MORE_LABELS", "More labels (e.g. filled 'Cells to label next'; the same class field)",
        QgsProcessing.TypeVectorAnyGeometry, optional=True))
    alg.addParameter(QgsProcessingParameterString("CLASS_FIELD", "Class field of the labels", "class"))
    alg.addParameter(QgsProcessingParameterFile("MODEL", "Saved model (.yml) instead of labels", optional=True))
    alg.addParameter(QgsProcessingParameterRasterLayer("LANDCOVER", "Land-cover raster instead of an image",
                                                       optional=True))
    alg.addParameter(QgsProcessingParameterEnum("PROFILE", "Heat profile", PROFILES, defaultValue=0))
    alg.addParameter(QgsProcessingParameterNumber("CELL_SIZE", "Cell size (m)", QgsProcessingParameterNumber.Double,
                                                  40.0, minValue=0.1))


def classify_args(alg, parameters, context):
    args = []
    image = alg._raster(parameters, "IMAGE", context)
    if image:
        args.append(image)
    labels, labels_layer = alg._vector(parameters, "LABELS", context)
    if labels:
        args += ["--labels", labels, "--class-field", alg.parameterAsString(parameters, "CLASS_FIELD", context)]
        more = alg.parameterAsLayerList(parameters, "MORE_LABELS", context) or []
        # --labels-layer names the layer of every labels file; without it heatcover reads the
        # first layer of each.
        if labels_layer and labels_layer != first_layer_name(labels):
            if more:
                raise QgsProcessingException("More labels need the labels to be the first layer of their file "
                                             "(%s is not the first layer of %s)" % (labels_layer, labels))
            args += ["--labels-layer", labels_layer]
        for layer in more:
            path, name = layer_path(layer)
            if name and name != first_layer_name(path):
                raise QgsProcessingException("More labels: %s is not the first layer of %s; save it as a file "
                                             "of its own" % (name, path))
            args += ["--labels", path]
    model = alg.parameterAsFile(parameters, "MODEL", context)
    if model:
        args += ["--model", model]
    landcover = alg._raster(parameters, "LANDCOVER", context)
    if landcover:
        args += ["--landcover", landcover]
    if not landcover:
        args += ["--profile", PROFILES[alg.parameterAsEnum(parameters, "PROFILE", context)]]
    args += ["--cell-size", "%gm" % alg.parameterAsDouble(parameters, "CELL_SIZE", context)]
    return args


def add_plan_parameters(alg):
    alg.addParameter(QgsProcessingParameterNumber("UAVS", "UAVs", QgsProcessingParameterNumber.Integer, 1,
                                                  minValue=1))
    alg.addParameter(QgsProcessingParameterNumber("ENDURANCE_M", "Endurance per UAV (m of flight)",
                                                  QgsProcessingParameterNumber.Double, 8000.0, minValue=1))
    alg.planners = planner_names()
    alg.addParameter(QgsProcessingParameterEnum("ALGORITHM", "Planner", alg.planners, defaultValue=0))
    alg.addParameter(QgsProcessingParameterVectorLayer("LAUNCH_FILE", "Launch sites (points)",
                                                       [QgsProcessing.TypeVectorPoint], optional=True))
    alg.addParameter(QgsProcessingParameterVectorLayer("NO_FLY", "No-fly zones (polygons)",
                                                       [QgsProcessing.TypeVectorPolygon], optional=True))
    alg.addParameter(QgsProcessingParameterNumber("ITERATIONS", "Optimiser iterations (0: use the time limit; "
                                                  "fixed iterations give the same plan on every machine)",
                                                  QgsProcessingParameterNumber.Integer, 0, minValue=0))
    alg.addParameter(QgsProcessingParameterNumber("TIME_LIMIT_S", "Optimiser time limit (s)",
                                                  QgsProcessingParameterNumber.Double, 2.0, minValue=0))
    alg.addParameter(QgsProcessingParameterNumber("SEED", "Seed (random start cells without launch sites)",
                                                  QgsProcessingParameterNumber.Integer, 1))
    alg.addParameter(QgsProcessingParameterBoolean("RETURN", "Return to launch (the way back budgeted; "
                                                   "off: open routes, the paper's model)", True))
    alg.addParameter(QgsProcessingParameterNumber("SPEED_MPS", "Cruise speed (m/s)",
                                                  QgsProcessingParameterNumber.Double, 15.0, minValue=0.1))
    alg.addParameter(QgsProcessingParameterNumber("HOVER_S", "Hover at each covered cell (s)",
                                                  QgsProcessingParameterNumber.Double, 2.0, minValue=0))
    alg.addParameter(QgsProcessingParameterNumber("ALTITUDE_M", "Altitude above launch (m)",
                                                  QgsProcessingParameterNumber.Double, 40.0, minValue=0))
    alg.addParameter(QgsProcessingParameterNumber("POD", "Probability of detection per pass (0: every pass detects, "
                                                  "today's plans; docs/detection.md)",
                                                  QgsProcessingParameterNumber.Double, 0.0, minValue=0, maxValue=1))


def plan_args(alg, parameters, context):
    args = ["--uavs", str(alg.parameterAsInt(parameters, "UAVS", context)),
            "--endurance", "%gm" % alg.parameterAsDouble(parameters, "ENDURANCE_M", context),
            "--algorithm", alg.planners[alg.parameterAsEnum(parameters, "ALGORITHM", context)],
            "--seed", str(alg.parameterAsInt(parameters, "SEED", context)),
            "--speed", "%g" % alg.parameterAsDouble(parameters, "SPEED_MPS", context),
            "--hover", "%gs" % alg.parameterAsDouble(parameters, "HOVER_S", context),
            "--altitude", "%gm" % alg.parameterAsDouble(parameters, "ALTITUDE_M", context)]
    launch, _ = alg._vector(parameters, "LAUNCH_FILE", context)
    if launch:
        args += ["--launch-file", launch]
    no_fly, _ = alg._vector(parameters, "NO_FLY", context)
    if no_fly:
        args += ["--no-fly", no_fly]
    iterations = alg.parameterAsInt(parameters, "ITERATIONS", context)
    if iterations > 0:
        args += ["--iterations", str(iterations)]
    else:
        args += ["--time-limit", "%gs" % alg.parameterAsDouble(parameters, "TIME_LIMIT_S", context)]
    args.append("--return" if alg.parameterAsBool(parameters, "RETURN", context) else "--no-return")
    pod = alg.parameterAsDouble(parameters, "POD", context)
    if pod > 0:
        args += ["--pod", "%g" % pod]
    return args


class TileAlgorithm(HeatcoverAlgorithm):
    NAME, DISPLAY = "tile", "Tile an image into cells"
    HELP = "heatcover tile: the cell grid of an image (square cells in a metric CRS) with per-band statistics."

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterRasterLayer("IMAGE", "Image"))
        self.addParameter(QgsProcessingParameterNumber("CELL_SIZE", "Cell size (m)",
                                                       QgsProcessingParameterNumber.Double, 40.0, minValue=0.1))
        self.addParameter(QgsProcessingParameterCrs("T_SRS", "Grid CRS (projected, metres; empty: automatic)",
                                                    optional=True))
        self.addParameter(QgsProcessingParameterVectorDestination("OUTPUT", "Cell grid",
                                                                  QgsProcessing.TypeVectorPolygon))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        args = ["tile", self._raster(parameters, "IMAGE", context), "-o", out, "--overwrite",
                "--cell-size", "%gm" % self.parameterAsDouble(parameters, "CELL_SIZE", context)]
        crs = self.parameterAsCrs(parameters, "T_SRS", context)
        if crs.isValid():
            args += ["-t_srs", crs.authid() or crs.toWkt()]
        run_heatcover(args, feedback)
        return {"OUTPUT": out}


class ClassifyAlgorithm(HeatcoverAlgorithm):
    NAME, DISPLAY = "classify", "Classify cells into heat"
    HELP = ("heatcover classify: every cell gets a class and a heat (SVM trained on labels, a saved model, or a "
            "land-cover raster). Writes the heat raster (band 1 heat, band 2 class) with its QGIS styles. "
            "'Cells to label next' writes the cells that would most improve the model (unknown or least "
            "confident, spread over the scene; first a second place of a class labelled in one region only), "
            "each with an empty 'class': fill it for the cells you can see and run again with the layer under "
            "More labels.")

    def initAlgorithm(self, config=None):  # noqa: N802
        add_classify_parameters(self, image_optional=True)
        self.addParameter(QgsProcessingParameterRasterDestination("OUTPUT", "Heat raster"))
        self.addParameter(QgsProcessingParameterVectorDestination("CLASSES", "Classified cells",
                                                                  QgsProcessing.TypeVectorPolygon, optional=True,
                                                                  createByDefault=False))
        self.addParameter(QgsProcessingParameterNumber("SUGGEST", "How many cells to label next",
                                                       QgsProcessingParameterNumber.Integer, 30, minValue=1,
                                                       maxValue=100000))
        self.addParameter(QgsProcessingParameterVectorDestination("SUGGEST_OUT", "Cells to label next",
                                                                  QgsProcessing.TypeVectorPolygon, optional=True,
                                                                  createByDefault=False))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        args = ["classify"] + classify_args(self, parameters, context) + ["-o", out, "--overwrite"]
        classes = self.parameterAsOutputLayer(parameters, "CLASSES", context) if parameters.get("CLASSES") else ""
        if classes:
            args += ["--classes-out", classes]
        todo = self.parameterAsOutputLayer(parameters, "SUGGEST_OUT", context) if parameters.get("SUGGEST_OUT") else ""
        if todo:
            args += ["--suggest", str(self.parameterAsInt(parameters, "SUGGEST", context)), "--suggest-out", todo]
        run_heatcover(args, feedback)
        result = {"OUTPUT": out}
        if classes:
            result["CLASSES"] = classes
        if todo:
            result["SUGGEST_OUT"] = todo
        return result


class PlanAlgorithm(HeatcoverAlgorithm):
    NAME, DISPLAY = "plan", "Plan UAV routes"
    HELP = "heatcover plan: routes of an endurance-limited UAV fleet over a heat raster (routes.geojson)."

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterRasterLayer("HEAT", "Heat raster"))
        add_plan_parameters(self)
        self.addParameter(QgsProcessingParameterFileDestination("OUTPUT", "Routes", "GeoJSON (*.geojson)"))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        out = self.parameterAsFileOutput(parameters, "OUTPUT", context)
        args = ["plan", self._raster(parameters, "HEAT", context), "-o", out, "--overwrite"]
        args += plan_args(self, parameters, context)
        run_heatcover(args, feedback)
        self._load(context, out + "|geometrytype=LineString", "routes", "OUTPUT")
        return {"OUTPUT": out}


class ExportAlgorithm(HeatcoverAlgorithm):
    NAME, DISPLAY = "export", "Export routes"
    HELP = ("heatcover export: routes for QGIS and ground stations; the format comes from the extension "
            "of the output (the formats of `heatcover export --formats`; a GeoPackage's styled layers are "
            "loaded).")

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFile("ROUTES", "Routes (routes.geojson)", extension="geojson"))
        self.addParameter(QgsProcessingParameterRasterLayer("HEAT", "Heat raster (adds the cells)", optional=True))
        self.addParameter(QgsProcessingParameterNumber("UAV", "Only this UAV (0: all)",
                                                       QgsProcessingParameterNumber.Integer, 0, minValue=0))
        self.addParameter(QgsProcessingParameterEnum("FIRMWARE", "Firmware of .plan files", FIRMWARES,
                                                     defaultValue=0))
        self.formats = export_formats()
        self.addParameter(QgsProcessingParameterFileDestination("OUTPUT", "Output", export_filter(self.formats)))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        out = self.parameterAsFileOutput(parameters, "OUTPUT", context)
        args = ["export", self.parameterAsFile(parameters, "ROUTES", context), "-o", out, "--overwrite",
                "--firmware", FIRMWARES[self.parameterAsEnum(parameters, "FIRMWARE", context)]]
        heat = self._raster(parameters, "HEAT", context)
        if heat:
            args += ["--heat", heat]
        uav = self.parameterAsInt(parameters, "UAV", context)
        if uav > 0:
            args += ["--uav", str(uav)]
        run_heatcover(args, feedback)
        if out.lower().endswith(".gpkg"):
            for name in ("cells", "no_fly", "routes", "waypoints"):
                if name == "cells" and not heat:
                    continue
                self._load(context, out + "|layername=" + name, name, "OUTPUT")
        return {"OUTPUT": out}


class RunAlgorithm(HeatcoverAlgorithm):
    NAME, DISPLAY = "run", "Run a whole mission (tile, classify, plan, export)"
    HELP = ("heatcover run: tile, classify, plan and export into one folder (heat.tif with heat.qml, "
            "classes.gpkg, routes, ground-station files, quicklook.png, mission.gpkg); the styled layers "
            "are loaded.")

    def initAlgorithm(self, config=None):  # noqa: N802
        add_classify_parameters(self, image_optional=True)
        add_plan_parameters(self)
        self.addParameter(QgsProcessingParameterFolderDestination("OUTPUT", "Output folder"))
        self.addOutput(QgsProcessingOutputNumber("MISSION_ID", "Mission id in mission.gpkg"))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        out = self.parameterAsString(parameters, "OUTPUT", context)
        if out == QgsProcessing.TEMPORARY_OUTPUT or not out:
            out = self.parameterAsFileOutput(parameters, "OUTPUT", context)
        args = ["run"] + classify_args(self, parameters, context) + plan_args(self, parameters, context)
        args += ["-o", out, "--overwrite"]
        run_heatcover(args, feedback)
        mission = mission_id(os.path.join(out, "mission.gpkg"))
        heat = os.path.join(out, "heat.tif")
        self._load(context, heat, "heat", "OUTPUT")
        self._load(context, os.path.join(out, "classes.gpkg") + "|layername=classes", "classes", "OUTPUT")
        record = os.path.join(out, "mission.gpkg")
        for suffix in ("cells", "routes", "waypoints"):
            self._load(context, "%s|layername=mission_%d_%s" % (record, mission, suffix), suffix, "OUTPUT")
        return {"OUTPUT": out, "MISSION_ID": mission}


def export_filter(formats):
    """The file filter of the export destination, one entry per format of `heatcover export
    --formats` in its order, the GeoPackage first (the default output: its styled layers are
    loaded into the project)."""
    ordered = sorted(formats, key=lambda f: f[0] != "gpkg")
    return ";;".join("%s (%s)" % (label, " ".join("*" + e for e in extensions))
                     for _, extensions, label in ordered)


def mission_id(record):
    """The newest mission of a record."""
    import sqlite3
    con = sqlite3.connect("file:%s?mode=ro" % record, uri=True)
    try:
        return int(con.execute("SELECT MAX(id) FROM mission").fetchone()[0])
    finally:
        con.close()


class PosteriorAlgorithm(HeatcoverAlgorithm):
    NAME, DISPLAY = "posterior", "Heat after the recorded missions (posterior)"
    HELP = ("heatcover missions RECORD --posterior: the heat after every recorded mission found no one, "
            "h x (1 - PODcum) per cell over the record's passes (normalised for one lost person, --subject one); "
            "same grid, bands and styles as the heat raster, ready for the next plan (docs/detection.md).")

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFile("RECORD", "Mission record (.gpkg / .sqlite)"))
        self.addParameter(QgsProcessingParameterRasterLayer("HEAT", "Prior heat raster (default: the last mission's)",
                                                            optional=True))
        self.addParameter(QgsProcessingParameterRasterDestination("OUTPUT", "Posterior heat"))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        args = ["missions", self.parameterAsFile(parameters, "RECORD", context), "--posterior", "-o", out, "--overwrite"]
        heat = self._raster(parameters, "HEAT", context)
        if heat:
            args += ["--heat", heat]
        run_heatcover(args, feedback, progress=False)
        self._load(context, out, "posterior", "OUTPUT")
        return {"OUTPUT": out}


ALGORITHMS = [TileAlgorithm, ClassifyAlgorithm, PlanAlgorithm, ExportAlgorithm, RunAlgorithm, PosteriorAlgorithm]
