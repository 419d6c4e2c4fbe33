#!/bin/sh
# The ready-to-use examples of docs/scaling.md (examples/scaling/), run here
# as far as this machine allows: the Slurm submit script under a stand-in
# sbatch that runs each array task with the SLURM_* variables Slurm sets;
# the Kubernetes indexed Job's container command with JOB_COMPLETION_INDEX
# per pod; the GitHub Actions matrix's shard step per matrix value; then
# each one's merge step. Each merged results.json, volatile fields
# stripped, must equal the unsharded run's byte for byte (cmp), and so must
# its JUnit (wall times stripped by STRIP_VOLATILE).
#   usage: scaling_examples.sh CROSSDYN SOURCE_DIR WORK_DIR STRIP_VOLATILE
set -eu
crossdyn=$(realpath "$1")
src=$(realpath "$2")
work=$3
strip=$(realpath "$4")
suite=$src/tests/harness/data/shard_sweep.yaml
ex=$src/examples/scaling
rm -rf "$work"
mkdir -p "$work/bin"
export CROSSDYN="$crossdyn" REPORT=0

"$crossdyn" validate "$suite" --out "$work/whole" --junit "$work/whole/junit.xml" >/dev/null
"$crossdyn" merge "$work/whole" --strip-volatile --out "$work/whole_strip" >/dev/null

same() {  # same NAME DIR: DIR's merge equals the unsharded run
  "$crossdyn" merge "$2"/shard-*/ --strip-volatile --out "$2/strip" >/dev/null
  cmp "$2/strip/results.json" "$work/whole_strip/results.json"
  "$strip" "$2/merged/junit.xml" >"$2/merged.stripped.xml"
  "$strip" "$work/whole/junit.xml" >"$work/whole.stripped.xml"
  cmp "$2/merged.stripped.xml" "$work/whole.stripped.xml"
  echo "$1: 4 shards merged, equal to the unsharded run"
}

# Slurm: a stand-in sbatch. An --array=1-N submission runs its script once
# per task with the variables Slurm sets; a --dependency one runs it after.
cat >"$work/bin/sbatch" <<'SB'
#!/bin/sh
array=""
while [ $# -gt 0 ]; do
  case "$1" in
    --array=*) array=${1#--array=} ;;
    --*) ;;
    *) break ;;
  esac
  shift
done
script=$1; shift
if [ -n "$array" ]; then
  lo=${array%-*}; hi=${array#*-}
  i=$lo
  while [ "$i" -le "$hi" ]; do
    SLURM_ARRAY_JOB_ID=42 SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_MIN=$lo \
      SLURM_ARRAY_TASK_COUNT=$((hi - lo + 1)) "$script" "$@" || exit 1
    i=$((i + 1))
  done
  echo 42
else
  "$script" "$@" >/dev/null || exit 1
  echo 43
fi
SB
chmod +x "$work/bin/sbatch"
PATH="$work/bin:$PATH" "$ex/slurm_sweep.sh" "$suite" "$work/slurm" 4 >/dev/null
same slurm "$work/slurm"

# Kubernetes: the shards' container command, once per completion index,
# with the manifest's environment; then the merge Job's command.
python3 - "$ex" "$work" "$suite" "$crossdyn" <<'PY'
import os, subprocess, sys, yaml
ex, work, suite, crossdyn = sys.argv[1:]
def container(name):
    with open(os.path.join(ex, name)) as f:
        job = yaml.safe_load(f)
    return job, job["spec"]["template"]["spec"]["containers"][0]
def local(arg):  # the image's paths on this machine
    return (arg.replace("/opt/crossdyn/examples/scaling", ex).replace("/work/suite/suite.yaml", suite)
               .replace("/work/out", work + "/k8s"))
job, c = container("k8s-indexed-job.yaml")
env = {e["name"]: e["value"] for e in c["env"]}
n = job["spec"]["completions"]
assert job["spec"]["completionMode"] == "Indexed"
assert int(env["CROSSDYN_SHARD_COUNT"]) == n, "CROSSDYN_SHARD_COUNT must equal completions"
for index in range(n):
    e = dict(os.environ, JOB_COMPLETION_INDEX=str(index), **env)
    subprocess.run([local(a) for a in c["command"]], env=e, check=True)
_, m = container("k8s-merge-job.yaml")
subprocess.run([local(a) for a in m["command"]], check=True, stdout=subprocess.DEVNULL)
PY
same kubernetes "$work/k8s"

# GitHub Actions: the shard step's command per matrix value, then the merge step's.
python3 - "$ex" "$work" "$suite" "$src" <<'PY'
import os, subprocess, sys, yaml
ex, work, suite, src = sys.argv[1:]
with open(os.path.join(ex, "github-actions.yml")) as f:
    wf = yaml.safe_load(f)
def step(job, prefix):
    return next(s for s in wf["jobs"][job]["steps"] if s.get("name", "").startswith(prefix))
shards = wf["jobs"]["shard"]["strategy"]["matrix"]["shard"]
assert shards == list(range(1, int(wf["env"]["SHARDS"]) + 1)), "the matrix must list 1..SHARDS"
env = dict(os.environ, SUITE=suite, SHARDS=str(wf["env"]["SHARDS"]))
for k in shards:
    run = step("shard", "Shard")["run"].replace("${{ matrix.shard }}", str(k))
    run = run.replace("CROSSDYN=build/crossdyn ", "")  # CROSSDYN is this build's
    run = run.replace("examples/scaling/", ex + "/")
    subprocess.run(["sh", "-c", run], cwd=work, env=env, check=True)
run = step("merge", "Merge")["run"].replace("CROSSDYN=build/crossdyn ", "").replace("examples/scaling/", ex + "/")
subprocess.run(["sh", "-c", run], cwd=work, env=env, check=True, stdout=subprocess.DEVNULL)
PY
same github-actions "$work/out"
