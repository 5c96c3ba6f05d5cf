// The URDF importer (robots/urdf_import.h) on arbitrary bytes. Seeds: robots/*/*.urdf and ../shared/urdf-corpus.
#include "common/error.h"
#include "fuzz_input.h"
#include "robots/urdf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = locobench::fuzz::WriteInput(data, size, "robot.urdf");
  try {
    locobench::robots::ImportUrdf(path, {}, /*load_visual_meshes=*/true, [](const std::string&) {});
  } catch (const locobench::InputError&) {
  }
  return 0;
}
