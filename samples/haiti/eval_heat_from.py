#!/usr/bin/env python3
"""What `--heat-from argmax|expected` does to a mission: plan on the predicted heat, score the
routes on the labelled truth.

For each --heat-from mode, the heat of the labelled cells is predicted by a model that never
saw them:
  region   train on the split=train labels (one classify run); the split=test cells are scored
  groups   leave one label group out (as eval_holdout.py groups): each group's cells take the
           heat of the model trained on the other groups; the other cells the heat of the
           model trained on all labels
The routes are planned on that heat (`heatcover plan`, the optimiser with a fixed number of
iterations, so the plan is the same on every machine) and scored on the held-out cells they
cover with the reward of their TRUE class (fire profile, r = 10 for heat 1, 10 h - 2 otherwise):
  R_truth   the R of the covered cells on one reference common to both modes: the true reward
            on every labelled cell, the expected true reward sum p(class) x r(heat(class))
            (calibrated probabilities of the same model) on the unlabelled cells
  R_held    the true reward collected on held-out cells alone
(The planned R is not comparable between the modes: an expected heat of 0.97 earns 7.7, the
heat 1.0 of argmax 10.)
Run with Debian's python3 (python3-gdal):
  /usr/bin/python3 samples/haiti/eval_heat_from.py build/pipeline/heatcover [region|groups]
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from osgeo import gdal

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import eval_holdout as eh  # noqa: E402

HEAT = {"building": 1.0, "road": 0.8, "bare": 0.6, "grass": 0.6, "tree": 0.4, "water": 0.2}
LAUNCH = os.path.join(eh.HERE, "launch.geojson")
# (name, plan arguments): the run-command mission, one UAV, a long single flight.
PLANS = [
    ("6 UAVs, 2 sites, 8 km", ["--launch-file", LAUNCH, "--endurance", "8km"]),
    ("6 UAVs, 2 sites, 4 km", ["--launch-file", LAUNCH, "--endurance", "4km"]),
    ("1 UAV, north site, 16 km", ["--launch", "-72.2103798,18.5167075", "--endurance", "16km"]),
]


def reward(h):
    return 10.0 if h >= 1.0 else 10.0 * h - 2.0


def classify_heat(exe, groups, tmp, mode):
    eh.classify(exe, groups, tmp, ["--heat-from", mode])
    ds = gdal.Open(os.path.join(tmp, "heat.tif"))
    heat = ds.GetRasterBand(1).ReadAsArray().astype(np.float64)
    ds = None
    return heat


def expected_reward(tmp):
    # sum over classes of p(class) x r(heat(class)), from --probabilities of the last run.
    ds = gdal.Open(os.path.join(tmp, "probabilities.tif"))
    out = None
    for b in range(ds.RasterCount):
        band = ds.GetRasterBand(b + 1)
        p = band.ReadAsArray().astype(np.float64)
        r = reward(HEAT[band.GetDescription()]) * p
        out = r if out is None else out + r
    ds = None
    return out


def plan_and_score(exe, heat_path, truth, labelled, ref, tmp):
    out = []
    for name, args in PLANS:
        routes = os.path.join(tmp, "routes.geojson")
        subprocess.run([exe, "plan", heat_path, "-o", routes, "--iterations", "300", "--overwrite", "-q"] + args,
                       check=True)
        doc = json.load(open(routes))
        planned = doc.get("total_reward")
        covered = {}
        for f in doc["features"]:
            p = f["properties"]
            if f["geometry"]["type"] == "Point" and p["kind"] in ("launch", "cover"):
                covered[(p["row"], p["col"])] = p["reward"]
        r_planned = sum(covered.values())
        r_truth = sum(reward(labelled[c]) if c in labelled else float(ref[c]) for c in covered)
        r_held = sum(reward(truth[c]) for c in covered if c in truth)
        n_held = sum(1 for c in covered if c in truth)
        out.append((name, planned if planned is not None else r_planned, r_truth, r_held, n_held, len(covered)))
    return out


def main():
    exe = sys.argv[1]
    how = sys.argv[2] if len(sys.argv) > 2 else "region"
    groups = eh.read_groups()
    eh.assign_fids(groups)
    with tempfile.TemporaryDirectory() as tmp:
        for mode in ("argmax", "expected"):
            if how == "region":
                heat = classify_heat(exe, [g for g in groups if g["split"] == "train"], tmp, mode)
                ref = expected_reward(tmp)
                held = [g for g in groups if g["split"] == "test"]
            else:
                heat = classify_heat(exe, groups, tmp, mode)
                ref = expected_reward(tmp)
                held = []
                for i, g in enumerate(groups):
                    others = [h for j, h in enumerate(groups) if j != i]
                    if not any(h["class"] == g["class"] for h in others):
                        continue
                    part = classify_heat(exe, others, tmp, mode)
                    for (r, c) in g["cells"]:
                        heat[r, c] = part[r, c]
                    held.append(g)
            truth = {}
            for g in held:
                for cell in g["cells"]:
                    truth[cell] = HEAT[g["class"]]
            labelled = {cell: HEAT[g["class"]] for g in groups for cell in g["cells"]}
            # Write the composed heat on the grid of the last classify run.
            src = gdal.Open(os.path.join(tmp, "heat.tif"))
            path = os.path.join(tmp, "planheat.tif")
            ds = gdal.GetDriverByName("GTiff").Create(path, src.RasterXSize, src.RasterYSize, 1, gdal.GDT_Float32)
            ds.SetGeoTransform(src.GetGeoTransform())
            ds.SetProjection(src.GetProjection())
            b = ds.GetRasterBand(1)
            nodata = src.GetRasterBand(1).GetNoDataValue()
            if nodata is not None:
                b.SetNoDataValue(nodata)
            b.WriteArray(heat)
            ds = None
            src = None
            err = [abs(heat[c] - h) for c, h in truth.items() if nodata is None or heat[c] != nodata]
            print("--heat-from %s (%s, %d held-out cells, heat MAE %.3f):" % (mode, how, len(truth), float(np.mean(err))))
            for name, planned, r_truth, r_held, n_held, n in plan_and_score(exe, path, truth, labelled, ref, tmp):
                print("  %-26s planned R %8.1f  R_truth %8.1f  R_held %7.1f on %3d held-out of %4d covered cells" %
                      (name, planned, r_truth, r_held, n_held, n), flush=True)


if __name__ == "__main__":
    main()
