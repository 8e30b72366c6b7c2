#!/usr/bin/env python3
"""Scores `heatcover classify` on the Haiti sample with labels it never trained on.

  region     train on split=train cells, score on split=test cells
  groups     leave one label group out (each rectangle / each run of road points):
             train on all other groups, score on the held-out one

Cells come from labels_cells.csv (the same cells labels.geojson labels). Prints the
accuracy and per-class right/scored, as the class band (band 2) of heat.tif gives it (a cell
flagged `unknown` counts as wrong), then the accuracy of the most probable class (from
--probabilities) on the cells flagged unknown and on the others: the unknown flag means
something when the first is lower. Then the reliability of the held-out cells' most probable
class (10 equal-width confidence bins): mean |confidence - accuracy| over the non-empty bins
and the cell-weighted ECE, then the mean gap over 10 equal-mass bins (tenths of the cells by
confidence), which a bin of one or two cells does not swing. Run with Debian's python3 (python3-gdal):
  /usr/bin/python3 samples/haiti/eval_holdout.py build/pipeline/heatcover [region|groups|all] [--jobs N] [extra classify args]
--jobs N runs N classify processes at once (groups mode; the figures do not depend on it).
"""
import csv
import os
from concurrent.futures import ThreadPoolExecutor
import subprocess
import sys
import tempfile
from osgeo import gdal, ogr

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from reliability import print_reliability  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CLASSES = ["building", "road", "bare", "grass", "tree", "water"]  # fire profile order


def read_groups():
    groups, current = [], None
    for r in csv.reader(open(os.path.join(HERE, "labels_cells.csv"))):
        if not r or r[0].startswith("#"):
            continue
        kind, cls, split, r0, c0, r1, c1, note = r
        if kind == "rect":
            cells = [(a, b) for a in range(int(r0), int(r1) + 1) for b in range(int(c0), int(c1) + 1)]
            current = None
            groups.append({"name": note, "class": cls, "split": split, "cells": cells, "rows": [r]})
        else:
            if current is None or note or current["split"] != split or current["class"] != cls:
                current = {"name": note or "points", "class": cls, "split": split, "cells": [], "rows": []}
                groups.append(current)
            current["cells"].append((int(r0), int(c0)))
            current["rows"].append(r)
    return groups


def classify(exe, label_groups, tmp, extra):
    # The training labels: the features of labels.geojson that belong to the kept groups.
    src = ogr.Open(os.path.join(HERE, "labels.geojson"))
    layer = src.GetLayer(0)
    out_path = os.path.join(tmp, "train.geojson")
    if os.path.exists(out_path):
        os.remove(out_path)
    drv = ogr.GetDriverByName("GeoJSON")
    out = drv.CreateDataSource(out_path)
    ol = out.CreateLayer("labels", layer.GetSpatialRef(), ogr.wkbUnknown)
    defn = layer.GetLayerDefn()
    for i in range(defn.GetFieldCount()):
        ol.CreateField(defn.GetFieldDefn(i))
    fids = set()
    for g in label_groups:
        fids.update(g.get("fids", []))
    for f in layer:
        if f.GetFID() in fids:
            ol.CreateFeature(f)
    out = None
    src = None
    heat = os.path.join(tmp, "heat.tif")
    probs = os.path.join(tmp, "probabilities.tif")
    subprocess.run([exe, "classify", os.path.join(HERE, "rgbn.tif"), "--labels", out_path, "-o", heat,
                    "--probabilities", probs, "--overwrite", "-q"] + extra, check=True)
    ds = gdal.Open(heat)  # keep the dataset alive while its band is read
    band = ds.GetRasterBand(2).ReadAsArray()
    novelty = ds.GetRasterBand(4).ReadAsArray() if ds.RasterCount >= 4 else None
    ds = None
    # The most probable class per cell, as a class index of the profile.
    ds = gdal.Open(probs)
    names = [ds.GetRasterBand(b + 1).GetDescription() for b in range(ds.RasterCount)]
    stack = [ds.GetRasterBand(b + 1).ReadAsArray() for b in range(ds.RasterCount)]
    ds = None
    rows, cols = band.shape
    argmax = [[-1] * cols for _ in range(rows)]
    top = [[0.0] * cols for _ in range(rows)]
    for r in range(rows):
        for c in range(cols):
            best = max(range(len(names)), key=lambda b: stack[b][r, c])
            argmax[r][c] = CLASSES.index(names[best]) if names[best] in CLASSES else -1
            top[r][c] = float(stack[best][r, c])
    return band, argmax, novelty, top


