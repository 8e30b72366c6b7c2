#!/usr/bin/env bash
# One shard of a sharded classify (docs/large-imagery.md, "Sharded runs"): the grid of IMAGE is cut into
# windows of CELLS x CELLS cells, numbered row by row from the top-left (0, 1, ...); shard
# INDEX classifies its window into OUTDIR/heat-<INDEX>.tif. The last windows of a row or
# column are clipped to the grid, so the windows cover every cell exactly once.
#
#   samples/shards/shard.sh INDEX IMAGE OUTDIR CELLS --model MODEL.yml [classify options]
#   samples/shards/shard.sh count IMAGE OUTDIR CELLS     # prints the number of shards
#
# Grid options shared by every shard (--cell-size, --grid-crs EPSG:N --grid-origin X,Y or
# --grid-from REF.tif) go in $GRID_OPTIONS, which `heatcover info` and `classify` both get.
# $HEATCOVER names the binary (default: heatcover on the PATH). $GRID_SIZE="ROWS COLS" skips
# the `heatcover info` that finds the grid size.
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: shard.sh INDEX|count IMAGE OUTDIR CELLS [classify options]" >&2
  exit 2
fi
index=$1 image=$2 out=$3 n=$4
shift 4
heatcover=${HEATCOVER:-heatcover}
if [ -n "${GRID_SIZE:-}" ]; then
  read -r rows cols <<<"$GRID_SIZE"  # "ROWS COLS", set by parallel.sh: one info for all shards
else
  # shellcheck disable=SC2086  # GRID_OPTIONS is a list of options
  read -r rows cols < <("$heatcover" info "$image" ${GRID_OPTIONS:-} |
    python3 -c 'import json, sys; g = json.load(sys.stdin)["grid"]; print(g["rows"], g["cols"])')
fi
if [ -z "${cols:-}" ]; then
  echo "ERROR: shard.sh: $image: heatcover info failed" >&2
  exit 3
fi
per_row=$(( (cols + n - 1) / n ))
count=$(( per_row * ((rows + n - 1) / n) ))
if [ "$index" = count ]; then
  echo "$count"
  exit 0
fi
if ! [[ "$index" =~ ^[0-9]+$ ]] || (( index >= count )); then
  echo "ERROR: shard.sh: index '$index' is not a shard (0 to $((count - 1)))" >&2
  exit 2
fi
xoff=$(( index % per_row * n ))
yoff=$(( index / per_row * n ))
mkdir -p "$out"
# shellcheck disable=SC2086
exec "$heatcover" classify "$image" ${GRID_OPTIONS:-} --srcwin "$xoff" "$yoff" "$n" "$n" "$@" \
  -o "$out/heat-$(printf %05d "$index").tif"
