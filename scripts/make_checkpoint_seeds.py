#!/usr/bin/env python3
"""Writes small training checkpoints (docs/training.md "Checkpoints") as fuzz seeds: fuzz/corpus/checkpoint/.

One file per schema version (3: no checksums; 4: a CRC-32 after each section), of a model with 8 parameters, one Adam
segment and two environment generators. tests/train/export_checkpoint_test.cc reads them back, so this writer and the
C++ reader cannot drift apart.
usage: scripts/make_checkpoint_seeds.py [OUT_DIR]
"""
import os
import struct
import sys
import zlib

FLOAT32, FLOAT64, INT64, BYTES = 1, 2, 3, 4


def mt19937_64_state(seed):
    """std::mt19937_64 seeded with `seed`, in the standard text form (312 words, then the index)."""
    mask = (1 << 64) - 1
    words = [seed & mask]
    for i in range(1, 312):
        words.append((6364136223846793005 * (words[-1] ^ (words[-1] >> 62)) + i) & mask)
    return " ".join(str(w) for w in words) + " 312"


def section(name, kind, count, payload, checksum):
    body = struct.pack("<I", len(name)) + name.encode() + struct.pack("<BQ", kind, count) + payload
    return body + (struct.pack("<I", zlib.crc32(body)) if checksum else b"")


def checkpoint(version):
    checksum = version >= 4
    n = 8
    floats = lambda values: struct.pack("<%df" % len(values), *values)
    ints = lambda values: struct.pack("<%dq" % len(values), *values)
    parts = [b"LBTRAIN\n", struct.pack("<I", version)]
    add = lambda name, kind, count, payload: parts.append(section(name, kind, count, payload, checksum))
    add("parameters", FLOAT32, n, floats([0.1 * i for i in range(n)]))
    add("adam_m", FLOAT32, n, floats([0.0] * n))
    add("adam_v", FLOAT32, n, floats([0.0] * n))
    add("adam_steps", INT64, 1, ints([3]))
    add("adam_segment_begin", INT64, 1, ints([0]))
    add("adam_segment_steps", INT64, 1, ints([3]))
    add("learning_rate", FLOAT64, 1, struct.pack("<d", 1e-3))
    add("iteration", INT64, 1, ints([3]))
    add("samples", INT64, 1, ints([96]))
    add("actor_average", FLOAT32, 0, b"")
    rng = mt19937_64_state(1).encode()
    add("rng", BYTES, len(rng), rng)
    add("generators", INT64, 1, ints([2]))
    for seed in (2, 3):
        g = mt19937_64_state(seed).encode()
        add("generator", BYTES, len(g), g)
    caller = b'{"wall_time_s": 1.5}'
    add("caller_state", BYTES, len(caller), caller)
    return b"".join(parts)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "fuzz", "corpus", "checkpoint")
    os.makedirs(out, exist_ok=True)
    for version in (3, 4):
        with open(os.path.join(out, "small-v%d.lbtrain" % version), "wb") as f:
            f.write(checkpoint(version))


if __name__ == "__main__":
    main()
