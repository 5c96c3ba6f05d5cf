#!/usr/bin/env bash
# One night of the cross-robot benchmark (docs/nightly.md): run a suite, compare it with the last accepted run, publish
# the report, and accept the run as the new baseline only when the gate passes.
#
#   scripts/nightly.sh --state DIR [--suite SUITE | --results DIR] [--publish DIR] [--jobs N] [-- COMPARE_OPTIONS...]
#
#   --state DIR    where the nightly keeps its runs: DIR/baseline (the accepted run), DIR/runs/<UTC time> (each
#                  night's results directory), DIR/runs/<UTC time>/compare.{md,json,xml} (its gate)
#   --suite SUITE  a suite file or a shipped suite's name (default: nightly)
#   --results DIR  take the night's results instead of running: a results directory that `locobench merge` wrote
#                  from Slurm shards (docs/nightly.md, "Cron and Slurm"); it is moved into DIR/runs
#   --publish DIR  copy the night's results directory (report.html with its plots) to DIR/latest, atomically
#   --jobs N       worker threads for the run (default: all cores)
#   after --        options for `locobench compare` (default: its default rules), e.g. --fail-on success_drop=0.2
#
# Exit codes: 0 the gate passed (or the first night: the run became the baseline), 1 the gate failed (a regression, or
# a check that cannot tell: docs/compare.md "Power"), 2 bad input, 4 episodes ended in error. The baseline changes
# only on 0; a failed night's directory is kept for the people who look into it.
# The binary: $LOCOBENCH, else build/bench/locobench of this tree (LOCOBENCH_BUILD_DIR moves the build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
locobench="${LOCOBENCH:-${LOCOBENCH_BUILD_DIR:-$root/build}/bench/locobench}"
state="" suite="nightly" results="" publish="" jobs=0
compare_options=()
usage() { sed -n '2,20p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --state) state="${2:?--state needs a directory}"; shift 2 ;;
    --suite) suite="${2:?--suite needs a suite}"; shift 2 ;;
    --results) results="${2:?--results needs a directory}"; shift 2 ;;
    --publish) publish="${2:?--publish needs a directory}"; shift 2 ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --) shift; compare_options=("$@"); break ;;
    -h|--help) usage ;;
    *) echo "nightly.sh: unknown option '$1'" >&2; usage ;;
  esac
done
[[ -n "$state" ]] || { echo "nightly.sh: --state DIR is required" >&2; usage; }
[[ -x "$locobench" ]] || { echo "nightly.sh: no locobench binary at $locobench (build it, or set LOCOBENCH)" >&2; exit 2; }
mkdir -p "$state/runs"
night="$state/runs/$(date -u +%Y%m%dT%H%M%SZ)"
[[ ! -e "$night" ]] || { echo "nightly.sh: $night exists (two nights in one second?)" >&2; exit 2; }

run_status=0
if [[ -n "$results" ]]; then
  [[ -f "$results/results.json" ]] || { echo "nightly.sh: --results $results has no results.json" >&2; exit 2; }
  mv "$results" "$night"
  # A merged run with error episodes says so in its statuses, as `run` does by exit 4.
  if grep -q '"status": "error"' "$night/results.json"; then run_status=4; fi
else
  echo "nightly: running $suite into $night" >&2
  "$locobench" run "$suite" --out "$night" --jobs "$jobs" --quiet || run_status=$?
fi
# 4: the results are complete but some episodes are harness errors: publish and stop, the baseline stays.
if [[ $run_status -ne 0 && $run_status -ne 4 ]]; then exit "$run_status"; fi

# Copies directory $1 to $2/$3, replacing what was there by renames: a reader sees the old copy or the whole new one.
replace_copy() {
  local from="$1" parent="$2" name="$3"
  mkdir -p "$parent"
  rm -rf "$parent/.$name.new" "$parent/.$name.old"
  cp -r "$from" "$parent/.$name.new"
  if [[ -e "$parent/$name" ]]; then mv "$parent/$name" "$parent/.$name.old"; fi
  mv "$parent/.$name.new" "$parent/$name"
  rm -rf "$parent/.$name.old"
}

if [[ -n "$publish" ]]; then
  replace_copy "$night" "$publish" latest
  echo "nightly: published $publish/latest/report.html" >&2
fi
[[ $run_status -eq 0 ]] || { echo "nightly: episodes ended in error (exit 4); the baseline is unchanged" >&2; exit 4; }

accept() {
  replace_copy "$night" "$state" baseline
  echo "$night" >"$state/baseline/ACCEPTED_FROM"
}
if [[ ! -e "$state/baseline/results.json" ]]; then
  accept
  echo "nightly: no baseline yet: this run is the baseline" >&2
  exit 0
fi

gate=0
"$locobench" compare "$state/baseline" "$night" --json "$night/compare.json" --junit "$night/compare.xml" \
  "${compare_options[@]}" >"$night/compare.md" || gate=$?
if [[ $gate -eq 0 ]]; then
  accept
  echo "nightly: the gate passed ($night/compare.md); the run is the new baseline" >&2
else
  echo "nightly: the gate failed, exit $gate ($night/compare.md); the baseline is unchanged" >&2
fi
exit "$gate"
