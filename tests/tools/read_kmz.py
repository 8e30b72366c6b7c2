#!/usr/bin/env python3
"""Reads a DJI WPML KMZ the way an independent client does (python zipfile + xml.etree) and
prints what the tests compare, one fact per line:
  entries NAME...                  the ZIP's members
  config ELEMENT VALUE             each wpml:missionConfig child of waylines.wpml (droneInfo flattened)
  folder ELEMENT VALUE             each wpml: child of the waylines Folder that holds text
  template ELEMENT VALUE           each wpml: child of the template Folder (one level flattened)
  missing FILE ELEMENT             a required element (DJI WPML specification) that is absent
  wp INDEX LON LAT HEIGHT          each waylines.wpml Placemark (executeHeight)
  tpl INDEX LON LAT HEIGHT         each template.kml Placemark (height)
  action INDEX TRIGGER FUNC PARAM  each action of each actionGroup (PARAM: hoverTime or the
                                   distance of a multipleDistance trigger, else -)
  file PATH                        before each file's lines
Exit 1 when a file is not a ZIP or an XML member is not well formed.
Usage: read_kmz.py FILE.kmz [FILE.kmz ...]"""
import sys
import xml.etree.ElementTree as ET
import zipfile

KML = "{http://www.opengis.net/kml/2.2}"
WPML = "{http://www.dji.com/wpmz/1.0.2}"
CONFIG = ["flyToWaylineMode", "finishAction", "exitOnRCLost", "executeRCLostAction", "takeOffSecurityHeight",
          "globalTransitionalSpeed", "droneInfo"]
WAYLINE_FOLDER = ["templateId", "executeHeightMode", "waylineId", "autoFlightSpeed"]
WAYLINE_POINT = ["index", "executeHeight", "waypointSpeed", "waypointHeadingParam", "waypointTurnParam"]
TEMPLATE_FOLDER = ["templateType", "templateId", "autoFlightSpeed", "waylineCoordinateSysParam",
                   "globalWaypointTurnMode", "globalHeight", "gimbalPitchMode"]
TEMPLATE_POINT = ["index", "useGlobalHeight", "useGlobalSpeed", "useGlobalHeadingParam", "useGlobalTurnParam"]


def need(parent, names, where):
    for n in names:
        if parent.find(WPML + n) is None:
            print("missing", where, n)


def placemarks(doc, where, height, point_names):
    folder = doc.find(KML + "Folder")
    for pm in folder.findall(KML + "Placemark"):
        need(pm, point_names, where)
        lon, lat = pm.find(KML + "Point/" + KML + "coordinates").text.strip().split(",")[:2]
        h = pm.find(WPML + height)
        print("wp" if where == "waylines" else "tpl", pm.find(WPML + "index").text, lon, lat,
              h.text if h is not None else "-")
        if where != "waylines":
            continue
        for group in pm.findall(WPML + "actionGroup"):
            trigger = group.find(WPML + "actionTrigger")
            kind = trigger.find(WPML + "actionTriggerType").text
            dist = trigger.find(WPML + "actionTriggerParam")
            for action in group.findall(WPML + "action"):
                func = action.find(WPML + "actionActuatorFunc").text
                hover = action.find(WPML + "actionActuatorFuncParam/" + WPML + "hoverTime")
                param = hover.text if hover is not None else (dist.text if dist is not None else "-")
                print("action", group.find(WPML + "actionGroupStartIndex").text, kind, func, param)
    return folder


def main(path):
    try:
        z = zipfile.ZipFile(path)
        print("entries", *sorted(z.namelist()))
        waylines = ET.fromstring(z.read("wpmz/waylines.wpml"))
        template = ET.fromstring(z.read("wpmz/template.kml"))
    except (zipfile.BadZipFile, KeyError, ET.ParseError) as e:
        print("error", e)
        return 1
    for name, root in (("waylines", waylines), ("template", template)):
        doc = root.find(KML + "Document")
        config = doc.find(WPML + "missionConfig")
        need(config, CONFIG, name)
        if name == "waylines":
            for child in config:
                for leaf in (child if len(child) else [child]):
                    print("config", leaf.tag.replace(WPML, ""), (leaf.text or "").strip())
        folder = placemarks(doc, name, "executeHeight" if name == "waylines" else "height",
                            WAYLINE_POINT if name == "waylines" else TEMPLATE_POINT)
        need(folder, WAYLINE_FOLDER if name == "waylines" else TEMPLATE_FOLDER, name)
        for child in folder:
            if not child.tag.startswith(WPML):
                continue
            if name == "waylines" and child.text and child.text.strip():
                print("folder", child.tag.replace(WPML, ""), child.text.strip())
            if name == "template":
                for leaf in (child if len(child) else [child]):
                    print("template", leaf.tag.replace(WPML, ""), (leaf.text or "").strip())
    return 0


if __name__ == "__main__":
    status = 0
    for path in sys.argv[1:]:
        print("file", path)
        status = max(status, main(path))
    sys.exit(status)
