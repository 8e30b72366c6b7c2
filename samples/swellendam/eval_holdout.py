#!/usr/bin/env python3
"""Scores `heatcover classify` on the Swellendam sample with labels it never trained on.

  region     train on split=train features, score on the cells of split=test features
  groups     leave one label group out (a hand-drawn region, or the OSM roads / buildings of
             one zone): train on all other groups, score on the held-out one

The labels are the three layers of this folder (labels.geojson, osm_roads.geojson,
osm_buildings.geojson), passed to classify as three --labels with --class-map class_map.csv
and --profile fire_fynbos.csv, exactly as an analyst would. The cells a test feature labels
are found as classify finds them (a point inside a cell, a polygon covering at least half of
it, a line crossing it walked in steps of 1/8 cell, through the class map; a cell two classes
claim is dropped),
on the grid of the heat raster classify writes. Prints the accuracy (band 2 of heat.tif; a
cell flagged `unknown` counts as wrong), per class and per region, then the reliability of the
most probable class (from --probabilities) on the scored cells: the mean |confidence -
accuracy| over 10 equal-width bins, the cell-weighted ECE and the mean gap over 10 equal-mass
bins. Run with Debian's python3
(python3-gdal):
  /usr/bin/python3 samples/swellendam/eval_holdout.py build/pipeline/heatcover [region|groups|all] [extra classify args]
JOBS=N runs N of the leave-one-group-out classify runs at a time (default 1).
"""
import csv
import math
import multiprocessing
import os
import subprocess
import sys
import tempfile
import numpy
from osgeo import gdal, ogr, osr

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from reliability import print_reliability  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
IMAGE = os.path.join(HERE, "rgb.tif")
LAYERS = ("labels.geojson", "osm_roads.geojson", "osm_buildings.geojson")
CLASS_MAP = os.path.join(HERE, "class_map.csv")
PROFILE = os.path.join(HERE, "fire_fynbos.csv")
MIN_COVER = 0.5


def profile_classes():
    names = []
    for r in csv.reader(open(PROFILE)):
        if r and not r[0].startswith("#") and r[0] != "class":
            names.append(r[0].strip().lower())
    return names


CLASSES = profile_classes()
UNKNOWN = len(CLASSES)  # class band index of `unknown`


def map_rules():
    rules = []
    for r in csv.reader(open(CLASS_MAP)):
        if not r or r[0].startswith("#") or r[0] == "field":
            continue
        rules.append((r[0].strip(), r[1].strip().lower(), r[2].strip().lower()))
    return rules


RULES = map_rules()


def class_of(feature):
    # The first matching rule of the class map (as classify/ClassMap.hpp does), or None.
    defn = feature.GetDefnRef()
    for field, value, cls in RULES:
        i = defn.GetFieldIndex(field)
        if i < 0 or not feature.IsFieldSetAndNotNull(i):
            continue
        v = feature.GetFieldAsString(i).strip().lower()
        if v and (value == "*" or value == v):
            return None if cls == "-" else cls
    return None


def read_features():
    # Every labelling feature: (layer file, fid, class, split, group name).
    out = []
    for name in LAYERS:
        ds = ogr.Open(os.path.join(HERE, name))
        layer = ds.GetLayer(0)
        for f in layer:
            cls = class_of(f)
            if cls is None:
                continue
            if name == "labels.geojson":
                group = f.GetField("region")
            else:
                group = ("roads " if "roads" in name else "buildings ") + f.GetField("zone")
            out.append({"layer": name, "fid": f.GetFID(), "class": cls, "split": f.GetField("split"),
                        "group": group, "geom": f.GetGeometryRef().Clone()})
        ds = None
    return out


class Grid:
    def __init__(self, heat_path):
        ds = gdal.Open(heat_path)
        gt = ds.GetGeoTransform()
        self.ox, self.oy, self.cell = gt[0], gt[3], gt[1]
        self.cols, self.rows = ds.RasterXSize, ds.RasterYSize
        self.srs = osr.SpatialReference()
        self.srs.ImportFromWkt(ds.GetProjection())
        self.srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
        ds = None

    def cell_at(self, x, y):
        c = math.floor((x - self.ox) / self.cell)
        r = math.floor((self.oy - y) / self.cell)
        return (r, c) if 0 <= r < self.rows and 0 <= c < self.cols else None

    def square(self, r, c):
        x0, y1 = self.ox + c * self.cell, self.oy - r * self.cell
        ring = ogr.Geometry(ogr.wkbLinearRing)
        for x, y in ((x0, y1), (x0 + self.cell, y1), (x0 + self.cell, y1 - self.cell), (x0, y1 - self.cell), (x0, y1)):
            ring.AddPoint_2D(x, y)
        g = ogr.Geometry(ogr.wkbPolygon)
        g.AddGeometry(ring)
        return g


