#!/usr/bin/env python3
"""Scores `heatcover classify` trained on building footprints in one part of a scene on the
cells of the other part (a spatial hold-out), as docs/damage.md reports it.

The scene is split at a vertical line on a cell boundary: the footprints are clipped to the
training side (so no footprint, and no --open-class cell, reaches the scored side), classify
trains on them with --footprints, and the cells of the other side are scored against the
footprint rule applied to all footprints (share >= 0.1 of the cell: the area-weighted grade;
no building in the footprints' extent: open; in between: not scored).

Prints, for the scored cells: the ranking AUC of heat (band 1) for collapsed against intact
cells and for building (any grade) against open cells (ties count half), and the accuracy of
building / not-building from the class band (band 2).
  /usr/bin/python3 samples/damage/eval_footprints.py HEATCOVER IMAGE FOOTPRINTS.geojson
      [--train west|east] [--map MAP.csv] [--grey] -- [extra classify args, e.g. --before PRE.tif]
"""
import argparse
import os
import subprocess
import sys
import tempfile

from osgeo import gdal, ogr, osr

HERE = os.path.dirname(os.path.abspath(__file__))
GRADE = {"collapsed": 1.0, "damaged": 0.8, "intact": 0.6, "building": 0.6}


def read_map(path):
    rules = []
    if not path:
        return rules
    for line in open(path):
        line = line.split("#")[0].strip()
        if not line or line.startswith("field,"):
            continue
        field, value, cls = [v.strip() for v in line.split(",")]
        rules.append((field, value.lower(), cls))
    return rules


def class_of(feature, rules):
    if not rules:
        return "building"
    for field, value, cls in rules:
        i = feature.GetFieldIndex(field)
        if i < 0 or not feature.IsFieldSetAndNotNull(i):
            continue
        v = feature.GetFieldAsString(i).strip().lower()
        if v and (value == "*" or value == v):
            return None if cls == "-" else cls
    return None


def truth(footprints, rules, gt, cols, rows, cell, min_share=0.1):
    """The footprint rule of classify/Footprints.hpp for every cell: class name or None."""
    ds = ogr.Open(footprints)
    layer = ds.GetLayer()
    geoms = [(f.GetGeometryRef().Clone(), class_of(f, rules)) for f in layer]
    minx = min(g.GetEnvelope()[0] for g, _ in geoms)
    maxx = max(g.GetEnvelope()[1] for g, _ in geoms)
    miny = min(g.GetEnvelope()[2] for g, _ in geoms)
    maxy = max(g.GetEnvelope()[3] for g, _ in geoms)
    out = {}
    for r in range(rows):
        for c in range(cols):
            x0, y1 = gt[0] + c * cell, gt[3] - r * cell
            ring = ogr.Geometry(ogr.wkbLinearRing)
            for x, y in ((x0, y1), (x0 + cell, y1), (x0 + cell, y1 - cell), (x0, y1 - cell), (x0, y1)):
                ring.AddPoint_2D(x, y)
            poly = ogr.Geometry(ogr.wkbPolygon)
            poly.AddGeometry(ring)
            areas, other = {}, 0.0
            for g, cls in geoms:
                a = g.Intersection(poly).GetArea() if g.Intersects(poly) else 0.0
                if a <= 0:
                    continue
                if cls is None:
                    other += a
                else:
                    areas[cls] = areas.get(cls, 0.0) + a
            built = sum(areas.values())
            if built >= min_share * cell * cell - 1e-9:
                mean = sum(a * GRADE.get(k, 0.6) for k, a in areas.items()) / built
                out[(r, c)] = sorted(areas, key=lambda k: (abs(GRADE.get(k, 0.6) - mean), -GRADE.get(k, 0.6)))[0]
            elif built == 0 and other == 0 and minx <= x0 + cell / 2 <= maxx and miny <= y1 - cell / 2 <= maxy:
                out[(r, c)] = "open"
    return out


def clip(footprints, dst, x_split, west):
    src = ogr.Open(footprints)
    layer = src.GetLayer()
    ext = layer.GetExtent()
    x0, x1 = (ext[0] - 1, x_split) if west else (x_split, ext[1] + 1)
    wkt = "POLYGON((%f %f,%f %f,%f %f,%f %f,%f %f))" % (x0, ext[2] - 1, x1, ext[2] - 1, x1, ext[3] + 1, x0, ext[3] + 1, x0, ext[2] - 1)
    half = ogr.CreateGeometryFromWkt(wkt)
    drv = ogr.GetDriverByName("GPKG")
    out = drv.CreateDataSource(dst)
    srs = layer.GetSpatialRef()
    ol = out.CreateLayer("footprints", srs, ogr.wkbMultiPolygon)
    defn = layer.GetLayerDefn()
    for i in range(defn.GetFieldCount()):
        ol.CreateField(defn.GetFieldDefn(i))
    for f in layer:
        g = f.GetGeometryRef().Intersection(half)
        if g is None or g.IsEmpty() or g.GetArea() <= 0:
            continue
        nf = ogr.Feature(ol.GetLayerDefn())
        for i in range(defn.GetFieldCount()):
            nf.SetField(i, f.GetField(i))
        nf.SetGeometry(ogr.ForceToMultiPolygon(g))
        ol.CreateFeature(nf)
    out = None


