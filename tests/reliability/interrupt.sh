#!/usr/bin/env bash
# Interruption (docs/reliability.md): SIGINT or SIGTERM during `validate`
# or `report` kills the child jobs, leaves no results file and no temporary
# file, and crossdyn exits with status 128 + signal (130, 143). The same
# during plotting: gnuplot (a fake that writes half an image, then hangs)
# is killed and its half image removed.
#   interrupt.sh CROSSDYN TEST_PLUGIN_DIR SUITE QUICK_SUITE WORKDIR
set -u
exe=$1 plugins=$2 suite=$3 quick=$4 work=$5
export CROSSDYN_PLUGIN_PATH=$plugins
fail=0
say() { echo "interrupt.sh: $*"; }

one() {  # one COMMAND SIGNAL EXPECTED_STATUS
  local cmd=$1 sig=$2 want=$3 out="$work/$1-$2"
  rm -rf "$out"
  mkdir -p "$out"
  if [ "$cmd" = validate ]; then
    "$exe" validate "$suite" --out "$out" --junit "$out/junit.xml" --jobs 2 2>"$out.log" >/dev/null &
  else
    "$exe" report "$suite" --out "$out" --jobs 2 2>"$out.log" >/dev/null &
  fi
  local pid=$!
  # Wait (at most 30 s) until both hanging jobs run: two children.
  local kids="" i
  for i in $(seq 300); do
    kids=$(pgrep -P "$pid" | tr '\n' ' ')
    [ "$(echo $kids | wc -w)" -ge 2 ] && break
    sleep 0.1
  done
  if [ "$(echo $kids | wc -w)" -lt 2 ]; then
    say "FAIL $cmd: never saw two child jobs of $pid"; kill -KILL "$pid"; fail=1; return
  fi
  sleep 0.3
  kill -s "$sig" "$pid"
  wait "$pid"
  local status=$?
  local bad=0
  [ "$status" -eq "$want" ] || { say "FAIL $cmd $sig: exit status $status, expected $want"; bad=1; }
  for k in $kids; do
    if kill -0 "$k" 2>/dev/null; then say "FAIL $cmd $sig: child job $k still running"; kill -KILL "$k"; bad=1; fi
  done
  local left
  left=$(find "$out" -type f | sed "s|^$out/||" | tr '\n' ' ')
  if [ -n "$left" ]; then say "FAIL $cmd $sig: files left in --out: $left"; bad=1; fi
  left=$(find "$work" -name '*.tmp-*' | tr '\n' ' ')
  if [ -n "$left" ]; then say "FAIL $cmd $sig: temporary files left: $left"; bad=1; fi
  [ $bad -eq 0 ] && say "ok $cmd $sig: status $status, children [$kids] gone, no results or temporary file"
  [ $bad -eq 0 ] || { cat "$out.log"; fail=1; }
}

# plotting SIGNAL EXPECTED_STATUS: `report` of a suite that ends at once,
# signalled while its gnuplot draws the first plot.
plotting() {
  local sig=$1 want=$2 out="$work/plotting-$1"
  rm -rf "$out"
  mkdir -p "$out"
  local fake="$work/fake-gnuplot"
  # --version answers at once; a script gets half its image written (the
  # `set output` file, run from the report directory as gnuplot is), then
  # the process becomes a sleep (exec: the pid the handler kills).
  cat >"$fake" <<'FAKE'
#!/bin/sh
[ "$1" = --version ] && { echo "gnuplot 5.4 patchlevel 4 (fake, interrupt.sh)"; exit 0; }
image=$(sed -n "s/^set output '\(.*\)'$/\1/p" "$1")
printf '<svg xmlns="http://www.w3.org/2000/svg"><g>' >"$image"
exec sleep 600
FAKE
  chmod +x "$fake"
  CROSSDYN_GNUPLOT=$fake "$exe" report "$quick" --out "$out" 2>"$out.log" >/dev/null &
  local pid=$! gp="" i
  for i in $(seq 300); do
    gp=$(pgrep -P "$pid" -x sleep | head -1)
    [ -n "$gp" ] && break
    sleep 0.1
  done
  [ -n "$gp" ] || { say "FAIL plotting $sig: never saw gnuplot drawing"; kill -KILL "$pid"; fail=1; return; }
  local half
  half=$(find "$out" -name '*.svg' | head -1)
  [ -n "$half" ] || { say "FAIL plotting $sig: the fake gnuplot wrote no half image"; kill -KILL "$pid"; fail=1; return; }
  kill -s "$sig" "$pid"
  wait "$pid"
  local status=$? bad=0
  [ "$status" -eq "$want" ] || { say "FAIL plotting $sig: exit status $status, expected $want"; bad=1; }
  if kill -0 "$gp" 2>/dev/null; then say "FAIL plotting $sig: gnuplot $gp still running"; kill -KILL "$gp"; bad=1; fi
  [ -e "$half" ] && { say "FAIL plotting $sig: half-drawn ${half#"$out"/} left"; bad=1; }
  for f in index.html report.md results.json; do
    [ -e "$out/$f" ] && { say "FAIL plotting $sig: $f written"; bad=1; }
  done
  local left
  left=$(find "$out" -name '*.tmp-*' | tr '\n' ' ')
  [ -n "$left" ] && { say "FAIL plotting $sig: temporary files left: $left"; bad=1; }
  [ $bad -eq 0 ] && say "ok plotting $sig: status $status, gnuplot $gp gone, half image ${half#"$out"/} removed"
  [ $bad -eq 0 ] || { cat "$out.log"; fail=1; }
}

mkdir -p "$work"
one validate INT 130
one validate TERM 143
one report INT 130
one report TERM 143
plotting INT 130
plotting TERM 143
exit $fail