def parts(g):
    t = ogr.GT_Flatten(g.GetGeometryType())
    if t in (ogr.wkbMultiPolygon, ogr.wkbMultiLineString, ogr.wkbMultiPoint, ogr.wkbGeometryCollection):
        for i in range(g.GetGeometryCount()):
            yield from parts(g.GetGeometryRef(i))
    else:
        yield g


def cells_of(geom, grid):
    wgs = osr.SpatialReference()
    wgs.ImportFromEPSG(4326)
    wgs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    g = geom.Clone()
    g.Transform(osr.CoordinateTransformation(wgs, grid.srs))
    cells = set()
    for p in parts(g):
        t = ogr.GT_Flatten(p.GetGeometryType())
        if t == ogr.wkbPoint:
            rc = grid.cell_at(p.GetX(), p.GetY())
            if rc:
                cells.add(rc)
        elif t == ogr.wkbLineString:
            step = grid.cell / 8.0
            pts = p.GetPoints()
            for (x0, y0, *_), (x1, y1, *_) in zip(pts, pts[1:]):
                n = max(1, math.ceil(math.hypot(x1 - x0, y1 - y0) / step))
                for k in range(n + 1):
                    u = k / n
                    rc = grid.cell_at(x0 + u * (x1 - x0), y0 + u * (y1 - y0))
                    if rc:
                        cells.add(rc)
        elif t == ogr.wkbPolygon:
            minx, maxx, miny, maxy = p.GetEnvelope()
            for r in range(max(0, math.floor((grid.oy - maxy) / grid.cell)),
                           min(grid.rows - 1, math.floor((grid.oy - miny) / grid.cell)) + 1):
                for c in range(max(0, math.floor((minx - grid.ox) / grid.cell)),
                               min(grid.cols - 1, math.floor((maxx - grid.ox) / grid.cell)) + 1):
                    inter = p.Intersection(grid.square(r, c))
                    if inter is not None and inter.GetArea() >= MIN_COVER * grid.cell ** 2 - 1e-6:
                        cells.add((r, c))
    return cells


def label_cells(features, grid):
    # cell -> (class, groups) over all features; cells two classes claim are dropped.
    claim = {}
    for f in features:
        for rc in cells_of(f["geom"], grid):
            claim.setdefault(rc, []).append(f)
    out = {}
    for rc, fs in claim.items():
        classes = {f["class"] for f in fs}
        if len(classes) == 1:
            out[rc] = (fs[0]["class"], {f["group"] for f in fs}, {f["split"] for f in fs})
    return out


def classify(exe, features, tmp, extra, tag):
    # Writes the kept features back into copies of their layers and runs classify on them.
    keep = {}
    for f in features:
        keep.setdefault(f["layer"], set()).add(f["fid"])
    args = []
    for name, fids in keep.items():
        src = ogr.Open(os.path.join(HERE, name))
        layer = src.GetLayer(0)
        path = os.path.join(tmp, tag + "_" + name)
        if os.path.exists(path):
            os.remove(path)
        out = ogr.GetDriverByName("GeoJSON").CreateDataSource(path)
        ol = out.CreateLayer(layer.GetName(), layer.GetSpatialRef(), ogr.wkbUnknown)
        defn = layer.GetLayerDefn()
        for i in range(defn.GetFieldCount()):
            ol.CreateField(defn.GetFieldDefn(i))
        for f in layer:
            if f.GetFID() in fids:
                ol.CreateFeature(f)
        out = None
        src = None
        args += ["--labels", path]
    heat = os.path.join(tmp, tag + "_heat.tif")
    probs = os.path.join(tmp, tag + "_probabilities.tif")
    subprocess.run([exe, "classify", IMAGE] + args + ["--class-map", CLASS_MAP, "--profile", PROFILE,
                    "-o", heat, "--probabilities", probs, "--overwrite", "-q"] + extra, check=True)
    ds = gdal.Open(heat)
    band = ds.GetRasterBand(2).ReadAsArray()
    ds = None
    # The most probable class (as a CLASSES index) and its probability, per cell.
    ds = gdal.Open(probs)
    index = [CLASSES.index(ds.GetRasterBand(b + 1).GetDescription()) for b in range(ds.RasterCount)]
    stack = numpy.stack([ds.GetRasterBand(b + 1).ReadAsArray() for b in range(ds.RasterCount)])
    ds = None
    top = numpy.argmax(stack, axis=0)
    return heat, (band, numpy.array(index)[top], numpy.max(stack, axis=0))


