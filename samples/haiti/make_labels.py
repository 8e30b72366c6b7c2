#!/usr/bin/env python3
"""Builds labels.geojson (WGS84, RFC 7946) from labels_cells.csv for rgbn.tif.

Polygons are inset 5 m from the cell edges (hand-drawn polygons never sit exactly on the
grid; an inset edge cell is still covered by 87.5 % or more, so it counts as labelled).
Road cells are points at the cell centre shifted 7 m, as an analyst clicks them.
Run with Debian's python3 (python3-gdal): /usr/bin/python3 make_labels.py
"""
import csv
import os
from osgeo import ogr, osr

HERE = os.path.dirname(os.path.abspath(__file__))
ORIGIN_X, ORIGIN_Y, CELL = 792988.0, 2050382.0, 40.0
INSET = 5.0

utm = osr.SpatialReference(); utm.ImportFromEPSG(32618)
wgs = osr.SpatialReference(); wgs.ImportFromEPSG(4326)
for s in (utm, wgs):
    s.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
to_wgs = osr.CoordinateTransformation(utm, wgs)

out_path = os.path.join(HERE, "labels.geojson")
if os.path.exists(out_path):
    os.remove(out_path)
ds = ogr.GetDriverByName("GeoJSON").CreateDataSource(out_path)
layer = ds.CreateLayer("labels", wgs, ogr.wkbUnknown, ["RFC7946=YES", "COORDINATE_PRECISION=8"])
for name in ("class", "split", "note"):
    layer.CreateField(ogr.FieldDefn(name, ogr.OFTString))

rows = [r for r in csv.reader(open(os.path.join(HERE, "labels_cells.csv")))
        if r and not r[0].startswith("#")]
for kind, cls, split, r0, c0, r1, c1, note in rows:
    f = ogr.Feature(layer.GetLayerDefn())
    f.SetField("class", cls); f.SetField("split", split); f.SetField("note", note)
    r0, c0 = int(r0), int(c0)
    if kind == "rect":
        r1, c1 = int(r1), int(c1)
        x0 = ORIGIN_X + c0 * CELL + INSET; x1 = ORIGIN_X + (c1 + 1) * CELL - INSET
        y0 = ORIGIN_Y - r0 * CELL - INSET; y1 = ORIGIN_Y - (r1 + 1) * CELL + INSET
        ring = ogr.Geometry(ogr.wkbLinearRing)
        for x, y in ((x0, y0), (x0, y1), (x1, y1), (x1, y0), (x0, y0)):
            ring.AddPoint_2D(x, y)
        g = ogr.Geometry(ogr.wkbPolygon); g.AddGeometry(ring)
    else:
        g = ogr.Geometry(ogr.wkbPoint)
        g.AddPoint_2D(ORIGIN_X + (c0 + 0.5) * CELL + 7.0, ORIGIN_Y - (r0 + 0.5) * CELL - 7.0)
    g.Transform(to_wgs)
    f.SetGeometry(g)
    layer.CreateFeature(f)
ds = None
print(out_path)
