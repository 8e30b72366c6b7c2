#!/usr/bin/env python3
"""Checks that the OSM roads of the Swellendam sample lie on the roads of rgb.tif.

Burns the OSM road lines (osm_roads.geojson, all splits) into the pixel grid of rgb.tif
shifted by dx, dy pixels (-MAX..MAX) and prints, for each shift, the mean brightness
(R+G+B)/3 of the pixels under the lines. Gravel and tar roads are brighter than the fields
and fynbos beside them, so the brightest shift is the offset between OSM and the photograph:
(0, 0) or one pixel from it means the two agree to a pixel (2.3 x 2.8 m). Run with Debian's
python3 (python3-gdal, numpy):
  /usr/bin/python3 samples/swellendam/check_alignment.py
"""
import os
import numpy as np
from osgeo import gdal, ogr

HERE = os.path.dirname(os.path.abspath(__file__))
MAX = 8

ds = gdal.Open(os.path.join(HERE, "rgb.tif"))
gt = ds.GetGeoTransform()
grey = sum(ds.GetRasterBand(b).ReadAsArray().astype(np.float64) for b in (1, 2, 3)) / 3.0
h, w = grey.shape
mask_ds = gdal.GetDriverByName("MEM").Create("", w, h, 1, gdal.GDT_Byte)
mask_ds.SetGeoTransform(gt)
mask_ds.SetProjection(ds.GetProjection())
roads = ogr.Open(os.path.join(HERE, "osm_roads.geojson"))
gdal.RasterizeLayer(mask_ds, [1], roads.GetLayer(0), burn_values=[1])
mask = mask_ds.GetRasterBand(1).ReadAsArray().astype(bool)
print("road pixels: %d of %d; scene mean brightness %.1f" % (mask.sum(), mask.size, grey.mean()))

scores = {}
for dy in range(-MAX, MAX + 1):
    for dx in range(-MAX, MAX + 1):
        # mask shifted by (dx, dy), the border that falls off the image left out
        m = np.zeros_like(mask)
        m[max(0, dy):h + min(0, dy), max(0, dx):w + min(0, dx)] = \
            mask[max(0, -dy):h - max(0, dy), max(0, -dx):w - max(0, dx)]
        scores[(dx, dy)] = grey[m].mean()
best = max(scores, key=scores.get)
print("mean brightness under the lines: unshifted %.1f, best %.1f at dx=%+d dy=%+d px; "
      "at 4 px off: %.1f, at %d px off: %.1f" %
      (scores[(0, 0)], scores[best], best[0], best[1],
       np.mean([scores[(4, 0)], scores[(-4, 0)], scores[(0, 4)], scores[(0, -4)]]), MAX,
       np.mean([scores[(MAX, 0)], scores[(-MAX, 0)], scores[(0, MAX)], scores[(0, -MAX)]])))
