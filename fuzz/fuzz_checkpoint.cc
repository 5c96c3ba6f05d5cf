// The training checkpoint reader (train/checkpoint.h, `train --resume`) on arbitrary bytes: every length bounded by the
// file before anything is allocated, every section's checksum checked. Seeds: fuzz/corpus/checkpoint (a small
// checkpoint of each schema version, written by scripts/make_checkpoint_seeds.py).
#include "common/error.h"
#include "fuzz/fuzz_input.h"
#include "train/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = locobench::fuzz::WriteInput(data, size, "checkpoint.lbtrain");
  try {
    locobench::train::ReadCheckpoint(path);
  } catch (const locobench::InputError&) {
  }
  return 0;
}
