"""Exports a trained run to the runtime's model folder and refreshes the golden vectors.

    python3 -m egomdm_train.export --run Training~/runs/<name> --out Runtime/Models
    python3 -m egomdm_train.export --random --out /tmp/tiny-model     # untrained, for runtime plumbing

Writes egomdm_encoder.onnx (cond, h -> ctx, h_out), egomdm_denoiser.onnx (x_t, t, ctx -> x0) at opset 15
with a dynamic batch, and egomdm.json (Documentation~/model.md); refuses graphs that Sentis cannot import
(opcheck.py). Then writes Tests/Golden/model.txt from the same weights (and, when those modules exist,
the signal and decode golden files) so the C# parity tests follow the shipped model.
"""
from __future__ import annotations

import argparse
import hashlib
import importlib
import inspect
import json
import os
import sys
from typing import Dict, Optional

import numpy as np
import onnx
import torch

from .atomic import atomic_open, atomic_path
from .config import ModelConfig, TrainConfig, load_config, resolve_path, to_dict
from .diffusion import T
from .golden_format import GOLDEN_DIR
from .model import COND_DIM, X_DIM, DenoiserGraph, EgoMDM, EncoderStepGraph, count_parameters
from .opcheck import check_model, op_histogram
from .sampling import DEFAULT_STEPS, load_checkpoint, model_from_checkpoint, resolve_checkpoint

OPSET = 15
FORMAT_VERSION = "1.0"
ENCODER_FILE = "egomdm_encoder.onnx"
DENOISER_FILE = "egomdm_denoiser.onnx"
MANIFEST_FILE = "egomdm.json"


