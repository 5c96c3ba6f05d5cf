#!/usr/bin/python3
"""Makes the ONNX fixtures and reference outputs in tests/policies/data/ (run with Debian's python3: python3-torch,
python3-onnx, python3-numpy). The C++ tests only read the files this writes; they never need torch.

Fixtures (all rsl_rl-style: input `obs` [1, N] -> output `actions` [1, 12]):
  rsl_mlp_opset11.onnx, rsl_mlp_opset17.onnx  an actor MLP [128, 64, 32] with ELU and rsl_rl's empirical normaliser
                                              (x - mean) / (std + 0.01) baked in, exported by torch.onnx.export.
  ops_mix_opset13.onnx                        a small graph that makes the exporter emit the other operators an MLP
                                              policy may contain (MatMul, Relu, Tanh, Sigmoid, Div, Slice, Concat,
                                              Split, Clip, Reshape, Flatten, Constant).
  *.ref.json                                  100 random inputs and torch's float32 outputs for them.
  playground_go1.ref.json                     100 random inputs and outputs of the MuJoCo Playground Go1 policy
                                              (../shared/external-policies/playground-go1/go1_policy.onnx), computed by an
                                              independent float64 numpy re-implementation of its graph (weights read
                                              with python3-onnx; onnx 1.12 has no reference evaluator).
Everything is seeded: running it again gives the same weights and references.
"""
import json
import os
import sys

import numpy as np
import onnx
import onnx.numpy_helper
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "policies", "data")
SHARED = os.path.join(HERE, "..", "..", "shared")
NUM_SAMPLES = 100


class EmpiricalNormalizer(torch.nn.Module):
    """rsl_rl's normaliser at inference: (x - mean) / (std + eps), eps = 1e-2."""

    def __init__(self, mean, std):
        super().__init__()
        self.register_buffer("mean", mean)
        self.register_buffer("std", std)
        self.eps = 1e-2

    def forward(self, x):
        return (x - self.mean) / (self.std + self.eps)


class RslActor(torch.nn.Module):
    def __init__(self, num_obs, num_actions, hidden, generator):
        super().__init__()
        mean = torch.randn(num_obs, generator=generator) * 0.5
        std = torch.rand(num_obs, generator=generator) * 2.0 + 0.05
        self.normalizer = EmpiricalNormalizer(mean, std)
        layers = []
        width = num_obs
        for h in hidden:
            layers += [torch.nn.Linear(width, h), torch.nn.ELU()]
            width = h
        layers.append(torch.nn.Linear(width, num_actions))
        self.actor = torch.nn.Sequential(*layers)

    def forward(self, obs):
        return self.actor(self.normalizer(obs))


class OpsMix(torch.nn.Module):
    """Not a policy: a graph whose export contains the less common operators of MLP policies."""

    def __init__(self, generator):
        super().__init__()
        self.a = torch.nn.Linear(20, 16)
        self.b = torch.nn.Linear(14, 12)
        self.w = torch.nn.Parameter(torch.randn(10, 8, generator=generator) * 0.3)

    def forward(self, obs):
        head = obs[:, 0:10]                           # Slice
        tail = obs[:, 10:30]
        m = torch.relu(torch.matmul(head, self.w))    # MatMul, Relu
        s = torch.sigmoid(self.a(tail))               # Gemm, Sigmoid
        u, v = torch.split(s, [6, 10], dim=1)         # Split
        x = torch.cat([m, u / (v[:, 0:6] + 2.0)], 1)  # Concat, Div, Add
        x = torch.reshape(x, (1, 2, 7))               # Reshape
        x = torch.flatten(x, 1)                       # Flatten
        x = torch.clamp(x, -0.8, 0.9)                 # Clip
        return torch.tanh(self.b(x))                  # Tanh


def save_reference(path, inputs, outputs, source):
    with open(path, "w") as f:
        json.dump({"source": source,
                   "inputs": [[float(v) for v in row] for row in inputs],
                   "outputs": [[float(v) for v in row] for row in outputs]}, f)
        f.write("\n")


