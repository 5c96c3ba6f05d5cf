// What results.json's context.inputs records about the files a run read, so that two runs can be told apart by
// their inputs and a result traced back to them: the suite file, each robot's URDF and robot.json, each neural
// policy's policy.json and ONNX graph (with SHA-256 digests), and each built-in policy's tuning file and the
// parameters it ran with per robot (the tuning merged with the suite's "params").
#pragma once

#include <nlohmann/json.hpp>

#include "bench/runner.h"
#include "bench/suite.h"

namespace locobench::bench {

// {"suite": {file, sha256}, "robots": [{name, spec, urdf, urdf_sha256, robot_json, robot_json_sha256}],
//  "policies": [{label, name, ...}]}: docs/results.md, "context.inputs".
nlohmann::json SuiteInputs(const Suite& suite, const SuiteResources& resources);

}  // namespace locobench::bench
