#!/usr/bin/python3
"""heatcover's outputs in real QGIS, headless (ctest label `qgis`).

One run on the bundled Haiti sample (fixed --iterations, short endurance), made through
processing.run("heatcover:run") and compared with the CLI's routes for the same options, then:
- heat.tif loads with heat.qml: a pseudocolour renderer on band 1 with the quick look's ramp;
  heat.class.qml gives a paletted renderer on band 2 with the class names;
- every layer of every GeoPackage (cells, classes, mission record, export -o x.gpkg, classify
  --suggest-out) is valid
  and comes up with its default style from layer_styles (renderer type and symbol checked);
- no GDAL or QGIS warning while opening any output (QGIS's message log, GDAL's error handler,
  and gdalinfo/ogrinfo stderr);
- the Processing provider (qgis/heatcover_provider): heatcover:plan and heatcover:export through
  processing.run() give the CLI's routes, heatcover:tile the run's grid; errors and Cancel; its
  planner and export-format choices are the binary's (`plan --algorithms`, `export --formats`);
- scripts/qgis-project writes mission.qgz; it opens with every layer valid, in the grid CRS,
  with relative paths, and its print layout renders to PNG.

Usage: qgis_test.py HEATCOVER_BIN SOURCE_DIR WORK_DIR [SCREENSHOT_PNG]
Fails (never skips) when QGIS is missing: scripts/install-deps installs it.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import time
import zipfile

HEATCOVER, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
SCREENSHOT = sys.argv[4] if len(sys.argv) > 4 else ""
os.environ["QT_QPA_PLATFORM"] = "offscreen"
os.environ.setdefault("XDG_RUNTIME_DIR", "/tmp/runtime-%d" % os.getuid())
os.makedirs(os.environ["XDG_RUNTIME_DIR"], mode=0o700, exist_ok=True)

FAILURES = []
T0 = time.time()


def check(cond, what):
    if cond:
        print("ok   " + what)
    else:
        print("FAIL " + what)
        FAILURES.append(what)
    return cond


def run(cmd, **kw):
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    if p.returncode != 0:
        print(p.stderr)
        raise SystemExit("command failed (%d): %s" % (p.returncode, " ".join(map(str, cmd))))
    return p


try:
    from osgeo import gdal, ogr
    from qgis.PyQt.QtGui import QColor
    from qgis.core import (QgsExpressionContext, QgsExpressionContextUtils, QgsSymbolLayer)
    from qgis.core import (QgsApplication, QgsLayoutExporter,
                           QgsProject, QgsRasterLayer, QgsVectorLayer, Qgis)
except ImportError as e:  # a failure, not a skip: install-deps installs QGIS
    raise SystemExit("QGIS Python bindings missing (%s): run scripts/install-deps" % e)

gdal.UseExceptions()
HAITI = os.path.join(SOURCE, "samples", "haiti")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
OUT = os.path.join(WORK, "run")

# A small no-fly zone in the sample's top-left corner, away from the launch sites.
info = gdal.Info(os.path.join(HAITI, "rgbn.tif"), format="json")
(x0, y0), (x1, y1) = info["wgs84Extent"]["coordinates"][0][0], info["wgs84Extent"]["coordinates"][0][2]
lo, la = min(x0, x1), max(y0, y1)
w, h = abs(x1 - x0), abs(y1 - y0)
ring = [[lo + w * 0.05, la - h * 0.05], [lo + w * 0.15, la - h * 0.05], [lo + w * 0.15, la - h * 0.2],
        [lo + w * 0.05, la - h * 0.2], [lo + w * 0.05, la - h * 0.05]]
NOFLY = os.path.join(WORK, "nofly.geojson")
with open(NOFLY, "w") as f:
    json.dump({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [ring]}}]}, f)

# ---- QGIS ---------------------------------------------------------------------------------
QgsApplication.setPrefixPath("/usr", True)
app = QgsApplication([], False)
app.initQgis()
messages = []


def on_message(message, tag, level):
    if level >= Qgis.Warning:
        messages.append("%s: %s" % (tag, message))


QgsApplication.messageLog().messageReceived.connect(on_message)

# ---- Processing provider ------------------------------------------------------------------
sys.path.insert(0, "/usr/share/qgis/python/plugins")
sys.path.insert(0, os.path.join(SOURCE, "qgis"))
import processing  # noqa: E402
from processing.core.Processing import Processing  # noqa: E402
from qgis.core import QgsProcessingFeedback  # noqa: E402

Processing.initialize()
os.environ["HEATCOVER_BIN"] = HEATCOVER
from heatcover_provider.provider import HeatcoverProvider  # noqa: E402
from heatcover_provider.runner import progress_percent  # noqa: E402

provider = HeatcoverProvider()
check(QgsApplication.processingRegistry().addProvider(provider), "heatcover provider registers")
check(sorted(a.name() for a in provider.algorithms()) == ["classify", "export", "plan", "posterior", "run", "tile"],
      "provider has tile, classify, plan, export, run, posterior")
listed = subprocess.run([HEATCOVER, "plan", "--algorithms"], capture_output=True, text=True, check=True).stdout
listed = [line.split("\t")[0] for line in listed.splitlines()]
offered = [a for a in provider.algorithms() if a.name() == "plan"][0].parameterDefinition("ALGORITHM").options()
check(len(listed) >= 5 and listed[0] == "best" and offered == listed,
      "the plan algorithm offers the planners of `heatcover plan --algorithms` (%s / %s)" % (offered, listed))
# The export destination offers the formats of `heatcover export --formats` (each line: name,
# its extensions, one file or per UAV, summary), in the binary's order with the GeoPackage
# first (the default output, whose styled layers are loaded).
formats = subprocess.run([HEATCOVER, "export", "--formats"], capture_output=True, text=True, check=True).stdout
formats = [line.split() for line in formats.splitlines() if line.strip()]
formats = [(w[0], [x for x in w[1:] if x.startswith(".")]) for w in formats]
formats = [f for f in formats if f[0] == "gpkg"] + [f for f in formats if f[0] != "gpkg"]
export_alg = [a for a in provider.algorithms() if a.name() == "export"][0]
export_filter = export_alg.parameterDefinition("OUTPUT").fileFilter()
offered_exts = [re.findall(r"\*(\.[A-Za-z0-9]+)", entry) for entry in export_filter.split(";;")]
check(len(formats) >= 6 and offered_exts == [exts for _, exts in formats]
      and export_alg.parameterDefinition("OUTPUT").defaultFileExtension() == "gpkg",
      "the export algorithm offers the formats of `heatcover export --formats`, GeoPackage first (%s / %s)"
      % (offered_exts, formats))
check(progress_percent("0...10...20.") == 22.5 and progress_percent("0...10...20...30...40...50...60...70...80"
                                                                        "...90...100 - done.") == 100.0,
      "progress parser reads heatcover's 0...10...20")


class Feedback(QgsProcessingFeedback):
    def __init__(self):
        super().__init__()
        self.progress_values, self.info = [], []
        self.progressChanged.connect(self.progress_values.append)

    def pushConsoleInfo(self, info):  # noqa: N802
        self.info.append(info)


def route_lines(path):
    with open(path) as f:
        doc = json.load(f)
    return [(f["properties"]["uav"], f["geometry"]["coordinates"]) for f in doc["features"]
            if f["geometry"]["type"] == "LineString"], doc["total_reward"]


PLAN_OPTS = ["--launch-file", os.path.join(HAITI, "launch.geojson"), "--endurance", "2km", "--iterations", "20",
             "--no-fly", NOFLY]
# The one run (the only SVM training of this program), through processing.run("heatcover:run").
fb = Feedback()
res = processing.run("heatcover:run", {
    "IMAGE": os.path.join(HAITI, "rgbn.tif"), "LABELS": os.path.join(HAITI, "labels.geojson"),
    "LAUNCH_FILE": os.path.join(HAITI, "launch.geojson"), "NO_FLY": NOFLY, "UAVS": 6, "ENDURANCE_M": 2000,
    "ITERATIONS": 20, "OUTPUT": OUT}, feedback=fb)
check(res["OUTPUT"] == OUT and res["MISSION_ID"] == 1, "heatcover:run returns its folder and mission id (%s)" % res)
check(fb.progress_values and max(fb.progress_values) == 100, "run progress reached the feedback")
# heatcover:posterior on the run's record: the heat after that mission found no one (POD 1:
# every covered cell 0), a raster on the heat raster's grid.
post = processing.run("heatcover:posterior", {"RECORD": os.path.join(OUT, "mission.gpkg"),
                                              "HEAT": os.path.join(OUT, "heat.tif"),
                                              "OUTPUT": os.path.join(WORK, "posterior.tif")})
post_layer = QgsRasterLayer(post["OUTPUT"], "posterior")
heat_layer = QgsRasterLayer(os.path.join(OUT, "heat.tif"), "heat")
check(post_layer.isValid() and post_layer.width() == heat_layer.width() and post_layer.height() == heat_layer.height()
      and post_layer.extent() == heat_layer.extent(),
      "heatcover:posterior writes a raster on the heat raster's grid (%s)" % post["OUTPUT"])
# The CLI with the same options on that heat raster plans the same routes (run and
# plan agree exactly: RunCommand.ShellPipeGivesTheSameRoutesAsRun).
run([HEATCOVER, "plan", os.path.join(OUT, "heat.tif"), "-o", os.path.join(WORK, "routes-cli.geojson"), "-q",
     "--uavs", "6"] + PLAN_OPTS)
run([HEATCOVER, "export", os.path.join(OUT, "routes.geojson"), "-o", os.path.join(WORK, "x.gpkg"),
     "--heat", os.path.join(OUT, "heat.tif"), "-q"])
# The cells to label next, through processing.run("heatcover:classify") (it trains a second
# time here, on the same labels).
TODO = os.path.join(WORK, "todo.gpkg")
res = processing.run("heatcover:classify", {
    "IMAGE": os.path.join(HAITI, "rgbn.tif"), "LABELS": os.path.join(HAITI, "labels.geojson"),
    "OUTPUT": os.path.join(WORK, "heat-suggest.tif"), "SUGGEST": 10, "SUGGEST_OUT": TODO}, feedback=Feedback())
check(res.get("SUGGEST_OUT") == TODO and os.path.exists(TODO),
      "heatcover:classify writes the cells to label next (%s)" % res)
# The loop inside QGIS: three cells filled, then classify again with them as more labels.
FILLED = os.path.join(WORK, "todo-filled.gpkg")
shutil.copy(TODO, FILLED)
d = ogr.Open(FILLED, 1)
d.ExecuteSQL("UPDATE suggestions SET class = 'tree' WHERE priority <= 3", dialect="SQLite")
d = None
fb = Feedback()
processing.run("heatcover:classify", {
    "IMAGE": os.path.join(HAITI, "rgbn.tif"), "LABELS": os.path.join(HAITI, "labels.geojson"),
    "MORE_LABELS": [FILLED + "|layername=suggestions"], "OUTPUT": os.path.join(WORK, "heat-more.tif")}, feedback=fb)
check(any("597 labelled in 6 classes" in line for line in fb.info),
      "heatcover:classify with more labels trains on the 594 labels and the 3 filled cells (%s)"
      % [line for line in fb.info if "labelled" in line])
try:
    processing.run("heatcover:classify", {
        "IMAGE": os.path.join(HAITI, "rgbn.tif"), "LABELS": os.path.join(HAITI, "labels.geojson"),
        "MORE_LABELS": [os.path.join(WORK, "x.gpkg") + "|layername=waypoints"],
        "OUTPUT": os.path.join(WORK, "heat-bad.tif")}, feedback=Feedback())
    refused = ""
except Exception as e:  # QgsProcessingException through processing.run
    refused = str(e)
check("waypoints is not the first layer of" in refused and not os.path.exists(os.path.join(WORK, "heat-bad.tif")),
      "more labels that heatcover would not read (not a file's first layer) are refused (%s)" % refused)
print("heatcover run (processing) + plan + export + classify --suggest: %.1f s" % (time.time() - T0))
check(route_lines(os.path.join(OUT, "routes.geojson")) == route_lines(os.path.join(WORK, "routes-cli.geojson")),
      "heatcover:run writes the CLI's routes for the same options")
messages.clear()  # Processing's own notes on GRASS/SAGA/OTB; the outputs are checked from here

check(os.path.exists(os.path.join(OUT, "mission.gpkg")) and not os.path.exists(os.path.join(OUT, "mission.sqlite")),
      "run writes mission.gpkg (not mission.sqlite)")
for name in ("heat.qml", "heat.class.qml"):
    check(os.path.exists(os.path.join(OUT, name)), "run writes " + name)

# ---- GDAL/OGR clients: nothing on stderr when opening any output ------------------------
for name in sorted(os.listdir(OUT)):
    path = os.path.join(OUT, name)
    if name.endswith((".gpkg", ".geojson", ".kml")):
        p = subprocess.run(["ogrinfo", "-ro", "-so", "-al", path], capture_output=True, text=True)
    elif name.endswith(".tif"):
        p = subprocess.run(["gdalinfo", path], capture_output=True, text=True)
    else:
        continue
    check(p.returncode == 0 and p.stderr.strip() == "", "no GDAL warning opening %s (%s)" % (name, p.stderr.strip()))


# heat.tif with heat.qml (QGIS loads <name>.qml by itself)
heat = QgsRasterLayer(os.path.join(OUT, "heat.tif"), "heat")
check(heat.isValid(), "heat.tif is a valid raster layer")
r = heat.renderer()
check(r.type() == "singlebandpseudocolor", "heat.tif renderer is singlebandpseudocolor (got %s)" % r.type())
if r.type() == "singlebandpseudocolor":
    check(r.band() == 1, "pseudocolour on band 1")
    items = r.shader().rasterShaderFunction().colorRampItemList()
    got = [(round(i.value, 3), i.color.name(), i.label) for i in items]
    want = [(0.0, "#ffffcc", "0.0  none"), (0.25, "#fed976", "0.25"), (0.5, "#fd8d3c", "0.5"),
            (0.75, "#e31a1c", "0.75"), (1.0, "#800026", "1.0  highest")]
    check(got == want, "heat ramp is the quick look's YlOrRd with its legend labels (got %s)" % got)
    check(r.classificationMin() == 0 and r.classificationMax() == 1, "heat ramp spans 0..1")
    check(not r.nodataColor().isValid() or r.nodataColor().alpha() == 0, "no-data is transparent")
ds = gdal.Open(os.path.join(OUT, "heat.tif"))
md = ds.GetRasterBand(2).GetMetadata()
class_names = [md["CLASS_%d" % i] for i in range(int(md.get("CLASS_COUNT", 0)))]
check(ds.GetRasterBand(1).GetDescription() == "heat", "band 1 is described as heat")
ds = None
classes = QgsRasterLayer(os.path.join(OUT, "heat.tif"), "classes")
msg, ok = classes.loadNamedStyle(os.path.join(OUT, "heat.class.qml"))
cr = classes.renderer()
check(ok and cr.type() == "paletted" and cr.band() == 2, "heat.class.qml: paletted renderer on band 2 (%s)" % msg)
if cr.type() == "paletted":
    labels = [c.label for c in cr.classes()]
    check(labels == class_names and len(labels) > 0, "class band palette labels are the class names %s" % labels)

# every GeoPackage layer with its default style
def gpkg_layers(path):
    d = ogr.Open(path)
    names = []
    for i in range(d.GetLayerCount()):
        lyr = d.GetLayerByIndex(i)
        if lyr.GetGeomType() != ogr.wkbNone:
            names.append(lyr.GetName())
    return names


EXPECTED = {  # layer -> (renderer type, attribute or symbol-layer check)
    ("cells.gpkg", "cells"): ("singleSymbol", "grid"),
    ("classes.gpkg", "classes"): ("graduatedSymbol", "heat"),
    ("x.gpkg", "routes"): ("categorizedSymbol", "uav"),
    ("x.gpkg", "waypoints"): ("categorizedSymbol", "kind"),
    ("x.gpkg", "cells"): ("graduatedSymbol", "heat"),
    ("x.gpkg", "no_fly"): ("singleSymbol", "hatch"),
    ("mission.gpkg", "uav"): ("singleSymbol", "route"),
    ("mission.gpkg", "waypoint"): ("categorizedSymbol", "kind"),
    ("mission.gpkg", "cell"): ("graduatedSymbol", "heat"),
    ("mission.gpkg", "mission_1_routes"): ("categorizedSymbol", "uav"),
    ("mission.gpkg", "mission_1_waypoints"): ("categorizedSymbol", "kind"),
    ("mission.gpkg", "mission_1_cells"): ("graduatedSymbol", "heat"),
    ("todo.gpkg", "suggestions"): ("singleSymbol", "suggestions"),
}
seen = set()
for path in [os.path.join(OUT, n) for n in ("cells.gpkg", "classes.gpkg", "mission.gpkg")] + \
        [os.path.join(WORK, "x.gpkg"), TODO]:
    base = os.path.basename(path)
    for name in gpkg_layers(path):
        layer = QgsVectorLayer("%s|layername=%s" % (path, name), name, "ogr")
        check(layer.isValid(), "%s %s is a valid layer" % (base, name))
        want = EXPECTED.get((base, name))
        if not check(want is not None, "%s %s has an expected style" % (base, name)):
            continue
        seen.add((base, name))
        rend = layer.renderer()
        check(rend.type() == want[0], "%s %s default style: %s (got %s)" % (base, name, want[0], rend.type()))
        kind = want[1]
        if rend.type() in ("categorizedSymbol", "graduatedSymbol"):
            check(rend.classAttribute() == kind, "%s %s classified by %s" % (base, name, kind))
        if rend.type() == "categorizedSymbol" and kind == "uav":
            cats = rend.categories()
            check(len(cats) == 6 and [c.symbol().symbolLayer(2).color().name() for c in cats[:2]] ==
                  ["#1f77b4", "#2ca02c"], "%s %s: one category per UAV in the quick-look colours" % (base, name))
            classes_ = [sl.layerType() for sl in cats[0].symbol().symbolLayers()]
            check("MarkerLine" in classes_, "%s %s: direction arrows (%s)" % (base, name, classes_))
        if rend.type() == "categorizedSymbol" and kind == "kind":
            cat_list = rend.categories()
            cats = {c.value(): c.symbol().symbolLayer(0).shape() for c in cat_list}
            from qgis.core import QgsSimpleMarkerSymbolLayerBase as M
            check(cats.get("launch") == M.Triangle, "%s %s: launch waypoints are triangles" % (base, name))
            # Launch triangles in the UAV's colour: the data-defined colour evaluates per feature.
            launch_sym = [c for c in cat_list if c.value() == "launch"][0].symbol()
            prop = launch_sym.symbolLayer(0).dataDefinedProperties().property(QgsSymbolLayer.PropertyFillColor)
            ctx = QgsExpressionContext(QgsExpressionContextUtils.globalProjectLayerScopes(layer))
            got = {}
            for feat in layer.getFeatures("\"kind\" = 'launch'"):
                ctx.setFeature(feat)
                got[feat["uav"]] = prop.valueAsColor(ctx, QColor())[0].name()
            check(got.get(1) == "#1f77b4" and got.get(4) == "#17becf",
                  "%s %s: launch triangles in the UAV colours (%s)" % (base, name, got))
        if rend.type() == "graduatedSymbol":
            ranges = rend.ranges()  # heat_colour(0.95) of export/Palette.hpp
            check(len(ranges) == 10 and ranges[-1].symbol().color().name() == "#940524",
                  "%s %s: ten heat ranges on the quick-look ramp (last %s)"
                  % (base, name, ranges[-1].symbol().color().name() if ranges else None))
        if kind == "hatch":
            sym = rend.symbol()
            check([sl.layerType() for sl in sym.symbolLayers()] == ["SimpleFill", "LinePatternFill"],
                  "%s %s: no-fly zones hatched" % (base, name))
        if kind == "route":
            sym = rend.symbol()
            check("MarkerLine" in [sl.layerType() for sl in sym.symbolLayers()],
                  "%s %s: routes with direction arrows" % (base, name))
            prop = sym.symbolLayer(2).dataDefinedProperties().property(QgsSymbolLayer.PropertyStrokeColor)
            ctx = QgsExpressionContext(QgsExpressionContextUtils.globalProjectLayerScopes(layer))
            got = {}
            for feat in layer.getFeatures():
                ctx.setFeature(feat)
                got[feat["uav"]] = prop.valueAsColor(ctx, QColor())[0].name()
            check(got.get(2) == "#2ca02c" and got.get(6) == "#00008c",
                  "%s %s: the shared routes table colours each UAV (%s)" % (base, name, got))
        if kind == "grid":
            sym = rend.symbol()
            check(sym.symbolLayer(0).color().alpha() == 0, "%s %s: grid outlines only" % (base, name))
        if kind == "suggestions":
            sl = rend.symbol().symbolLayer(0)
            check(sl.color().alpha() == 0 and sl.strokeColor().name() == "#ffd700" and sl.strokeWidth() == 0.8,
                  "%s %s: thick yellow outlines, no fill (%s %s)" % (base, name, sl.strokeColor().name(),
                                                                     sl.strokeWidth()))
            check(layer.featureCount() == 10 and "reason" in layer.fields().names(),
                  "%s %s: the 10 cells, with their reason" % (base, name))
check(seen == set(EXPECTED), "every expected GeoPackage layer was found (missing %s)" % (set(EXPECTED) - seen))
check(not messages, "no warning in QGIS's message log opening the outputs (%s)" % messages[:5])
print("QGIS loading: %.1f s" % (time.time() - T0))

# ---- Processing provider ------------------------------------------------------------------
fb = Feedback()
routes_qgis = os.path.join(WORK, "routes-qgis.geojson")
res = processing.run("heatcover:plan", {
    "HEAT": os.path.join(OUT, "heat.tif"), "UAVS": 6, "ENDURANCE_M": 2000, "ALGORITHM": 0,
    "LAUNCH_FILE": os.path.join(HAITI, "launch.geojson"), "NO_FLY": NOFLY, "ITERATIONS": 20,
    "OUTPUT": routes_qgis}, feedback=fb)
check(res["OUTPUT"] == routes_qgis, "heatcover:plan returns its output")


check(route_lines(routes_qgis) == route_lines(os.path.join(OUT, "routes.geojson")),
      "heatcover:plan through processing.run gives the CLI run's routes")
check(fb.progress_values and max(fb.progress_values) == 100, "plan progress reached the feedback (%s)"
      % fb.progress_values[-3:])
check(any(i.startswith("plan:") for i in fb.info), "heatcover's log lines shown in the Processing log")

gpkg_qgis = os.path.join(WORK, "x-qgis.gpkg")
processing.run("heatcover:export", {"ROUTES": routes_qgis, "HEAT": os.path.join(OUT, "heat.tif"),
                                    "OUTPUT": gpkg_qgis}, feedback=Feedback())
lyr = QgsVectorLayer(gpkg_qgis + "|layername=routes", "r", "ogr")
check(lyr.isValid() and lyr.featureCount() == 6 and lyr.renderer().type() == "categorizedSymbol",
      "heatcover:export writes a styled GeoPackage")

cells_qgis = os.path.join(WORK, "cells-qgis.gpkg")
processing.run("heatcover:tile", {"IMAGE": os.path.join(HAITI, "rgbn.tif"), "CELL_SIZE": 40, "OUTPUT": cells_qgis},
               feedback=Feedback())
a = QgsVectorLayer(cells_qgis + "|layername=cells", "a", "ogr")
b = QgsVectorLayer(os.path.join(OUT, "cells.gpkg") + "|layername=cells", "b", "ogr")
check(a.isValid() and a.featureCount() == b.featureCount() > 0, "heatcover:tile gives run's cell grid")

try:
    processing.run("heatcover:plan", {"HEAT": os.path.join(OUT, "heat.tif"), "ENDURANCE_M": 2000,
                                      "LAUNCH_FILE": NOFLY, "OUTPUT": os.path.join(WORK, "bad.geojson")},
                   feedback=Feedback())
    check(False, "a heatcover error fails the algorithm")
except Exception as e:  # QgsProcessingException
    check("ERROR" in str(e), "heatcover's error line is shown verbatim (%s)" % str(e).strip()[:120])
# Cancel sends SIGINT. tile stops, removes its partial output and the algorithm fails with
# "cancelled"; the optimiser (plan --algorithm best) is anytime: it ends its search and writes
# the best plan so far, which the algorithm returns.


class CancelAtFirstProgress(Feedback):
    def __init__(self, at):
        super().__init__()
        self.at = at
        self.progressChanged.connect(lambda p: self.cancel() if p >= self.at else None)


fb = CancelAtFirstProgress(5)
cancelled_out = os.path.join(WORK, "cancelled.gpkg")
try:
    processing.run("heatcover:tile", {"IMAGE": os.path.join(HAITI, "rgbn.tif"), "CELL_SIZE": 5,
                                      "OUTPUT": cancelled_out}, feedback=fb)
    check(False, "a cancelled tile fails")
except Exception as e:
    check("cancelled" in str(e), "Cancel is reported (%s)" % str(e).strip()[:100])
check(not os.path.exists(cancelled_out), "Cancel stops heatcover tile, nothing written")
# plan reports 5% when planning starts and then only from inside the search (the share of
# its time limit), so the first report above 5% is one from the search, on any machine load.
class CancelInSearch(CancelAtFirstProgress):
    def __init__(self):
        super().__init__(7.5)
        self.notes = []

    def pushInfo(self, info):  # noqa: N802
        self.notes.append(info)


fb = CancelInSearch()
anytime_out = os.path.join(WORK, "anytime.geojson")
t_cancel = time.time()
processing.run("heatcover:plan", {"HEAT": os.path.join(OUT, "heat.tif"), "UAVS": 6, "ENDURANCE_M": 2000,
                                  "LAUNCH_FILE": os.path.join(HAITI, "launch.geojson"), "ITERATIONS": 0,
                                  "TIME_LIMIT_S": 60, "OUTPUT": anytime_out}, feedback=fb)
check(fb.isCanceled() and any("ended the search early" in n for n in fb.notes)
      and os.path.exists(anytime_out) and len(route_lines(anytime_out)[0]) == 6,
      "Cancel during the optimiser's search returns the best plan so far (%s)" % fb.notes)
print("anytime plan cancelled after %.1f s of a 60 s limit" % (time.time() - t_cancel))
print("Processing: %.1f s" % (time.time() - T0))

messages.clear()
# ---- mission.qgz --------------------------------------------------------------------------
# Bad input: one line, heatcover's exit codes, nothing written.
bad = os.path.join(WORK, "not-a-run")
os.makedirs(bad)
p = subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "scripts", "qgis-project"), bad],
                   capture_output=True, text=True)
check(p.returncode == 3 and p.stderr.count("\n") == 1 and p.stderr.startswith("ERROR: qgis-project: ")
      and os.listdir(bad) == [], "qgis-project on a folder without a run: one ERROR line, exit 3 (%r)" % p.stderr)
shutil.copy(os.path.join(OUT, "heat.tif"), bad)
with open(os.path.join(bad, "mission.gpkg"), "w") as f:
    f.write("not a record\n")
p = subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "scripts", "qgis-project"), bad],
                   capture_output=True, text=True)
check(p.returncode == 4 and "not a heatcover mission record" in p.stderr and p.stderr.count("\n") == 1
      and not os.path.exists(os.path.join(bad, "mission.qgz")), "qgis-project on a broken record: exit 4 (%r)" % p.stderr)
p = subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "scripts", "qgis-project"), OUT],
                   capture_output=True, text=True)
check(p.returncode == 0, "scripts/qgis-project succeeds (%s)" % p.stderr.strip()[-300:])
qgz = os.path.join(OUT, "mission.qgz")
if check(os.path.exists(qgz), "mission.qgz written"):
    with zipfile.ZipFile(qgz) as z:
        qgs = z.read([n for n in z.namelist() if n.endswith(".qgs")][0]).decode()
    check("/tmp/" not in qgs and WORK not in qgs, "mission.qgz stores relative paths only")
    # Open a copy elsewhere: relative paths make the folder movable.
    moved = os.path.join(WORK, "moved")
    shutil.copytree(OUT, moved)
    project = QgsProject.instance()
    check(project.read(os.path.join(moved, "mission.qgz")), "mission.qgz opens in QGIS")
    layers = list(project.mapLayers().values())
    check(len(layers) >= 7 and all(l.isValid() for l in layers),
          "every project layer is valid (%s)" % [(l.name(), l.isValid()) for l in layers])
    check(project.crs() == QgsRasterLayer(os.path.join(OUT, "heat.tif"), "h").crs(), "project CRS is the grid CRS")
    groups = [g.name() for g in project.layerTreeRoot().children() if g.nodeType() == 0]
    check(groups == ["Mission", "Heat", "Grid"], "layer groups %s" % groups)
    layouts = project.layoutManager().layouts()
    if check(len(layouts) == 1, "one print layout"):
        layout = layouts[0]
        kinds = sorted({type(i).__name__ for i in layout.items()})
        for k in ("QgsLayoutItemMap", "QgsLayoutItemLegend", "QgsLayoutItemScaleBar", "QgsLayoutItemPicture",
                  "QgsLayoutItemLabel"):
            check(k in kinds, "layout has a %s" % k)
        texts = [i.text() for i in layout.items() if type(i).__name__ == "QgsLayoutItemLabel"]
        check(any("held out" in t and "UAV 6:" in t for t in texts),
              "layout summary gives the region hold-out accuracy and every UAV (%s)" % texts)
        png = os.path.join(WORK, "layout.png")
        from qgis.PyQt.QtCore import QSize
        image = QgsLayoutExporter(layout).renderPageToImage(0, QSize(), 100)
        check(not image.isNull() and image.save(png, "PNG") and os.path.getsize(png) > 20000, "layout renders to PNG")
        # The map shows the heat ramp: its darkest red (heat 1) and some route colour.
        colours = {image.pixelColor(x, y).name() for x in range(60, 760, 4) for y in range(80, 780, 4)}
        check("#800026" in colours, "rendered map shows the heat ramp")
        check(any(c in colours for c in ("#1f77b4", "#2ca02c", "#9467bd")), "rendered map shows UAV colours")
        if SCREENSHOT:
            shutil.copy(png, SCREENSHOT)
print("Project: %.1f s" % (time.time() - T0))

project_messages = [m for m in messages if not m.startswith("Processing")]
check(not project_messages, "no warning in QGIS's message log opening mission.qgz (%s)" % project_messages[:5])
print("%d failures, %.1f s" % (len(FAILURES), time.time() - T0))
sys.stdout.flush()
os._exit(1 if FAILURES else 0)  # QGIS with Processing may crash in its exit path; the checks are done
