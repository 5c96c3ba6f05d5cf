// The defects of the second hardening round (issue 37), one row each, run through the locobench command as a user
// meets them. Each row sets up its files in the test's own directory (a shell snippet, run there), runs one command
// and checks its exit code, a phrase of its message, and (where the defect was damage) that nothing was damaged.
// Every row failed before its fix; docs/commands.md "Outputs" and "Inputs" state the rules they check.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "shell.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using locobench::bench::testing::Shell;

struct Case {
  std::string name;
  std::string setup;  // shell, in the case's directory; $SRC is the source tree, `locobench` the command
  std::string args;   // locobench's arguments, in the case's directory
  int exit_code;
  std::string phrase;  // in what the command printed
  std::string after;   // shell that must succeed afterwards (nothing damaged); empty: no check
};

// `text` as one bash word.
std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// A two-episode suite of builtin:stand, 1 s each.
const std::string kTinySuite =
    R"(printf '{"schema_version": 1, "name": "tiny", "robots": ["go1"], "policies": ["builtin:stand"], )"
    R"("terrains": [{"type": "flat"}], "commands": [{"name": "still", "segments": [{"start_s": 0}]}], "seeds": 2, "episode_length_s": 1}' > tiny.json; )";

// A copy of the Go1 robot in ./go1 whose robot.json is edited by the Python expression EDIT on `r`.
std::string Go1With(const std::string& edit) {
  return "cp -r \"$SRC/robots/go1\" go1 && python3 -c 'import json; r = json.load(open(\"go1/robot.json\")); " + edit +
         "; json.dump(r, open(\"go1/robot.json\", \"w\"))'; ";
}

// A copy of the Go1 URDF as ./go1/go1.urdf with one text replacement (Python's str.replace, first match).
std::string Go1UrdfWith(const std::string& old_text, const std::string& new_text) {
  return "cp -r \"$SRC/robots/go1\" go1 && python3 -c 'p = \"go1/go1.urdf\"; s = open(p).read(); "
         "open(p, \"w\").write(s.replace(\"" +
         old_text + "\", \"" + new_text + "\", 1))'; ";
}

// A copy of the playground-go1 package in ./pkg whose ONNX has the first `old` bytes replaced by `new` (same length).
std::string PlaygroundWithOnnxBytes(const std::string& old_bytes, const std::string& new_bytes) {
  return "cp -r \"$SRC/policies/playground-go1\" pkg && python3 -c 'import glob; p = glob.glob(\"pkg/*.onnx\")[0]; "
         "b = open(p, \"rb\").read(); assert b" +
         old_bytes + " in b; open(p, \"wb\").write(b.replace(b" + old_bytes + ", b" + new_bytes + ", 1))'; ";
}

