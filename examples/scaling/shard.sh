#!/bin/sh
# One shard of a sharded sweep (docs/scaling.md): runs
#   crossdyn validate SUITE --shard SPEC --out OUT/shard-K
# where SPEC is K/N, or `auto` (default) inside a Slurm array task or a
# Kubernetes indexed Job. Exit 0 when the shard ran, whatever its checks say
# (`crossdyn merge` reports them and sets the exit status); 2 on bad input,
# so that the scheduler marks only a broken shard as failed.
#   usage: shard.sh SUITE OUT [SPEC]      (CROSSDYN: the executable, default crossdyn)
set -u
suite=${1:?usage: shard.sh SUITE OUT [K/N|auto]}
out=${2:?usage: shard.sh SUITE OUT [K/N|auto]}
spec=${3:-auto}
crossdyn=${CROSSDYN:-crossdyn}
mkdir -p "$out" || exit 2
# A name that sorts and says which shard: the index if given, else the scheduler's.
if [ "$spec" != auto ]; then
  name=${spec%/*}
elif [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  name=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
else
  name=$((${JOB_COMPLETION_INDEX:?neither K/N nor a scheduler index} + 1))
fi
"$crossdyn" validate "$suite" --shard "$spec" --jobs "${CROSSDYN_JOBS:-1}" --out "$out/shard-$name" \
  >"$out/shard-$name.txt"
status=$?
[ "$status" -le 1 ] || exit "$status"
exit 0
