// robot.json (robots/robot_loader.h) on arbitrary bytes, beside copies of the shipped URDFs so that a robot.json
// naming go1.urdf or ask1.urdf loads its robot. Seeds: robots/*/robot.json.
#include <filesystem>

#include "common/error.h"
#include "fuzz_input.h"
#include "robots/robot_loader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  namespace fs = std::filesystem;
  for (const char* robot : {"go1", "ask1"}) {
    const fs::path urdf = fs::path(LOCOBENCH_SOURCE_DIR) / "robots" / robot / (std::string(robot) + ".urdf");
    fs::copy_file(urdf, locobench::fuzz::WorkDir() / urdf.filename(), fs::copy_options::overwrite_existing);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = locobench::fuzz::WriteInput(data, size, "robot.json");
  locobench::robots::LoadOptions options;
  options.load_visual_meshes = false;
  options.warn = [](const std::string&) {};
  try {
    locobench::robots::LoadRobot(path, options);
  } catch (const locobench::InputError&) {
  }
  return 0;
}
