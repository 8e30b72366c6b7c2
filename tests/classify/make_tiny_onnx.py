#!/usr/bin/env python3
"""Writes a tiny ImageNet-style feature network (ONNX) for the --cnn tests:
input N x 3 x 32 x 32 -> Conv 3x3 (8 filters, stride 2) -> ReLU -> GlobalAveragePool ->
Flatten -> N x 8 features. Weights are fixed (seeded) so runs are reproducible.
Usage: make_tiny_onnx.py OUT.onnx  (needs Debian's python3-onnx and python3-numpy)"""
import sys
import numpy as np
import onnx
from onnx import helper, TensorProto, numpy_helper

rng = np.random.default_rng(7)
w = rng.normal(0, 0.5, size=(8, 3, 3, 3)).astype(np.float32)
b = rng.normal(0, 0.1, size=(8,)).astype(np.float32)
nodes = [
    helper.make_node("Conv", ["input", "w", "b"], ["conv"], kernel_shape=[3, 3], strides=[2, 2], pads=[1, 1, 1, 1]),
    helper.make_node("Relu", ["conv"], ["relu"]),
    helper.make_node("GlobalAveragePool", ["relu"], ["pool"]),
    helper.make_node("Flatten", ["pool"], ["features"], axis=1),
]
graph = helper.make_graph(
    nodes, "tiny_features",
    [helper.make_tensor_value_info("input", TensorProto.FLOAT, ["N", 3, 32, 32])],
    [helper.make_tensor_value_info("features", TensorProto.FLOAT, ["N", 8])],
    initializer=[numpy_helper.from_array(w, "w"), numpy_helper.from_array(b, "b")])
model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)], producer_name="heatcover-tests")
model.ir_version = 6
onnx.checker.check_model(model)
onnx.save(model, sys.argv[1])
