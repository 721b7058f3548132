"""Refuses an ONNX graph that Sentis 2.1 cannot import: an operator outside its list, opset > 15, or a
control-flow / recurrent op (GRU, RNN, Loop, If, Scan) even if a future list were to name it.

    python3 -m egomdm_train.opcheck Runtime/Models/egomdm_encoder.onnx Runtime/Models/egomdm_denoiser.onnx
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import Iterable, List, Set

import onnx

MAX_OPSET = 15
FORBIDDEN = {"GRU", "RNN", "LSTM", "Loop", "If", "Scan"}
DEFAULT_OPS_FILE = os.environ.get("EGOMDM_SENTIS_OPS", "/work/shared/sentis/supported-onnx-ops.txt")


def supported_ops(path: str = DEFAULT_OPS_FILE) -> Set[str]:
    with open(path, encoding="utf-8") as f:
        return {line.strip() for line in f if line.strip() and not line.startswith("#")}


def _nodes(graph: onnx.GraphProto) -> Iterable[onnx.NodeProto]:
    for node in graph.node:
        yield node
        for attr in node.attribute:  # subgraphs (If/Loop bodies) must be checked too
            if attr.type == onnx.AttributeProto.GRAPH:
                yield from _nodes(attr.g)
            for g in attr.graphs:
                yield from _nodes(g)


def check_model(model: onnx.ModelProto, allowed: Set[str] | None = None) -> List[str]:
    """Problems found (empty: the graph is fine)."""
    allowed = supported_ops() if allowed is None else allowed
    problems = []
    for imp in model.opset_import:
        if imp.domain in ("", "ai.onnx") and imp.version > MAX_OPSET:
            problems.append(f"opset {imp.version} > {MAX_OPSET}")
        elif imp.domain not in ("", "ai.onnx"):
            problems.append(f"custom operator domain '{imp.domain}'")
    seen = set()
    for node in _nodes(model.graph):
        op = node.op_type if node.domain in ("", "ai.onnx") else f"{node.domain}::{node.op_type}"
        if op in seen:
            continue
        seen.add(op)
        if op in FORBIDDEN:
            problems.append(f"forbidden operator {op} (node '{node.name}')")
        elif op not in allowed:
            problems.append(f"operator {op} not supported by Sentis (node '{node.name}')")
    return problems


def check_file(path: str, allowed: Set[str] | None = None) -> List[str]:
    return check_model(onnx.load(path), allowed)


def op_histogram(model: onnx.ModelProto) -> dict:
    hist: dict = {}
    for node in _nodes(model.graph):
        hist[node.op_type] = hist.get(node.op_type, 0) + 1
    return dict(sorted(hist.items()))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description="Check ONNX graphs against Sentis 2.1's operator list")
    p.add_argument("files", nargs="+")
    p.add_argument("--ops", default=DEFAULT_OPS_FILE, help="supported operator list, one a line")
    a = p.parse_args(argv)
    allowed = supported_ops(a.ops)
    bad = 0
    for path in a.files:
        model = onnx.load(path)
        problems = check_model(model, allowed)
        print(f"{path}: {'OK' if not problems else 'FAILED'} ops {op_histogram(model)}")
        for pr in problems:
            print(f"  - {pr}")
        bad += bool(problems)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
