#!/usr/bin/env python3
"""Independent checker for `heatcover bench top --json`: re-reads every instance file,
recomputes each route's length (start point, listed points, end point; plain Euclidean, or
every leg truncated to one decimal when the run says "distances": "truncated") and the
total score (each point once), and compares them with tmax and the reported score. Prints
one line per instance and exits 1 on any violation."""
import json
import math
import sys


def read_instance(path):
    n = m = tmax = None
    pts = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "n":
                n = int(parts[1])
            elif parts[0] == "m":
                m = int(parts[1])
            elif parts[0] == "tmax":
                tmax = float(parts[1])
            else:
                pts.append(tuple(float(v) for v in parts[:3]))
    assert n == len(pts), path
    return m, tmax, pts


def main():
    doc = json.load(open(sys.argv[1]))
    truncated = doc.get("distances", "euclidean") == "truncated"

    def leg(a, b):
        d = math.dist(a[:2], b[:2])
        return math.floor(d * 10 + 1e-9) / 10 if truncated else d

    bad = 0
    for inst in doc["instances"]:
        m, tmax, pts = read_instance(inst["file"])
        routes = inst["routes"]
        seen = set()
        score = 0.0
        worst = 0.0
        problems = []
        if len(routes) != m:
            problems.append("expected %d routes, got %d" % (m, len(routes)))
        for r in routes:
            for i in r:
                if i <= 0 or i >= len(pts) - 1:
                    problems.append("point %d is a depot or out of range" % i)
                elif i in seen:
                    problems.append("point %d visited twice" % i)
                else:
                    seen.add(i)
                    score += pts[i][2]
            if r:
                seq = [0] + r + [len(pts) - 1]
                length = sum(leg(pts[a], pts[b]) for a, b in zip(seq, seq[1:]))
                worst = max(worst, length)
                if length > tmax + 1e-6:
                    problems.append("route length %.6f > tmax %g" % (length, tmax))
        if abs(score - inst["score"]) > 1e-6:
            problems.append("score %g recomputed, %g reported" % (score, inst["score"]))
        print("%s score %g longest %.4f tmax %g %s" % (inst["name"], score, worst, tmax,
                                                     "; ".join(problems) if problems else "ok"))
        bad += bool(problems)
    sys.exit(1 if bad else 0)


main()