const std::string kRun = kTinySuite + "locobench run tiny.json --quiet --out r1 >/dev/null; ";
const std::string kUnstableGo1 = Go1With("r[\"pd_gains\"][\"kp\"] = 1e6");
const std::string kChain3000 =
    "python3 -c 'import sys; n = 3000; w = sys.stdout.write; w(\"<robot name=\\\"chain\\\">\"); "
    "[w(\"<link name=\\\"l%d\\\"><inertial><mass value=\\\"1\\\"/><inertia ixx=\\\"0.01\\\" ixy=\\\"0\\\" "
    "ixz=\\\"0\\\" iyy=\\\"0.01\\\" iyz=\\\"0\\\" izz=\\\"0.01\\\"/></inertial></link>\" % i) for i in range(n + 1)]; "
    "[w(\"<joint name=\\\"j%d\\\" type=\\\"revolute\\\"><parent link=\\\"l%d\\\"/><child link=\\\"l%d\\\"/>"
    "<axis xyz=\\\"0 1 0\\\"/><limit lower=\\\"-1\\\" upper=\\\"1\\\" effort=\\\"10\\\" velocity=\\\"10\\\"/>"
    "</joint>\" % (i, i, i + 1)) for i in range(n)]; w(\"</robot>\")' > chain.urdf; ";

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = {
      // 1. Outputs never replace or write through what is not a regular file.
      {"compare --json onto a symlink", (kRun + "echo keep > target.txt; ln -s target.txt link.json"),
       "compare r1 r1 --json link.json", 2, "exists and is a symbolic link",
       "test -L link.json && grep -q keep target.txt"},
      {"compare --junit onto /dev/null", kRun, "compare r1 r1 --junit /dev/null", 2, "exists and is a device",
       "test -c /dev/null"},
      {"terrain --json onto /dev/full", "", "terrain --type flat --json /dev/full", 2, "exists and is a device"},
      {"terrain --png onto a directory", "mkdir pic.png", "terrain --type flat --png pic.png", 2,
       "exists and is a directory"},
      // 2. Text that is not UTF-8 is refused before anything is written.
      {"--out not UTF-8", kTinySuite, "run tiny.json --out $'r\\xff'", 2, "is not valid UTF-8",
       "test -z \"$(ls -d r* 2>/dev/null)\""},
      {"suite path not UTF-8", (kTinySuite + "cp tiny.json $'s\\xff.json'"), "run $'s\\xff.json' --out r2", 2,
       "is not valid UTF-8", "test ! -e r2"},
      {"robot inspect --json of a path not UTF-8", "mkdir $'d\\xff' && cp -r \"$SRC/robots/go1\" $'d\\xff/go1'",
       "robot inspect $'d\\xff/go1/robot.json' --json", 2, "is not valid UTF-8"},
      {"policy inspect --json of a path not UTF-8", "ln -s \"$SRC/policies/go1-seed\" $'p\\xff'",
       "policy inspect $'p\\xff' --json", 2, "is not valid UTF-8"},
      {"a suite's policy reached by a symlink to a folder not UTF-8",
       "cp -r \"$SRC/policies/go1-seed\" $'p\\xff' && ln -s $'p\\xff' pol && "
       "printf '{\"schema_version\": 1, \"name\": \"t\", \"robots\": [\"go1\"], \"policies\": [\"pol\"], "
       "\"terrains\": [{\"type\": \"flat\"}], \"commands\": [{\"name\": \"still\", \"segments\": [{\"start_s\": 0}]}], "
       "\"seeds\": 1, \"episode_length_s\": 1}' > t.json",
       "run t.json --out r3", 4, "model.onnx (the file's resolved path): is not valid UTF-8",
       "python3 -c 'import json; e = json.load(open(\"r3/results.json\"))[\"episodes\"]; "
       "assert e[0][\"status\"] == \"error\" and \"UTF-8\" in e[0][\"message\"]'"},
      {"ONNX op_type not UTF-8", PlaygroundWithOnnxBytes("\"\\x22\\x04Tanh\"", "\"\\x22\\x04T\\xffnh\""),
       "policy inspect pkg --json", 2, "op_type: is not valid UTF-8"},
      // 3. Checkpoints: lengths bounded by the file, a checksum over each section.
      {"checkpoint with a flipped bit",
       "mkdir -p out && python3 -c 'b = bytearray(open(\"'\"$SRC\"'/fuzz/corpus/checkpoint/small-v4.lbtrain\", "
       "\"rb\").read()); b[40] ^= 4; open(\"out/checkpoint.lbtrain\", \"wb\").write(b)'",
       "train \"$SRC/train/configs/go1_seed.json\" --out out --resume", 2, "parameters: checksum mismatch"},
      {"checkpoint with a section name of 0xFFFFFFF0 bytes",
       "mkdir -p out && python3 -c 'b = bytearray(open(\"'\"$SRC\"'/fuzz/corpus/checkpoint/small-v4.lbtrain\", "
       "\"rb\").read()); b[12:16] = bytes([0xf0, 0xff, 0xff, 0xff]); open(\"out/checkpoint.lbtrain\", "
       "\"wb\").write(b)'",
       "train \"$SRC/train/configs/go1_seed.json\" --out out --resume", 2, "a section name of 4294967280 bytes"},
      // 4. train locks its --out as run does.
      {"train into a directory another process holds",
       "mkdir -p busy && (flock -n busy/.lock -c 'sleep 20' >/dev/null 2>&1 &) && sleep 0.5",
       "train \"$SRC/train/configs/go1_seed.json\" --out busy --iterations 1", 2, "is in use by another locobench run"},
      // 5. Slurm scripts: no control characters, Slurm's syntax.
      {"slurm --partition with a newline", "", "slurm smoke --shards 2 --out s --partition $'gpu\\nhostname'", 2,
       "holds a control character", "test ! -e s/slurm/shards.sbatch"},
      {"slurm --partition with a space", "", "slurm smoke --shards 2 --out s --partition 'a b'", 2,
       "is not a Slurm partition name"},
      {"slurm --time not in Slurm's format", "", "slurm smoke --shards 2 --out s --time 1h", 2,
       "is not in Slurm's time format"},
      {"slurm --shards 0", "", "slurm smoke --shards 0 --out s", 2, "Value 0 not in range 1 to 100000"},
      // 6. --out never deletes what a run did not write, nor writes among the sources.
      {"--out on a directory with someone's results.json",
       (kTinySuite + "mkdir mine && echo precious > mine/results.json && mkdir mine/plots && "
                     "echo png > mine/plots/a.png"),
       "run tiny.json --out mine", 2, "is not a locobench results directory",
       "grep -q precious mine/results.json && test -f mine/plots/a.png"},
      {"--out inside the project's tree", kTinySuite, "run tiny.json --out \"$SRC/suites/out\"", 2,
       "is inside the project's tree", "test ! -e \"$SRC/suites/out\""},
      // 7. Terrain parameters are checked where they are read.
      {"noise_step_m = 1e-300", "", "terrain --type random_uniform --param noise_step_m=1e-300", 2,
       "noise_step_m: must be in [1e-04, 1], got 1e-300"},
      {"downsample_m = 1e-9", "", "terrain --type random_uniform --param downsample_m=1e-9", 2,
       "must be at least one cell"},
      {"vertical_quantum_m = 1e-300", "", "terrain --type pyramid_stairs_up --param vertical_quantum_m=1e-300", 2,
       "must be 0 (no rounding) or at least"},
      {"a suite with downsample_m = 1e-9",
       "printf '{\"schema_version\": 1, \"name\": \"t\", \"robots\": [\"go1\"], \"policies\": [\"builtin:stand\"], "
       "\"terrains\": [{\"type\": \"random_uniform\", \"params\": {\"downsample_m\": 1e-9}}], \"commands\": "
       "[{\"name\": \"still\", \"segments\": [{\"start_s\": 0}]}], \"seeds\": 1, "
       "\"episode_length_s\": 1}' > t.json",
       "run t.json --out r4", 2, "must be at least one cell", "test ! -e r4/journal.jsonl"},
      {"terrain --seed -1", "", "terrain --type flat --seed -1", 2, "must be a non-negative integer"},
      // 8. Robots within physical bounds; feet distinct leaves of the legs; a joint limit.
      {"trunk mass 1e308", Go1UrdfWith("<mass value=\\\"5.56\\\"/>", "<mass value=\\\"1e308\\\"/>"),
       "robot inspect go1/robot.json", 2, "inertial.mass: must be at most 10000 kg"},
      {"a joint origin 1e308 m away", Go1UrdfWith("xyz=\\\"0.1881 -0.04675 0\\\"", "xyz=\\\"1e308 -0.04675 0\\\""),
       "robot inspect go1/robot.json", 2, "m from its parent; the bound is 100 m"},
      {"foot_links repeating a link", Go1With("r[\"foot_links\"][1] = r[\"foot_links\"][0]"),
       "robot inspect go1/robot.json", 2, "foot_links[1]: repeats foot_links[0]"},
      {"a foot on the trunk", Go1With("r[\"foot_links\"][0] = \"trunk\""), "robot inspect go1/robot.json", 2,
       "is on the trunk's body"},
      {"a 3000-joint chain", kChain3000, "robot inspect chain.urdf", 2, "movable joints; the limit is 256"},
      // 9. Gains past the stability limit are named, not read as falls.
      {"robot stand with kp 1e6", kUnstableGo1, "robot stand go1/robot.json --seconds 1", 1,
       "verdict: "
       "UNSTABLE"},
      {"a run with kp 1e6 flags its episodes",
       (kUnstableGo1 + "printf '{\"schema_version\": 1, \"name\": \"t\", \"robots\": [\"go1/robot.json\"], "
                       "\"policies\": [\"builtin:stand\"], \"terrains\": [{\"type\": \"flat\"}], \"commands\": "
                       "[{\"name\": \"still\", \"segments\": [{\"start_s\": 0}]}], \"seeds\": 1, "
                       "\"episode_length_s\": 1}' > t.json"),
       "run t.json --out r5 --quiet", 0, "episodes", "grep -q unstable_pd_gains_ratio r5/results.json"},
      // 10. JSON: keys once, integers whole.
      {"a suite repeating a key",
       "printf '{\"schema_version\": 1, \"name\": \"t\", \"name\": \"u\", \"robots\": [\"go1\"], \"policies\": "
       "[\"builtin:stand\"], \"terrains\": [{\"type\": \"flat\"}], \"commands\": [{\"name\": \"still\", \"segments\": "
       "[{\"start_s\": 0}]}], \"seeds\": 1}' > t.json",
       "run t.json --out r6", 2, "repeats the key \"name\""},
      {"seeds.count 2.7",
       "printf '{\"schema_version\": 1, \"name\": \"t\", \"robots\": [\"go1\"], \"policies\": [\"builtin:stand\"], "
       "\"terrains\": [{\"type\": \"flat\"}], \"commands\": [{\"name\": \"still\", \"segments\": [{\"start_s\": 0}]}], "
       "\"seeds\": {\"count\": 2.7}}' > t.json",
       "run t.json --out r7", 2, "seeds.count: must be an integer"},
      {"seeds.first 0.5",
       "printf '{\"schema_version\": 1, \"name\": \"t\", \"robots\": [\"go1\"], \"policies\": [\"builtin:stand\"], "
       "\"terrains\": [{\"type\": \"flat\"}], \"commands\": [{\"name\": \"still\", \"segments\": [{\"start_s\": 0}]}], "
       "\"seeds\": {\"first\": 0.5, \"count\": 2}}' > t.json",
       "run t.json --out r8", 2, "seeds.first: must be an integer"},
      // 11. A package's files stay inside it; --jobs 0 means all cores for train as for run.
      {"model.onnx outside the package",
       "cp -r \"$SRC/policies/go1-seed\" pkg && python3 -c 'import json; p = json.load(open(\"pkg/policy.json\")); "
       "p[\"model\"][\"onnx\"] = \"../../../../../../../../etc/passwd\"; json.dump(p, open(\"pkg/policy.json\", "
       "\"w\"))'",
       "policy inspect pkg", 2, "is outside the package folder"},
      {"train --jobs 0", "", "train no-such-config.json --jobs 0", 2, "no-such-config.json"},
      // fuzz_suite found a policy name longer than a file name may be: std::filesystem threw (exit 3 in a fuzzer,
      // "filesystem error" from the command line); kept as fuzz/corpus/suite/policy-name-too-long.json.
      {"a policy name of 300 characters",
       "python3 -c 'import json; json.dump({\"schema_version\": 1, \"name\": \"t\", \"robots\": [\"go1\"], "
       "\"policies\": [\"p\" * 300], \"terrains\": [{\"type\": \"flat\"}], \"commands\": [{\"name\": \"s\", "
       "\"segments\": [{\"start_s\": 0}]}], \"seeds\": 1}, open(\"t.json\", \"w\"))'",
       "run t.json --out r9", 2, "t.json: policies[0]: cannot look up", "test ! -e r9/journal.jsonl"},
      // The sweep (scripts/bad_input_sweep.py) found CLI11 reading an empty value as the option's default.
      {"an empty --difficulty", "", "terrain --type flat --difficulty ''", 2, "gives an empty value"},
      {"an empty --length=", "", "terrain --type flat --length=", 2, "gives an empty value"},
  };
  return cases;
}