def export_torch(module, num_obs, name, opset, seed):
    module.eval()
    path = os.path.join(DATA, name + ".onnx")
    dummy = torch.zeros(1, num_obs)
    torch.onnx.export(module, dummy, path, input_names=["obs"], output_names=["actions"], opset_version=opset)
    generator = torch.Generator().manual_seed(seed)
    inputs = torch.randn(NUM_SAMPLES, num_obs, generator=generator) * 1.5
    with torch.no_grad():
        outputs = torch.cat([module(inputs[i:i + 1]) for i in range(NUM_SAMPLES)])
    save_reference(os.path.join(DATA, name + ".ref.json"), inputs.numpy(), outputs.numpy(),
                   "torch %s float32, torch.onnx.export opset %d" % (torch.__version__, opset))
    print(name, [n.op_type for n in onnx.load(path).graph.node])


def playground_reference():
    """float64 numpy evaluation of the Playground graph: Sub, Mul, 4 x (Gemm, swish), Split, Tanh."""
    path = os.path.join(SHARED, "external-policies", "playground-go1", "go1_policy.onnx")
    if not os.path.exists(path):
        print("skipping the Playground reference: %s is missing" % path)
        return
    graph = onnx.load(path).graph
    values = {t.name: onnx.numpy_helper.to_array(t).astype(np.float64) for t in graph.initializer}

    def run(x):
        values["obs"] = x
        for node in graph.node:
            ins = [values[i] for i in node.input]
            attrs = {a.name: onnx.helper.get_attribute_value(a) for a in node.attribute}
            if node.op_type == "Sub":
                out = [ins[0] - ins[1]]
            elif node.op_type == "Mul":
                out = [ins[0] * ins[1]]
            elif node.op_type == "Gemm":
                assert attrs.get("transA", 0) == 0 and attrs.get("transB", 0) == 0
                out = [ins[0] @ ins[1] + ins[2]]
            elif node.op_type == "Sigmoid":
                out = [1.0 / (1.0 + np.exp(-ins[0]))]
            elif node.op_type == "Split":
                out = np.split(ins[0], len(node.output), axis=attrs.get("axis", 0))
            elif node.op_type == "Tanh":
                out = [np.tanh(ins[0])]
            else:
                sys.exit("unexpected operator " + node.op_type)
            values.update(zip(node.output, out))
        return values[graph.output[0].name]

    rng = np.random.default_rng(48)
    # Observation-like magnitudes: velocities, gyro, gravity, joint offsets, joint velocities, last action, command.
    scale = np.array([1.0] * 3 + [2.0] * 3 + [0.5] * 3 + [0.5] * 12 + [5.0] * 12 + [1.0] * 12 + [1.0] * 3)
    inputs = (rng.standard_normal((NUM_SAMPLES, 48)) * scale).astype(np.float32)
    outputs = np.concatenate([run(inputs[i:i + 1].astype(np.float64)) for i in range(NUM_SAMPLES)])
    save_reference(os.path.join(DATA, "playground_go1.ref.json"), inputs, outputs,
                   "float64 numpy re-implementation of go1_policy.onnx, weights via onnx %s" % onnx.__version__)


def main():
    os.makedirs(DATA, exist_ok=True)
    torch.manual_seed(0)
    for opset, seed in ((11, 11), (17, 17)):
        generator = torch.Generator().manual_seed(seed)
        torch.manual_seed(seed)  # Linear layers initialise from the global torch generator
        export_torch(RslActor(45, 12, [128, 64, 32], generator), 45, "rsl_mlp_opset%d" % opset, opset, 1000 + seed)
    generator = torch.Generator().manual_seed(13)
    torch.manual_seed(13)
    export_torch(OpsMix(generator), 30, "ops_mix_opset13", 13, 1013)
    playground_reference()


if __name__ == "__main__":
    main()
