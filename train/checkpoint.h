// The whole training state in one small binary file, written atomically (temporary file + rename) so that a run
// stopped at any moment resumes from the last complete checkpoint, bit for bit.
//
// Format (docs/training.md, "Checkpoints"), little-endian: the 8 bytes "LBTRAIN\n", u32 schema version (2), then
// named sections in a fixed order, each u32 name length, name, u8 type (1 float32 array, 2 float64, 3 int64, 4 bytes),
// u64 element count, the elements. Sections: parameters, adam_m, adam_v (float32, one per parameter), adam_steps,
// adam_segment_begin and adam_segment_steps (int64 arrays: Adam's t per parameter range; version 1 files lack them and
// read as one t = adam_steps for all), learning_rate, iteration, samples, actor_average (float32, DAgger's moving
// average of the actor group, empty without one; versions 1 and 2 lack it), rng (the learner's generator, as text),
// generators (the caller's generators: a count, then one bytes section each), caller_state (opaque bytes: curriculum,
// environment counters). No rollout data.
#pragma once

#include <string>
#include <vector>

#include "common/random.h"
#include "train/training_state.h"

namespace locobench::train {

// 2: Adam's step counts per parameter range; 3: the actor average; 4: a CRC-32 after each section. Versions 1 to 3
// are read too (without checksums).
inline constexpr int kCheckpointSchemaVersion = 4;

struct Checkpoint {
  TrainingState state;
  std::vector<Rng> generators;  // the environments' generators, in the caller's order
  std::string caller_state;               // the caller's own state, opaque here
};

// Throws InputError(path, "", ...) when the file cannot be written.
void WriteCheckpoint(const std::string& path, const Checkpoint& checkpoint);
// Throws InputError(path, section, what is wrong) for a missing, truncated, foreign or newer file.
Checkpoint ReadCheckpoint(const std::string& path);

}  // namespace locobench::train