def classify_band(run):
    # One held-out group's run (a worker of the pool): the class band, most probable class
    # and its probability.
    return classify(*run)[1]


RELIABILITY = []  # (probability of the most probable class, right) of every scored cell


def score(result, cells, tally, per_group, confusion=None):
    band, argmax, top = result
    for (r, c), (cls, groups, _) in cells.items():
        p = int(band[r, c])
        if p == 255 or p < 0:
            continue
        RELIABILITY.append((float(top[r, c]), int(argmax[r, c]) == CLASSES.index(cls)))
        right = p == CLASSES.index(cls)
        if confusion is not None:
            got = CLASSES[p] if p < len(CLASSES) else "unknown"
            confusion.setdefault(cls, {}).setdefault(got, 0)
            confusion[cls][got] += 1
        for key, t in ((cls, tally),) + tuple((g, per_group) for g in groups):
            v = t.setdefault(key, [0, 0, cls])
            v[0] += right
            v[1] += 1


def report(title, tally):
    right = sum(v[0] for v in tally.values())
    total = sum(v[1] for v in tally.values())
    per = ", ".join("%s %d/%d" % (c, tally[c][0], tally[c][1]) for c in CLASSES if c in tally)
    print("%s: %.1f%% (%d/%d) [%s]" % (title, 100.0 * right / max(total, 1), right, total, per), flush=True)
    return right / max(total, 1)


def report_reliability():
    print_reliability(RELIABILITY)
    RELIABILITY.clear()


def report_confusion(confusion):
    for cls in CLASSES:
        if cls in confusion:
            got = confusion[cls]
            print("  %-9s -> %s" % (cls, ", ".join("%s %d" % (k, got[k]) for k in sorted(got, key=lambda k: -got[k]))))


def report_groups(per_group):
    for g in sorted(per_group, key=lambda k: (CLASSES.index(per_group[k][2]), k)):
        r, n, cls = per_group[g]
        print("  %-28s %-9s %3d/%3d  %5.1f%%" % (g, cls, r, n, 100.0 * r / max(n, 1)))


def main():
    exe = sys.argv[1]
    mode = sys.argv[2] if len(sys.argv) > 2 else "all"
    extra = sys.argv[3:]
    features = read_features()
    with tempfile.TemporaryDirectory() as tmp:
        train = [f for f in features if f["split"] == "train"]
        heat, result = classify(exe, train, tmp, extra, "region")
        grid = Grid(heat)
        cells = label_cells(features, grid)
        if mode in ("region", "all"):
            test = {rc: v for rc, v in cells.items() if v[2] == {"test"}}
            tally, per_group, confusion = {}, {}, {}
            score(result, test, tally, per_group, confusion)
            report("region hold-out (train -> test)", tally)
            report_groups(per_group)
            print("  predicted classes (true -> predicted cells):")
            report_confusion(confusion)
            report_reliability()
        if mode in ("groups", "all"):
            groups = sorted({f["group"] for f in features})
            tally, per_group, confusion = {}, {}, {}
            held_out = []
            for g in groups:
                cls = {f["class"] for f in features if f["group"] == g}
                others = [f for f in features if f["group"] != g]
                if not cls <= {f["class"] for f in others}:
                    continue  # a class labelled in this group only cannot be held out
                held_out.append((g, cls, [{"layer": f["layer"], "fid": f["fid"]} for f in others]))
            jobs = int(os.environ.get("JOBS", "1"))
            runs = [(exe, others, tmp, extra, "group%d" % i) for i, (_, _, others) in enumerate(held_out)]
            with multiprocessing.Pool(jobs) as pool:
                results = pool.imap(classify_band, runs)
                for (g, cls, _), result in zip(held_out, results):
                    held = {rc: v for rc, v in cells.items() if g in v[1]}
                    t = {}
                    score(result, {rc: (v[0], {g}, v[2]) for rc, v in held.items()}, t, per_group, confusion)
                    for k, v in t.items():
                        a = tally.setdefault(k, [0, 0, k])
                        a[0] += v[0]
                        a[1] += v[1]
                    r, n, _ = per_group.get(g, [0, 0, ""])
                    print("  %-28s %-9s %3d/%3d" % (g, "/".join(sorted(cls)), r, n), flush=True)
            report("leave-one-group-out", tally)
            print("  predicted classes (true -> predicted cells):")
            report_confusion(confusion)
            report_reliability()


if __name__ == "__main__":
    main()