def assign_fids(groups):
    # Features of labels.geojson are written in CSV order, one per CSV line.
    fid = 0
    for g in groups:
        g["fids"] = list(range(fid, fid + len(g["rows"])))
        fid += len(g["rows"])


UNKNOWN = len(CLASSES)  # class band index of `unknown`
FLAG = {}  # "unknown"/"known" -> [right by the most probable class, cells]
RELIABILITY = []  # (confidence of the most probable class, right) of every scored cell


def score(result, groups, tally):
    band, argmax, novelty, top = result
    for g in groups:
        k = CLASSES.index(g["class"])
        for (r, c) in g["cells"]:
            p = int(band[r, c])
            if p == 255 or p < 0:
                continue
            t = tally.setdefault(g["class"], [0, 0])
            t[1] += 1
            t[0] += p == k
            RELIABILITY.append((top[r][c], argmax[r][c] == k))
            f = FLAG.setdefault("unknown" if p == UNKNOWN else "known", [0, 0])
            f[1] += 1
            f[0] += argmax[r][c] == k
            if novelty is not None:
                v = float(novelty[r, c])
                b = "novelty < 0.5" if v < 0.5 else "novelty 0.5-0.75" if v < 0.75 else "novelty 0.75-1" if v <= 1 else "novelty > 1"
                f = FLAG.setdefault(b, [0, 0])
                f[1] += 1
                f[0] += argmax[r][c] == k
    return tally


def report_flags():
    for name in ("known", "unknown", "novelty < 0.5", "novelty 0.5-0.75", "novelty 0.75-1", "novelty > 1"):
        v = FLAG.get(name, [0, 0])
        print("  most probable class right on %s cells: %.1f%% (%d/%d)" %
              (name, 100.0 * v[0] / max(v[1], 1), v[0], v[1]))
    FLAG.clear()
    print_reliability(RELIABILITY)
    RELIABILITY.clear()


def report(title, tally):
    right = sum(v[0] for v in tally.values())
    total = sum(v[1] for v in tally.values())
    per = ", ".join("%s %d/%d" % (c, tally[c][0], tally[c][1]) for c in CLASSES if c in tally)
    print("%s: %.1f%% (%d/%d) [%s]" % (title, 100.0 * right / max(total, 1), right, total, per))
    return right / max(total, 1)


def main():
    exe = sys.argv[1]
    mode = sys.argv[2] if len(sys.argv) > 2 else "all"
    extra = sys.argv[3:]
    jobs = 1
    if len(extra) >= 2 and extra[0] == "--jobs":
        jobs = max(1, int(extra[1]))
        extra = extra[2:]
    groups = read_groups()
    assign_fids(groups)
    with tempfile.TemporaryDirectory() as tmp:
        if mode in ("region", "all"):
            band = classify(exe, [g for g in groups if g["split"] == "train"], tmp, extra)
            report("region hold-out (train -> test)", score(band, [g for g in groups if g["split"] == "test"], {}))
            report_flags()
        if mode in ("groups", "all"):
            tally = {}
            held = [i for i, g in enumerate(groups)
                    if any(h["class"] == g["class"] for j, h in enumerate(groups) if j != i)]
            # (a class with a single group cannot be held out)

            def run(i):
                sub = os.path.join(tmp, "g%d" % i)
                os.makedirs(sub, exist_ok=True)
                return classify(exe, [h for j, h in enumerate(groups) if j != i], sub, extra)

            with ThreadPoolExecutor(max_workers=jobs) as pool:
                for i, result in zip(held, pool.map(run, held)):
                    g = groups[i]
                    t = score(result, [g], {})
                    r, n = t[g["class"]] if g["class"] in t else (0, 0)
                    print("  %-45s %-9s %3d/%3d" % (g["name"][:45], g["class"], r, n), flush=True)
                    for k, v in t.items():
                        a = tally.setdefault(k, [0, 0]); a[0] += v[0]; a[1] += v[1]
            report("leave-one-group-out", tally)
            report_flags()


if __name__ == "__main__":
    main()
