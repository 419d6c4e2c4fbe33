#!/bin/sh
# Determinism (docs/reliability.md; contract.md "Results that must repeat"):
# the same suite gives byte-identical results.json and JUnit, apart from the
# volatile fields, across two runs and across --jobs 1 and --jobs 2.
#   determinism.sh CROSSDYN STRIP_VOLATILE SUITE WORKDIR
# Prints nothing from cmp when they are equal; exit 1 (and the first
# differing lines) when they are not.
set -eu
exe=$1 strip=$2 suite=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
run() {  # run NAME JOBS
  "$exe" validate "$suite" --out "$work/$1" --junit "$work/$1/junit.xml" --jobs "$2" >"$work/$1.log" 2>&1 || {
    status=$?
    # 1 is "a check failed": still a result to compare; anything else is not.
    [ $status -eq 1 ] || { cat "$work/$1.log"; exit 2; }
  }
  "$strip" "$work/$1/results.json" >"$work/$1.stripped.json"
  "$strip" "$work/$1/junit.xml" >"$work/$1.stripped.xml"
}
run a 2
run b 2
run j1 1
status=0
for pair in "a b" "a j1"; do
  set -- $pair
  echo "cmp $1 $2 (results.json and junit.xml stripped)"
  if ! cmp "$work/$1.stripped.json" "$work/$2.stripped.json" || ! cmp "$work/$1.stripped.xml" "$work/$2.stripped.xml"; then
    diff "$work/$1.stripped.json" "$work/$2.stripped.json" | head -20 || true
    diff "$work/$1.stripped.xml" "$work/$2.stripped.xml" | head -20 || true
    status=1
  fi
done
# The comparison must be able to fail: the unstripped documents differ
# (date, wall_seconds), so a strip that stripped everything would show here.
if cmp -s "$work/a/results.json" "$work/b/results.json"; then
  echo "determinism.sh: the raw results.json of two runs are identical: are the volatile fields recorded?" >&2
  status=1
fi
[ -s "$work/a.stripped.json" ] || { echo "determinism.sh: empty stripped document" >&2; status=1; }
exit $status
