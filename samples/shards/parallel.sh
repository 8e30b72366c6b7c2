#!/usr/bin/env bash
# A sharded classify on one machine with GNU parallel (Debian package `parallel`), then the
# mosaic of the shards (docs/large-imagery.md, "Sharded runs"):
#
#   samples/shards/parallel.sh IMAGE OUTDIR CELLS --model MODEL.yml [classify options]
#
# writes OUTDIR/shards/heat-<INDEX>.tif (one per window of CELLS x CELLS cells) and
# OUTDIR/heat.vrt, their mosaic, which `heatcover plan` reads like a heat.tif.
# $JOBS: shards at a time (default: one per core); $GRID_OPTIONS: see shard.sh.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: parallel.sh IMAGE OUTDIR CELLS [classify options]" >&2
  exit 2
fi
image=$1 out=$2 n=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
heatcover=${HEATCOVER:-heatcover}
# shellcheck disable=SC2086
GRID_SIZE=$("$heatcover" info "$image" ${GRID_OPTIONS:-} |
  python3 -c 'import json, sys; g = json.load(sys.stdin)["grid"]; print(g["rows"], g["cols"])')
export GRID_SIZE
count=$("$here/shard.sh" count "$image" "$out/shards" "$n")
mkdir -p "$out/shards"
seq 0 $((count - 1)) |
  parallel --will-cite --halt now,fail=1 -j "${JOBS:-100%}" -q "$here/shard.sh" {} "$image" "$out/shards" "$n" "$@"
gdalbuildvrt -q -overwrite "$out/heat.vrt" "$out"/shards/heat-*.tif
