#!/usr/bin/env bash
# A sharded classify as a Slurm job array: one array task per shard (docs/large-imagery.md, "Sharded runs").
#
#   n=$(samples/shards/shard.sh count IMAGE OUTDIR/shards CELLS)
#   job=$(sbatch --parsable --array=0-$((n - 1)) samples/shards/slurm.sh IMAGE OUTDIR CELLS --model MODEL.yml)
#   sbatch --dependency=afterok:$job --wrap "gdalbuildvrt -overwrite OUTDIR/heat.vrt OUTDIR/shards/heat-*.tif"
#
# IMAGE may be a URL (/vsicurl/https://..., /vsis3/bucket/key.tif with AWS_NO_SIGN_REQUEST=YES
# for open data); OUTDIR must be on a file system every node sees.
#SBATCH --job-name=heatcover-shard
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --output=heatcover-shard-%A_%a.log
set -euo pipefail
# Slurm runs a copy of this script: find shard.sh from the submit folder (or $HEATCOVER_SHARDS).
here=${HEATCOVER_SHARDS:-${SLURM_SUBMIT_DIR:-.}/samples/shards}
export GDAL_DISABLE_READDIR_ON_OPEN=${GDAL_DISABLE_READDIR_ON_OPEN:-EMPTY_DIR}
export CPL_VSIL_CURL_ALLOWED_EXTENSIONS=${CPL_VSIL_CURL_ALLOWED_EXTENSIONS:-.tif}
image=$1 out=$2 n=$3
shift 3
exec "$here/shard.sh" "${SLURM_ARRAY_TASK_ID:?run it as a job array: sbatch --array=0-N}" "$image" "$out/shards" "$n" "$@"