def sha256_of(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _onnx_export(module: torch.nn.Module, args, path: str, inputs, outputs) -> None:
    kwargs = dict(input_names=list(inputs), output_names=list(outputs), opset_version=OPSET,
                  do_constant_folding=True, dynamic_axes={n: {0: "batch"} for n in list(inputs) + list(outputs)})
    if "dynamo" in inspect.signature(torch.onnx.export).parameters:
        kwargs["dynamo"] = False  # torch 2.x: the TorchScript exporter honours opset 15 and the names
    module.eval()
    with torch.no_grad(), atomic_path(path) as tmp:
        torch.onnx.export(module, args, tmp, **kwargs)


def _pin_widths(path: str, widths: Dict[str, int]) -> None:
    """Writes the known feature widths into the graph's declared input/output shapes (the exporter leaves
    the width symbolic after a Split), so a loader can validate them against egomdm.json."""
    g = onnx.load(path)
    for v in list(g.graph.input) + list(g.graph.output):
        if v.name in widths:
            dims = v.type.tensor_type.shape.dim
            if len(dims) == 2:
                dims[1].ClearField("dim_param")
                dims[1].dim_value = widths[v.name]
    with atomic_path(path) as tmp:
        onnx.save(g, tmp)


def _check_io(model: onnx.ModelProto, expected: Dict[str, int], kind: str, where: str) -> None:
    """Names and widths of a graph's inputs or outputs, and that the batch dimension is symbolic."""
    values = {v.name: v for v in (model.graph.input if kind == "input" else model.graph.output)}
    if set(values) != set(expected):
        raise RuntimeError(f"{where}: {kind}s {sorted(values)}, expected {sorted(expected)}")
    for name, width in expected.items():
        dims = values[name].type.tensor_type.shape.dim
        if len(dims) != 2 or dims[1].dim_value != width or not dims[0].dim_param:
            raise RuntimeError(f"{where}: {kind} '{name}' has shape {[d.dim_value or d.dim_param for d in dims]}, "
                               f"expected [batch, {width}]")


def _compare_onnxruntime(enc_path: str, den_path: str, model: EgoMDM) -> Optional[float]:
    """Max |ORT - torch| over a small batch, or None when onnxruntime is not installed."""
    try:
        import onnxruntime as ort  # optional: not installed on the training machine
    except ImportError:
        return None
    gen = torch.Generator().manual_seed(3)
    cond = torch.randn(3, COND_DIM, generator=gen)
    cond[:, 45:47] = torch.tensor([[1.0, 1.0], [0.0, 1.0], [1.0, 0.0]])
    h = torch.randn(3, model.hidden, generator=gen) * 0.3
    x_t = torch.randn(3, X_DIM, generator=gen)
    t = torch.tensor([[0.0], [399.0], [999.0]])
    with torch.no_grad():
        ctx, h_out = model.encoder_step(cond, h)
        x0 = model.denoise(x_t, t, ctx)
    so = ort.SessionOptions()
    so.intra_op_num_threads = 1
    enc = ort.InferenceSession(enc_path, so, providers=["CPUExecutionProvider"])
    den = ort.InferenceSession(den_path, so, providers=["CPUExecutionProvider"])
    o_ctx, o_h = enc.run(["ctx", "h_out"], {"cond": cond.numpy(), "h": h.numpy()})
    (o_x0,) = den.run(["x0"], {"x_t": x_t.numpy(), "t": t.numpy(), "ctx": ctx.numpy()})
    return float(max(np.abs(o_ctx - ctx.numpy()).max(), np.abs(o_h - h_out.numpy()).max(),
                     np.abs(o_x0 - x0.numpy()).max()))


def export_model(model: EgoMDM, out_dir: str, info: Optional[Dict] = None) -> Dict:
    """Writes both graphs and egomdm.json to ``out_dir``; returns the manifest (raises if a check fails)."""
    os.makedirs(out_dir, exist_ok=True)
    model = model.cpu().eval()
    enc_path, den_path = os.path.join(out_dir, ENCODER_FILE), os.path.join(out_dir, DENOISER_FILE)
    cond = torch.zeros(1, COND_DIM)
    cond[:, 45:47] = 1.0
    h = torch.zeros(1, model.hidden)
    _onnx_export(EncoderStepGraph(model), (cond, h), enc_path, ["cond", "h"], ["ctx", "h_out"])
    ctx = torch.zeros(1, model.ctx_dim)
    _onnx_export(DenoiserGraph(model), (torch.zeros(1, X_DIM), torch.zeros(1, 1), ctx), den_path,
                 ["x_t", "t", "ctx"], ["x0"])
    ops = {}
    _pin_widths(enc_path, {"cond": COND_DIM, "h": model.hidden, "ctx": model.ctx_dim, "h_out": model.hidden})
    _pin_widths(den_path, {"x_t": X_DIM, "t": 1, "ctx": model.ctx_dim, "x0": X_DIM})
    for path, ins, outs in ((enc_path, {"cond": COND_DIM, "h": model.hidden}, {"ctx": model.ctx_dim, "h_out": model.hidden}),
                            (den_path, {"x_t": X_DIM, "t": 1, "ctx": model.ctx_dim}, {"x0": X_DIM})):
        g = onnx.load(path)
        onnx.checker.check_model(g)
        problems = check_model(g)
        if problems:
            raise RuntimeError(f"{path}: not importable by Sentis: " + "; ".join(problems))
        _check_io(g, ins, "input", path)
        _check_io(g, outs, "output", path)
        ops[os.path.basename(path)] = op_histogram(g)
    manifest = {
        "format": "egomdm-model",
        "version": FORMAT_VERSION,
        "mode": model.mode,
        "cond_dim": COND_DIM,
        "x_dim": X_DIM,
        "hidden": model.hidden,
        "ctx_dim": model.ctx_dim,
        "fps": 60,
        "diffusion": {"schedule": "cosine", "steps": T, "prediction": "x0"},
        "default_sampling_steps": DEFAULT_STEPS,
        "opset": OPSET,
        "parameters": count_parameters(model),
        "x_mean": [float(v) for v in model.x_mean.numpy()],
        "x_std": [float(v) for v in model.x_std.numpy()],
        "files": {"encoder": {"name": ENCODER_FILE, "sha256": sha256_of(enc_path)},
                  "denoiser": {"name": DENOISER_FILE, "sha256": sha256_of(den_path)}},
        "operators": ops,
        "training": info or {},
    }
    with atomic_open(os.path.join(out_dir, MANIFEST_FILE), "w", encoding="utf-8", newline="\n") as f:
        json.dump(manifest, f, indent=1)
        f.write("\n")
    diff = _compare_onnxruntime(enc_path, den_path, model)
    if diff is not None and diff > 1e-4:
        raise RuntimeError(f"onnxruntime and torch differ by {diff:.2e} (> 1e-4): the exported graphs are wrong")
    manifest["ort_max_abs_diff"] = diff
    return manifest


def write_goldens(model: EgoMDM, golden_dir: str = GOLDEN_DIR) -> list:
    """model.txt from these weights; the schedule; the signal/decode files of the modules that exist."""
    from .golden_model import write_model_golden, write_schedule
    written = [write_schedule(golden_dir), write_model_golden(model, golden_dir)]
    for module in ("egomdm_train.golden_signals", "egomdm_train.golden_decode", "egomdm_train.golden_plant"):
        try:
            mod = importlib.import_module(module)
        except ImportError:
            continue
        result = mod.write(golden_dir)
        written.append(result if isinstance(result, str) else module)
    return written


def random_model(cfg: Optional[ModelConfig] = None, seed: int = 0) -> EgoMDM:
    """An untrained model with plausible normalisation, so runtime plumbing can be built before training ends."""
    torch.manual_seed(seed)
    cfg = cfg or ModelConfig()
    rng = np.random.default_rng(seed)
    cond_std = rng.uniform(0.2, 1.0, COND_DIM)
    cond_std[45:47] = 1.0
    cond_mean = rng.normal(0.0, 0.1, COND_DIM)
    cond_mean[45:47] = 0.0
    return EgoMDM(cfg, cond_mean, cond_std, rng.normal(0.0, 0.1, X_DIM), rng.uniform(0.05, 0.5, X_DIM)).eval()


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description="Export a run to ONNX (Sentis-compatible) + egomdm.json + golden vectors")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--run", help="Training~/runs/<name> (best.pt, else last.pt) or a checkpoint file")
    src.add_argument("--random", action="store_true", help="an untrained model (runtime plumbing, tests)")
    p.add_argument("--config", help="with --random: model sizes from this config (default: the defaults)")
    p.add_argument("--mode", choices=["diffusion", "regression"], help="with --random: override the mode")
    p.add_argument("--out", required=True, help="model folder, e.g. Runtime/Models")
    p.add_argument("--golden", default=GOLDEN_DIR, help="golden-vector folder (default Tests/Golden)")
    p.add_argument("--no-golden", action="store_true", help="do not touch the golden vectors")
    a = p.parse_args(argv)
    torch.set_num_threads(1)
    if a.random:
        cfg: TrainConfig = load_config(resolve_path(a.config) if a.config else None)
        if a.mode:
            cfg.model.mode = a.mode
        model = random_model(cfg.model)
        info = {"run": None, "note": "untrained random weights"}
    else:
        ckpt_path = resolve_checkpoint(resolve_path(a.run))
        ckpt = load_checkpoint(ckpt_path)
        model = model_from_checkpoint(ckpt)
        info = {"run": os.path.basename(os.path.dirname(ckpt_path)), "checkpoint": os.path.basename(ckpt_path),
                "steps": ckpt.get("step"), "elapsed_min": round(ckpt.get("elapsed_s", 0.0) / 60, 1),
                "best_val_proxy_cm": ckpt.get("best")}
    out = resolve_path(a.out)
    manifest = export_model(model, out, info)
    print(f"exported {manifest['mode']} model ({manifest['parameters']:,} parameters) to {out}")
    for name, ops in manifest["operators"].items():
        print(f"  {name}: opcheck OK, operators {ops}")
    diff = manifest["ort_max_abs_diff"]
    print("  onnxruntime not installed: graph vs torch comparison skipped (the C# parity test covers it)"
          if diff is None else f"  onnxruntime vs torch max |diff| {diff:.2e}")
    if not a.no_golden:
        for path in write_goldens(model, resolve_path(a.golden)):
            print(f"  golden: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
