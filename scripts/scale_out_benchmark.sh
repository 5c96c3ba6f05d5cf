#!/usr/bin/env bash
# Wall time of a suite through Slurm as N shards against one process (docs/scale-out.md), on a local one-node cluster
# (scripts/local_slurm.sh) with as many CPUs as the machine has:
#   scripts/scale_out_benchmark.sh SUITE WORK_DIR "1:2 2:1 4:1"    (shards:cpus-per-shard pairs)
# Prints one line per run; WORK_DIR/results-*.json keep each run's figures. Results directories are deleted after
# each run (the nightly suite writes about 1 GB of traces). Run as root; uses build/bench/locobench.
set -euo pipefail
suite="$(realpath "$1")"
work="$(mkdir -p "$2" && realpath "$2")"
configs="${3:-1:2 2:1 4:1}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
locobench="${LOCOBENCH_BUILD_DIR:-$root/build}/bench/locobench"
cpus="$(nproc)"
now() { date +%s.%N; }

# One process, all cores.
out="$work/one-process"
rm -rf "$out"
start=$(now)
"$locobench" run "$suite" --out "$out" --jobs "$cpus" --quiet --json >"$work/one-process.json"
end=$(now)
python3 - "$work/one-process.json" "$start" "$end" <<'PY'
import json, sys
run = json.load(open(sys.argv[1]))
print(f"one process --jobs {run['jobs']}: wall {float(sys.argv[3]) - float(sys.argv[2]):.1f} s "
      f"(episodes {run['wall_s']:.1f} s)")
PY
cp "$out/results.json" "$work/one-process-results.json"
rm -rf "$out"

chmod go+x "$work"
"$root/scripts/local_slurm.sh" start "$work/cluster" "$cpus" >/dev/null
trap '"$root/scripts/local_slurm.sh" stop "$work/cluster"' EXIT
export SLURM_CONF="$work/cluster/slurm.conf"
for config in $configs; do
  shards="${config%%:*}"
  per="${config##*:}"
  out="$work/slurm-$shards"
  rm -rf "$out"
  start=$(now)
  "$locobench" slurm "$suite" --shards "$shards" --cpus-per-shard "$per" --out "$out" --submit --json >"$work/submit.json"
  array=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["array_job"])' "$work/submit.json")
  merge=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["merge_job"])' "$work/submit.json")
  while [[ -n "$(squeue -h -o %i)" ]]; do sleep 0.2; done
  end=$(now)
  # Each task's start and end (Slurm's, to the second) and the episodes' own wall time (its --json line).
  for i in $(seq "$shards"); do
    scontrol show job -o "${array}_$i" | tr ' ' '\n' | grep -E '^(StartTime|EndTime|JobState)=' | tr '\n' ' '
    echo
  done >"$work/tasks-$shards.txt"
  scontrol show job -o "$merge" | tr ' ' '\n' | grep -E '^(StartTime|EndTime|JobState)=' | tr '\n' ' ' \
    >"$work/merge-$shards.txt"
  python3 - "$out" "$shards" "$per" "$start" "$end" "$work/tasks-$shards.txt" "$work/merge-$shards.txt" \
    "$work/results-$shards.json" "$work/one-process-results.json" <<'PY'
import datetime, json, sys
out, shards, per, start, end, tasks_file, merge_file, save, one = sys.argv[1:]
def episodes_text(path):
    text = open(path).read()
    return text[text.index('"episodes":'):text.index('"aggregates":')]
def times(line):
    f = dict(kv.split("=", 1) for kv in line.split())
    t = lambda s: datetime.datetime.fromisoformat(s).replace(tzinfo=datetime.timezone.utc).timestamp()
    return f["JobState"], t(f["StartTime"]), t(f["EndTime"])
rows = []
for i, line in enumerate(open(tasks_file).read().splitlines(), 1):
    state, t0, t1 = times(line)
    log = open(f"{out}/slurm/shard-{i}.log").read()
    run = json.loads(log[log.index("{"):])
    rows.append({"shard": i, "state": state, "queued_s": t0 - float(start), "task_s": t1 - t0,
                 "episodes": run["episodes"], "episodes_wall_s": run["wall_s"]})
state, m0, m1 = times(open(merge_file).read())
merged = json.load(open(f"{out}/results.json"))
summary = {"shards": int(shards), "cpus_per_shard": int(per), "wall_s": float(end) - float(start),
           "merge_state": state, "merge_s": m1 - m0, "episodes": len(merged["episodes"]),
           "episodes_identical": episodes_text(f"{out}/results.json") == episodes_text(one), "tasks": rows}
json.dump(summary, open(save, "w"), indent=1)
print(f"slurm {shards} shards x {per} CPU: wall {summary['wall_s']:.1f} s, merge {summary['merge_s']:.0f} s, "
      f"{summary['episodes']} episodes, identical to one process: {summary['episodes_identical']}")
for r in rows:
    print(f"  shard {r['shard']}: {r['episodes']} episodes, queued {r['queued_s']:.0f} s, task {r['task_s']:.0f} s, "
          f"episodes {r['episodes_wall_s']:.1f} s, overhead {r['task_s'] - r['episodes_wall_s']:.1f} s")
PY
  rm -rf "$out"
done
