#!/bin/sh
# The merge step of a sharded sweep (docs/scaling.md): every OUT/shard-*
# joined into OUT/merged/results.json, OUT/merged/junit.xml and the report
# in OUT/report (when gnuplot is there; REPORT=0 skips it). Exit status as
# `crossdyn validate`: 0 all checks pass, 1 some failed, 2 bad input (a
# shard missing, shards of different suites).
#   usage: merge.sh OUT      (CROSSDYN: the executable, default crossdyn)
set -u
out=${1:?usage: merge.sh OUT}
crossdyn=${CROSSDYN:-crossdyn}
report=""
[ "${REPORT:-1}" = 0 ] || report="--report $out/report"
# shellcheck disable=SC2086  # $report is two words or none
exec "$crossdyn" merge "$out"/shard-*/ --out "$out/merged" --junit "$out/merged/junit.xml" $report