def clip_path(tmp):
    return os.path.join(tmp, "train.gpkg")


def write_cells(path, image, cells, cell=40.0):
    """The cells of the footprint rule as squares with a `class` field."""
    ds = gdal.Open(image)
    gt = ds.GetGeoTransform()
    srs = osr.SpatialReference(wkt=ds.GetProjection())
    out = ogr.GetDriverByName("GPKG").CreateDataSource(path)
    layer = out.CreateLayer("cells", srs, ogr.wkbPolygon)
    layer.CreateField(ogr.FieldDefn("class", ogr.OFTString))
    for (r, c), cls in cells.items():
        x0, y1 = gt[0] + c * cell, gt[3] - r * cell
        wkt = "POLYGON((%f %f,%f %f,%f %f,%f %f,%f %f))" % (x0, y1, x0 + cell, y1, x0 + cell, y1 - cell, x0, y1 - cell, x0, y1)
        f = ogr.Feature(layer.GetLayerDefn())
        f.SetField("class", cls)
        f.SetGeometry(ogr.CreateGeometryFromWkt(wkt))
        layer.CreateFeature(f)
    out = None


def auc(pos, neg):
    if not pos or not neg:
        return float("nan")
    wins = sum((p > n) + 0.5 * (p == n) for p in pos for n in neg)
    return wins / (len(pos) * len(neg))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("heatcover")
    ap.add_argument("image")
    ap.add_argument("footprints")
    ap.add_argument("--train", default="west", choices=["west", "east"])
    ap.add_argument("--map", default=os.path.join(HERE, "xbd_grades.csv"))
    ap.add_argument("--profile", default="damage")
    ap.add_argument("--cell-labels", action="store_true",
                    help="train on the footprint rule's cells of the training side written as cell squares "
                         "(for a heatcover without --footprints)")
    a, extra = ap.parse_known_args()
    a.extra = [x for x in extra if x != "--"]
    rules = read_map(a.map) if a.map != "none" else []
    tmp = tempfile.mkdtemp(prefix="heatcover-eval-")
    info = gdal.Info(a.image, format="json")
    gt = info["geoTransform"]
    width = info["size"][0]
    cell = 40.0
    cols_all = int(width * gt[1] // cell)
    x_split = gt[0] + (cols_all // 2) * cell
    train = os.path.join(tmp, "train.gpkg")
    clip(a.footprints, train, x_split, a.train == "west")
    heat = os.path.join(tmp, "heat.tif")
    labels = ["--class-map", a.map] if rules else []
    if a.cell_labels:
        train = os.path.join(tmp, "cells.gpkg")
        write_cells(train, a.image, truth(clip_path(tmp), rules, gt, cols_all, int(info["size"][1] * -gt[5] // cell), cell))
        labels = []
    footprints = [] if a.cell_labels else ["--footprints", "--open-class", "open"]
    cmd = [a.heatcover, "classify", a.image, "--labels", train, *labels, "--profile", a.profile,
           *footprints, "--heat-from", "expected", "-o", heat, "-q", *a.extra]
    subprocess.run(cmd, check=True)
    ds = gdal.Open(heat)
    hgt = ds.GetGeoTransform()
    h = ds.GetRasterBand(1).ReadAsArray()
    cls_band = ds.GetRasterBand(2)
    k = ds.GetRasterBand(2).ReadAsArray()
    names = cls_band.GetCategoryNames()
    rows, cols = h.shape
    t = truth(a.footprints, rules, hgt, cols, rows, hgt[1])
    scored = {rc: v for rc, v in t.items()
              if (hgt[0] + rc[1] * cell >= x_split - 1e-6) == (a.train == "west") and h[rc] >= 0}
    collapsed = [h[rc] for rc, v in scored.items() if v == "collapsed"]
    intact = [h[rc] for rc, v in scored.items() if v == "intact"]
    building = [h[rc] for rc, v in scored.items() if v != "open"]
    open_ = [h[rc] for rc, v in scored.items() if v == "open"]
    building_names = {"collapsed", "damaged", "intact", "building"}
    right = sum((names[int(k[rc])] in building_names) == (v != "open") for rc, v in scored.items())
    print("scored cells %d (collapsed %d, intact %d, building %d, open %d)" %
          (len(scored), len(collapsed), len(intact), len(building), len(open_)))
    print("AUC collapsed>intact %.3f  building>open %.3f  building/not-building accuracy %.1f%% (%d/%d)" %
          (auc(collapsed, intact), auc(building, open_), 100.0 * right / max(1, len(scored)), right, len(scored)))


if __name__ == "__main__":
    sys.exit(main())