class HardeningTest : public ::testing::TestWithParam<size_t> {};

TEST_P(HardeningTest, IsRefusedAndDamagesNothing) {
  const Case& c = Cases()[GetParam()];
  const fs::path dir = locobench::testing::UniqueTempDir("hardening");
  const std::string cd = "cd '" + dir.string() + "' && export SRC='" + LOCOBENCH_SOURCE_DIR + "' && locobench() { '" +
                         LOCOBENCH_CLI + "' \"$@\"; } && ";
  if (!c.setup.empty()) {
    const auto setup = Shell("bash -c " + Quote(cd + c.setup));
    ASSERT_EQ(setup.exit_code, 0) << c.name << ": setup failed:\n" << setup.output;
  }
  const auto result = Shell("bash -c " + Quote(cd + "locobench " + c.args));
  EXPECT_EQ(result.exit_code, c.exit_code) << c.name << ":\n" << result.output;
  EXPECT_NE(result.output.find(c.phrase), std::string::npos) << c.name << ": no '" << c.phrase << "' in\n"
                                                             << result.output;
  EXPECT_EQ(result.output.find("internal error"), std::string::npos) << c.name << ":\n" << result.output;
  if (!c.after.empty()) {
    const auto after = Shell("bash -c " + Quote(cd + c.after));
    EXPECT_EQ(after.exit_code, 0) << c.name << ": damaged (" << c.after << ")\n" << after.output;
  }
}

INSTANTIATE_TEST_SUITE_P(Issue37, HardeningTest, ::testing::Range<size_t>(0, Cases().size()),
                         [](const ::testing::TestParamInfo<size_t>& info) {
                           std::string name = Cases()[info.param].name;
                           for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return std::to_string(info.param) + "_" + name;
                         });

}  // namespace
