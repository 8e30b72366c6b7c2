#!/usr/bin/env python3
"""The Debian package as a user gets it: CPack packs the built tree (no rebuild) into a
folder of this test's own, dpkg installs the .deb into a clean root of its own (a fresh
dpkg database, --root; the machine's packages are not touched), and the installed files are
used: heatcover --version, man -l on a page, the bash completion sourced in bash, and a
reduced quick start (plan on the Haiti fixture's heat.tif, export to KML and GPX, a mission
record) with the installed binary. Then `dpkg --root -r` must leave nothing behind.

    package_test.py BUILD_DIR SOURCE_DIR WORK_DIR FIXTURE_HEAT
"""
import json
import os
import re
import shutil
import sqlite3
import subprocess
import sys

build, source, work, heat = (os.path.abspath(a) for a in sys.argv[1:5])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(*args, **kw):
    r = subprocess.run(list(args), capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("FAIL %s: exit %d\n%s%s" % (" ".join(args), r.returncode, r.stdout, r.stderr))
    return r.stdout


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
# ---- the package ------------------------------------------------------------------
run("cpack", "--config", os.path.join(build, "CPackConfig.cmake"), "-B", os.path.join(work, "cpack"))
debs = [f for f in os.listdir(os.path.join(work, "cpack")) if f.endswith(".deb")]
check(len(debs) == 1 and re.fullmatch(r"heatcover_\d+\.\d+\.\d+_amd64\.deb", debs[0] or ""),
      "one heatcover_<version>_amd64.deb: %s" % debs)
deb = os.path.join(work, "cpack", debs[0])
depends = run("dpkg-deb", "-f", deb, "Depends")
check("libgdal" in depends and "libopencv" in depends and "libc6" in depends,
      "Depends from dpkg-shlibdeps names GDAL, OpenCV and libc: " + depends.strip())
listing = run("dpkg-deb", "-c", deb)
paths = [line.split()[-1] for line in listing.splitlines()]
check(not [p for p in paths if not p.startswith("./usr/")], "every file under /usr")
leaks = [p for p in paths if build in p or source in p or "_CPack" in p or "CMakeFiles" in p or "__pycache__" in p]
check(not leaks, "no build-tree path in the package: %s" % leaks[:5])
for want in ("./usr/bin/heatcover", "./usr/share/man/man1/heatcover.1.gz",
             "./usr/share/man/man1/heatcover-plan.1.gz", "./usr/share/bash-completion/completions/heatcover",
             "./usr/share/qgis/python/plugins/heatcover_provider/metadata.txt",
             "./usr/share/qgis/python/plugins/heatcover_provider/provider.py",
             "./usr/share/heatcover/profiles/fire.csv", "./usr/share/doc/heatcover/README.md",
             "./usr/share/doc/heatcover/CHANGELOG.md"):
    check(want in paths, "package holds " + want[1:])
commands = re.findall(r"^  ([a-z]+) ", run(os.path.join(build, "pipeline", "heatcover"), "--help"), re.M)
for c in commands:
    check("./usr/share/man/man1/heatcover-%s.1.gz" % c in paths, "a man page for " + c)

# ---- installed into a clean root -----------------------------------------------------
root = os.path.join(work, "root")
admin = os.path.join(root, "var", "lib", "dpkg")
for d in ("info", "updates", "triggers"):
    os.makedirs(os.path.join(admin, d))
for f in ("status", "available"):
    open(os.path.join(admin, f), "w").close()
dpkg = ["dpkg", "--root=" + root, "--log=" + os.path.join(work, "dpkg.log"), "--force-not-root",
        "--force-script-chrootless"]
# The clean root has no libraries: its Depends are the machine's (checked above and by ldd).
run(*dpkg, "--force-depends", "-i", deb)
check("heatcover" in run(*dpkg, "-l", "heatcover"), "dpkg in the root lists heatcover installed")
bin_ = os.path.join(root, "usr", "bin", "heatcover")
check("not found" not in run("ldd", bin_), "the installed binary finds its libraries")
binary = open(bin_, "rb").read()
check(build.encode() not in binary and source.encode() not in binary, "the binary names no build or source path")
version_line = run(bin_, "--version").strip()
m = re.fullmatch(r"heatcover (\d+\.\d+\.\d+) \(commit (.+)\)", version_line)
check(m is not None, "heatcover --version gives the release and the commit: " + version_line)
release, commit = (m.group(1), m.group(2)) if m else ("", "")
check(debs and debs[0] == "heatcover_%s_amd64.deb" % release, "the package is named after the release")
version = release if commit.startswith("unknown") or commit in (release, "v" + release) else release + "+" + commit
plugin_meta = open(os.path.join(root, "usr/share/qgis/python/plugins/heatcover_provider/metadata.txt")).read()
check("version=%s\n" % release in plugin_meta, "the QGIS provider's metadata has the release")

page = run("man", "-l", os.path.join(root, "usr/share/man/man1/heatcover-plan.1.gz"),
           env=dict(os.environ, MANWIDTH="100"))
for section in ("NAME", "SYNOPSIS", "OPTIONS", "EXIT STATUS", "EXAMPLES"):
    check(re.search("^" + section + "$", page, re.M) is not None, "man heatcover-plan has " + section)
check("heatcover-plan - plan UAV routes" in page and "--algorithm" in page, "man heatcover-plan names the command and its options")

completion = os.path.join(root, "usr/share/bash-completion/completions/heatcover")
script = r'''
source "$1"
complete -p heatcover
comp() { COMP_WORDS=("$BIN" "$@"); COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 )); _heatcover; echo "${COMPREPLY[*]}"; }
comp pl
comp plan --algo
comp plan --algorithm ""
comp export -of ""
comp classify --profile ea
comp plan "$SAMPLES/lau"
comp missions --show 1 --coverage -o "$SAMPLES/labels.g"
'''
out = run("bash", "-c", script, "bash", completion, env=dict(os.environ, BIN=bin_, SAMPLES=os.path.join(source, "samples", "haiti"))).splitlines()
check(out[0] == "complete -F _heatcover heatcover", "complete -p heatcover: " + out[0])
check(out[1] == "plan", "a command completes: " + out[1])
check(out[2].split() == ["--algorithms", "--algorithm"], "an option completes: " + out[2])
planners = [l.split("\t")[0] for l in run(bin_, "plan", "--algorithms").splitlines()]
check(out[3].split() == planners, "--algorithm completes the planners: " + out[3])
formats = [l.split()[0] for l in run(bin_, "export", "--formats").splitlines()]
check(out[4].split() == formats, "-of completes the export formats: " + out[4])
check(out[5].split()[:1] == ["earthquake"], "--profile completes the profiles: " + out[5])
samples = os.path.join(source, "samples", "haiti")
check(out[6].split() == [os.path.join(samples, "launch.geojson")], "a file argument completes a file name: " + out[6])
check(out[7].split() == [os.path.join(samples, "labels.geojson")], "an option's value completes a file name: " + out[7])

# ---- the reduced quick start with the installed binary ---------------------------------
os.chdir(work)
run(bin_, "plan", heat, "--launch-file", os.path.join(source, "samples/haiti/launch.geojson"),
    "--endurance", "8km", "--reserve", "20%", "--iterations", "50", "--record", "missions.gpkg",
    "-q", "-o", "routes.geojson")
routes = json.load(open("routes.geojson"))
check(routes.get("heatcover_version") == version, "routes.geojson names %s: %s" % (version, routes.get("heatcover_version")))
with sqlite3.connect("missions.gpkg") as db:
    row = db.execute("SELECT heatcover_version FROM mission").fetchall()
check(row == [(version,)], "the record's mission row names the version: %s" % row)
run(bin_, "export", "routes.geojson", "-q", "-o", "routes.kml")
run(bin_, "export", "routes.geojson", "-q", "-o", "routes.gpx")
check("<atom:name>heatcover %s</atom:name>" % version in open("routes.kml").read(), "the KML's author is heatcover " + version)
check('creator="heatcover %s"' % version in open("routes.gpx").read(), "the GPX's creator is heatcover " + version)

# ---- removed, nothing is left ----------------------------------------------------------
# QGIS, loading the provider as root, writes its byte-code beside it; prerm removes it.
os.makedirs(os.path.join(root, "usr/share/qgis/python/plugins/heatcover_provider/__pycache__"))
open(os.path.join(root, "usr/share/qgis/python/plugins/heatcover_provider/__pycache__/plugin.cpython-311.pyc"), "w").close()
run(*dpkg, "-r", "heatcover")
left = []
for d, _, files in os.walk(root):
    rel = os.path.relpath(d, root)
    if rel == "var" or rel.startswith("var" + os.sep):
        continue  # dpkg's own database
    left += [os.path.join(rel, f) for f in files] + ([rel] if rel != "." and not files and rel != "var" else [])
check(not left, "dpkg -r leaves nothing behind: %s" % left[:5])

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
