#!/bin/sh
# A sharded crossdyn sweep as a Slurm job array plus a merge job that waits
# for it (docs/scaling.md). Run it on the login node:
#   examples/scaling/slurm_sweep.sh SUITE OUT [SHARDS]     (SHARDS default 4)
# Each array task runs examples/scaling/shard.sh with --shard auto: shard
# SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of SLURM_ARRAY_TASK_COUNT.
# The array must be contiguous (--array=1-N, no step). OUT must be on a file
# system every node sees. CROSSDYN names the executable (default crossdyn);
# CPUS the cores per task (default 2; crossdyn runs that many jobs at once).
set -eu
suite=$(realpath "${1:?usage: slurm_sweep.sh SUITE OUT [SHARDS]}")
out=$(realpath -m "${2:?usage: slurm_sweep.sh SUITE OUT [SHARDS]}")
shards=${3:-4}
cpus=${CPUS:-2}
here=$(dirname "$(realpath "$0")")
mkdir -p "$out/logs"
export CROSSDYN="${CROSSDYN:-crossdyn}" CROSSDYN_JOBS="$cpus"
array=$(sbatch --parsable --job-name=crossdyn-shard --array="1-$shards" --cpus-per-task="$cpus" \
  --output="$out/logs/shard-%a.log" --export=ALL "$here/shard.sh" "$suite" "$out" auto)
# afterok: shard.sh exits 0 when its checks merely failed, so only a broken shard stops the merge.
sbatch --parsable --job-name=crossdyn-merge --dependency="afterok:${array%%;*}" \
  --output="$out/logs/merge.log" --export=ALL "$here/merge.sh" "$out"
echo "submitted array $array ($shards shards) and its merge; results in $out/merged"
