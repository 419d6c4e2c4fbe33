#!/usr/bin/env python3
"""Trims a real results.json into the report tests' fixture (data/results.json).

The fixture is a real run of suites/example.yaml, cut down so the tests stay
fast and the file small: trajectory series (and references' sample times)
keep every 10th sample, per-state series their first 3 states; everything
else is as the run wrote it. Regenerate with (from the repository root):

  ./build/crossdyn validate suites/example.yaml --out /tmp/example
  python3 tests/report/trim_fixture.py /tmp/example/results.json > tests/report/data/results.json
"""
import json
import sys


def every_tenth(values):
    return values[::10]


def trim_series(series):
    if "t" in series:
        n = len(series["t"])
        return {k: every_tenth(v) if isinstance(v, list) and len(v) == n else v for k, v in series.items()}
    if "state" in series:
        n = len(series["state"])
        return {k: v[:3] if isinstance(v, list) and len(v) == n else v for k, v in series.items()}
    return series


def main():
    with open(sys.argv[1]) as f:
        results = json.load(f)
    for sc in results["scenarios"]:
        for ref in sc.get("references", []):
            ref["t"] = every_tenth(ref["t"])
        for run in sc["runs"]:
            if "series" in run:
                run["series"] = trim_series(run["series"])
    results["provenance"]["command"] += " (trimmed for tests/report/data by tests/report/trim_fixture.py)"
    json.dump(results, sys.stdout, indent=1, ensure_ascii=False)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
