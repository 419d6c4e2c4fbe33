#!/usr/bin/env bash
# Interruption (docs/reliability.md): SIGINT or SIGTERM during `validate`
# or `report` kills the child jobs, leaves no results file and no temporary
# file, and crossdyn exits with status 128 + signal (130, 143).
#   interrupt.sh CROSSDYN TEST_PLUGIN_DIR SUITE WORKDIR
set -u
exe=$1 plugins=$2 suite=$3 work=$4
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

mkdir -p "$work"
one validate INT 130
one validate TERM 143
one report INT 130
one report TERM 143
exit $fail
