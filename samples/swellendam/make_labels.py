#!/usr/bin/env python3
"""Builds the label layers of the Swellendam sample (rgb.tif, EPSG:4326).

  labels.geojson          hand-drawn polygons from regions.csv (fields class, split, region, note)
  osm_roads.geojson       OSM ways clipped to rgb.tif, with split and zone added
  osm_buildings.geojson   OSM building footprints clipped to rgb.tif, each as a point inside it
                          (OGR PointOnSurface), with split and zone added

The OSM layers keep their tags (highway=*, building=*): class_map.csv turns them into classes.
Building footprints become points because classify labels a cell with a polygon only when the
polygon covers half of it (800 m2 of a 40 m cell), which no farm building here does; a point
labels the cell it lies in, so every cell with a mapped building is a building cell, as the
fire profile ranks it (people are where the buildings are).
They are cut by the test zones of zones.csv: the part of a feature inside a test zone gets
split=test and the zone's name, the part farther than GAP_PX from every test zone split=train
and the name of the band of rows it lies in (train_north, train_middle, train_south); the part
in the gap between is dropped, so no training cell touches a test cell (the 3 x 3-cell window
features of a cell reach one cell out). The OSM sources are the full-scene copies in
tests/data/imagery/swellendam_aerial_qgis. Run with Debian's python3 (python3-gdal):
  /usr/bin/python3 samples/swellendam/make_labels.py
"""
import csv
import os
from osgeo import gdal, ogr, osr

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "..", "..", "tests", "data", "imagery", "swellendam_aerial_qgis")
GAP_PX = 40  # about 92 m east-west and 111 m north-south: more than 2 cells of 40 m
TRAIN_BANDS = (("train_north", 0, 400), ("train_middle", 400, 800), ("train_south", 800, 1200))

ds = gdal.Open(os.path.join(HERE, "rgb.tif"))
GT = ds.GetGeoTransform()
WIDTH, HEIGHT = ds.RasterXSize, ds.RasterYSize
ds = None

wgs = osr.SpatialReference()
wgs.ImportFromEPSG(4326)
wgs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)


def lonlat(col, row):
    return GT[0] + col * GT[1] + row * GT[2], GT[3] + col * GT[4] + row * GT[5]


def ring_polygon(points):
    ring = ogr.Geometry(ogr.wkbLinearRing)
    for c, r in points + points[:1]:
        ring.AddPoint_2D(*lonlat(c, r))
    g = ogr.Geometry(ogr.wkbPolygon)
    g.AddGeometry(ring)
    return g


def box(c0, r0, c1, r1):
    return ring_polygon([(c0, r0), (c1, r0), (c1, r1), (c0, r1)])


def rows(name):
    return [r for r in csv.reader(open(os.path.join(HERE, name))) if r and not r[0].startswith("#")][1:]


def create(name, fields):
    path = os.path.join(HERE, name)
    if os.path.exists(path):
        os.remove(path)
    out = ogr.GetDriverByName("GeoJSON").CreateDataSource(path)
    layer = out.CreateLayer(os.path.splitext(name)[0], wgs, ogr.wkbUnknown,
                            ["RFC7946=YES", "COORDINATE_PRECISION=7"])
    for f in fields:
        layer.CreateField(f)
    return out, layer


# Hand labels.
out, layer = create("labels.geojson", [ogr.FieldDefn(n, ogr.OFTString) for n in ("class", "split", "region", "note")])
for region, cls, split, vertices, note in rows("regions.csv"):
    pts = [tuple(float(v) for v in p.split()) for p in vertices.split(";")]
    f = ogr.Feature(layer.GetLayerDefn())
    for k, v in (("class", cls), ("split", split), ("region", region), ("note", note)):
        f.SetField(k, v)
    f.SetGeometry(ring_polygon(pts))
    layer.CreateFeature(f)
out = None

# Zones: test boxes, and the training area (the image outside the test boxes grown by GAP_PX).
test_zones = [(z, box(float(c0), float(r0), float(c1), float(r1)))
              for z, c0, r0, c1, r1, _ in rows("zones.csv")]
grown = None
for z, c0, r0, c1, r1, _ in rows("zones.csv"):
    g = box(float(c0) - GAP_PX, float(r0) - GAP_PX, float(c1) + GAP_PX, float(r1) + GAP_PX)
    grown = g if grown is None else grown.Union(g)
train_zones = [(name, box(0, r0, WIDTH, r1).Difference(grown)) for name, r0, r1 in TRAIN_BANDS]
zones = [(z, "test", g) for z, g in test_zones] + [(z, "train", g) for z, g in train_zones]


def keep_parts(geom, linear):
    # The parts of an intersection of the feature's kind (lines stay lines, polygons polygons).
    want = (ogr.wkbLineString, ogr.wkbMultiLineString) if linear else (ogr.wkbPolygon, ogr.wkbMultiPolygon)
    if geom is None or geom.IsEmpty():
        return None
    t = ogr.GT_Flatten(geom.GetGeometryType())
    if t in want:
        return geom
    if t == ogr.wkbGeometryCollection:
        parts = [geom.GetGeometryRef(i).Clone() for i in range(geom.GetGeometryCount())
                 if ogr.GT_Flatten(geom.GetGeometryRef(i).GetGeometryType()) in want]
        if not parts:
            return None
        m = ogr.Geometry(ogr.wkbMultiLineString if linear else ogr.wkbMultiPolygon)
        for p in parts:
            if ogr.GT_Flatten(p.GetGeometryType()) in (ogr.wkbMultiLineString, ogr.wkbMultiPolygon):
                for i in range(p.GetGeometryCount()):
                    m.AddGeometry(p.GetGeometryRef(i).Clone())
            else:
                m.AddGeometry(p)
        return m
    return None


def clip_osm(source_name, out_name, linear, as_points=False):
    src = ogr.Open(os.path.join(SOURCE, source_name))
    sl = src.GetLayer(0)
    defn = sl.GetLayerDefn()
    fields = [defn.GetFieldDefn(i) for i in range(defn.GetFieldCount())]
    out, layer = create(out_name, fields + [ogr.FieldDefn("split", ogr.OFTString), ogr.FieldDefn("zone", ogr.OFTString)])
    n = 0
    for f in sl:
        g = f.GetGeometryRef()
        for zone, split, area in zones:
            part = keep_parts(g.Intersection(area), linear)
            if part is None:
                continue
            if as_points:
                part = part.PointOnSurface()
            o = ogr.Feature(layer.GetLayerDefn())
            for i in range(defn.GetFieldCount()):
                if f.IsFieldSetAndNotNull(i):
                    o.SetField(defn.GetFieldDefn(i).GetNameRef(), f.GetField(i))
            o.SetField("split", split)
            o.SetField("zone", zone)
            o.SetGeometry(part)
            layer.CreateFeature(o)
            n += 1
    out = None
    return n


print("labels.geojson, osm_roads.geojson (%d parts), osm_buildings.geojson (%d)" %
      (clip_osm("roads_clip_3420B.geojson", "osm_roads.geojson", True),
       clip_osm("buildings_clip_3420B.geojson", "osm_buildings.geojson", False, True)))
