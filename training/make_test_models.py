"""Writes the tiny malformed ONNX models the Rust error tests load
(crates/cnrrt-predict/tests/models/), and one well-formed four-channel model that shows what
the predictor feeds the network. Each is a single operator, a few hundred bytes.

    .venv/bin/python training/make_test_models.py
"""

from pathlib import Path

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

OUT = Path(__file__).resolve().parent.parent / "crates/cnrrt-predict/tests/models"


def conv_model(name, in_shape, cin, cout, out_shape, extra=None):
    w = numpy_helper.from_array(np.full((cout, cin, 1, 1), 0.1, dtype=np.float32), "w")
    nodes = [helper.make_node("Conv", ["input", "w"], ["conv"])]
    last = "conv"
    for op, attrs in extra or []:
        nodes.append(helper.make_node(op, [last], [op.lower()], **attrs))
        last = op.lower()
    nodes.append(helper.make_node("Sigmoid", [last], ["masks"]))
    graph = helper.make_graph(
        nodes,
        name,
        [helper.make_tensor_value_info("input", TensorProto.FLOAT, in_shape)],
        [helper.make_tensor_value_info("masks", TensorProto.FLOAT, out_shape)],
        [w],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    onnx.checker.check_model(model)
    onnx.save(model, OUT / f"{name}.onnx")


def selector_model(name, cin, picks):
    """A 1x1 convolution that copies input channel picks[k] to output channel k exactly (no
    sigmoid): the Rust test reads back what the predictor fed the model."""
    w = np.zeros((len(picks), cin, 1, 1), dtype=np.float32)
    for k, i in enumerate(picks):
        w[k, i, 0, 0] = 1.0
    graph = helper.make_graph(
        [helper.make_node("Conv", ["input", "w"], ["masks"])],
        name,
        [helper.make_tensor_value_info("input", TensorProto.FLOAT, ["N", cin, "H", "W"])],
        [helper.make_tensor_value_info("masks", TensorProto.FLOAT, ["N", len(picks), "H", "W"])],
        [numpy_helper.from_array(w, "w")],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    onnx.checker.check_model(model)
    onnx.save(model, OUT / f"{name}.onnx")


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    # A valid model with symbolic batch and size: the predictor runs it at 1x3x224x224 and,
    # for larger maps, at other frame sizes.
    conv_model("symbolic_input", ["N", 3, "H", "W"], 3, 2, ["N", 2, "H", "W"])
    # A valid model fixed at 224: the predictor squashes larger maps into it.
    conv_model("fixed_size", [1, 3, 224, 224], 3, 2, [1, 2, 224, 224])
    conv_model("one_input_channel", [1, 1, 224, 224], 1, 2, [1, 2, 224, 224])
    conv_model("three_output_channels", [1, 3, 224, 224], 3, 3, [1, 3, 224, 224])
    conv_model("wrong_input_size", [1, 3, 128, 128], 3, 2, [1, 2, 128, 128])
    conv_model(
        "half_size_output", [1, 3, 224, 224], 3, 2, [1, 2, 112, 112],
        extra=[("MaxPool", {"kernel_shape": [2, 2], "strides": [2, 2]})],
    )
    # A four-channel model (the walk encoding) that returns the walk channel as its waypoint
    # region and the free channel as its path region.
    selector_model("walk_selector", 4, [3, 0])
    # A five-channel model (the octile walk encoding) that returns the octile walk channel as
    # its waypoint region and the 4-connected walk channel as its path region.
    selector_model("octile_selector", 5, [4, 3])
    print(f"wrote {sorted(p.name for p in OUT.glob('*.onnx'))}")


if __name__ == "__main__":
    main()
