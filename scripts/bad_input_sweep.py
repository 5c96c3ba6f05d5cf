#!/usr/bin/env python3
"""The bad-input sweep: every command's value-taking options and positionals given values no one should pass, one at a
time, each run as a user would run it. Prints one line per run and a tally:

  refused   exit 2 with `error: ...` on stderr (what every bad input must become)
  accepted  exit 0, 1 or 4: the command ran (fine for a value that is in fact allowed; read the list)
  crash     exit 3 (internal error), a signal, or a time-out

usage: scripts/bad_input_sweep.py [--locobench build/bench/locobench] [--json FILE]
Runs in a temporary directory of its own; writes nothing elsewhere. About a minute on 2 cores.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Values that are wrong for almost any option: empty, negative, huge, tiny, not numbers, not UTF-8, control
# characters, special files, a directory, a symlink, something very long.
BAD_VALUES = ["", "-1", "1e308", "1e-300", "nan", "inf", "2.7", "abc", b"\xff\xfe".decode("latin-1"), "a\nb",
              "/dev/null", "/dev/full", "/dev/zero", "dir", "link", "x" * 5000]

TINY_SUITE = {"schema_version": 1, "name": "tiny", "robots": ["go1"], "policies": ["builtin:stand"],
              "terrains": [{"type": "flat"}], "commands": [{"name": "still", "segments": [{"start_s": 0}]}],
              "seeds": 1, "episode_length_s": 1}

# command → (the good command line, {option or positional index: description})
COMMANDS = {
    "run": (["run", "tiny.json", "--out", "r", "--quiet"], ["tiny.json", "--out", "--jobs", "--shard"]),
    "robot inspect": (["robot", "inspect", "go1"], ["go1", "--dt", "--package"]),
    "robot stand": (["robot", "stand", "go1", "--seconds", "0.5"], ["go1", "--seconds", "--dt"]),
    "terrain": (["terrain", "--type", "flat"], ["--type", "--difficulty", "--seed", "--length", "--width", "--cell",
                                                "--ground", "--param", "--png", "--json"]),
    "policy inspect": (["policy", "inspect", "go1-seed"], ["go1-seed", "--robot"]),
    "report": (["report", "r0"], ["r0"]),
    "compare": (["compare", "r0", "r0"], ["r0", "--fail-on", "--metric", "--json", "--junit"]),
    "merge": (["merge", "r0", "--out", "m"], ["--out"]),
    "slurm": (["slurm", "tiny.json", "--shards", "1", "--out", "s"], ["tiny.json", "--shards", "--cpus-per-shard",
                                                                       "--partition", "--time", "--out"]),
}


def substitute(argv, target, value):
    """argv with the value of option `target` (or the positional equal to `target`) replaced by `value`."""
    out = list(argv)
    if target.startswith("--"):
        if target in out:
            out[out.index(target) + 1] = value
        else:
            out += [target, value]
    else:
        out[out.index(target)] = value
    return out


def classify(code, stderr):
    if code == 2:
        return "refused" if stderr.strip() else "refused without a message"
    if code in (0, 1, 4):
        return "accepted"
    return "crash"


def fresh_case_dir(work, template):
    """A new directory holding copies of the template's files: no run sees what an earlier one wrote."""
    case = tempfile.mkdtemp(dir=work)
    subprocess.run(["cp", "-a", template + "/.", case], check=True)
    return case


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--locobench", default=os.path.join(ROOT, "build", "bench", "locobench"))
    parser.add_argument("--json", help="write every run's outcome to this file")
    args = parser.parse_args()
    locobench = os.path.abspath(args.locobench)
    work = tempfile.mkdtemp(prefix="locobench-sweep-")
    template = os.path.join(work, "template")
    os.mkdir(template)
    os.chdir(template)
    with open("tiny.json", "w") as f:
        json.dump(TINY_SUITE, f)
    os.mkdir("dir")
    os.symlink("tiny.json", "link")
    subprocess.run([locobench, "run", "tiny.json", "--out", "r0", "--quiet"], check=True, capture_output=True)
    runs = []
    for name, (good, targets) in COMMANDS.items():
        for target in targets:
            for value in BAD_VALUES:
                argv = substitute(good, target, value)
                case = fresh_case_dir(work, template)
                os.chdir(case)
                try:
                    done = subprocess.run([locobench] + [a.encode("latin-1") if "\xff" in a else a for a in argv],
                                          capture_output=True, timeout=30)
                    code, err = done.returncode, done.stderr.decode("utf-8", "replace")
                except subprocess.TimeoutExpired:
                    code, err = -999, "time-out"
                outcome = classify(code, err)
                os.chdir(work)
                subprocess.run(["rm", "-rf", case], check=True)
                runs.append({"command": name, "target": target, "value": repr(value)[:40], "exit": code,
                             "outcome": outcome, "stderr": err.strip().splitlines()[-1][:160] if err.strip() else ""})
                print(f"{outcome:9} {code:4}  {name} {target}={repr(value)[:30]}  {runs[-1]['stderr'][:100]}")
    tally = {}
    for r in runs:
        tally[r["outcome"]] = tally.get(r["outcome"], 0) + 1
    print(f"\n{len(runs)} runs: " + ", ".join(f"{n} {k}" for k, n in sorted(tally.items())))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"tally": tally, "runs": runs}, f, indent=1)
    subprocess.run(["rm", "-rf", work])
    return 1 if tally.get("crash", 0) else 0


if __name__ == "__main__":
    sys.exit(main())
