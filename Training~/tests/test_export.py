import hashlib
import json
import os

import numpy as np
import onnx
import pytest
import torch
from onnx import helper, numpy_helper, TensorProto

from egomdm_train.config import ModelConfig
from egomdm_train.export import export_model, random_model
from egomdm_train.golden_format import read_golden
from egomdm_train.golden_model import write_model_golden
from egomdm_train.opcheck import check_model, supported_ops
from egomdm_train.sampling import predict_sequence

torch.set_num_threads(1)
TINY = ModelConfig(emb_rest=16, emb_pos=8, emb_body=8, hidden=24, width=32, blocks=1, temb=16, temb_hidden=16)


def _attr(node, name, default=None):
    for a in node.attribute:
        if a.name == name:
            return helper.get_attribute_value(a)
    return default


def run_onnx(model: onnx.ModelProto, feeds: dict) -> dict:
    """A small numpy interpreter for the operators the exporter emits: an independent check of the graphs
    (onnxruntime is not installed here), float32 throughout like a runtime."""
    env = {i.name: numpy_helper.to_array(i) for i in model.graph.initializer}
    env.update(feeds)
    for n in model.graph.node:
        x = [env[i] if i else None for i in n.input]
        op = n.op_type
        if op == "Constant":
            y = numpy_helper.to_array(_attr(n, "value"))
        elif op in ("Add", "Sub", "Mul", "Div", "Pow"):
            y = {"Add": np.add, "Sub": np.subtract, "Mul": np.multiply, "Div": np.divide, "Pow": np.power}[op](x[0], x[1])
        elif op == "Gemm":
            a, b = x[0], x[1]
            a = a.T if _attr(n, "transA", 0) else a
            b = b.T if _attr(n, "transB", 0) else b
            y = _attr(n, "alpha", 1.0) * (a @ b) + (_attr(n, "beta", 1.0) * x[2] if len(x) > 2 else 0)
        elif op == "MatMul":
            y = x[0] @ x[1]
        elif op == "Sigmoid":
            y = 1.0 / (1.0 + np.exp(-x[0]))
        elif op in ("Tanh", "Sin", "Cos", "Sqrt", "Exp"):
            y = getattr(np, op.lower())(x[0])
        elif op == "Clip":
            lo = x[1] if len(x) > 1 and x[1] is not None else -np.inf
            hi = x[2] if len(x) > 2 and x[2] is not None else np.inf
            y = np.clip(x[0], lo, hi)
        elif op == "Identity":
            y = x[0]
        elif op == "Shape":
            y = np.array(x[0].shape, dtype=np.int64)
        elif op == "Gather":
            y = np.take(x[0], x[1].astype(np.int64), axis=_attr(n, "axis", 0))
        elif op == "Slice":
            starts, ends = x[1], x[2]
            axes = x[3] if len(x) > 3 and x[3] is not None else np.arange(len(starts))
            steps = x[4] if len(x) > 4 and x[4] is not None else np.ones(len(starts), np.int64)
            sl = [slice(None)] * x[0].ndim
            for s, e, ax, st in zip(starts, ends, axes, steps):
                sl[int(ax)] = slice(int(s), int(min(e, 2 ** 31)), int(st))
            y = x[0][tuple(sl)]
        elif op == "Concat":
            y = np.concatenate(x, axis=_attr(n, "axis"))
        elif op == "Split":
            parts = x[1] if len(x) > 1 and x[1] is not None else _attr(n, "split")
            ax = _attr(n, "axis", 0)
            if parts is None:
                ys = np.split(x[0], len(n.output), axis=ax)
            else:
                ys = np.split(x[0], np.cumsum(parts)[:-1], axis=ax)
            for name, v in zip(n.output, ys):
                env[name] = v
            continue
        elif op == "ReduceMean":
            y = np.mean(x[0], axis=tuple(_attr(n, "axes")), keepdims=bool(_attr(n, "keepdims", 1)))
        elif op == "Unsqueeze":
            y = np.expand_dims(x[0], tuple(x[1].tolist()))
        else:
            raise NotImplementedError(op)
        env[n.output[0]] = np.asarray(y, dtype=x[0].dtype if x and x[0] is not None and op not in ("Shape",) else None)
    return {o.name: env[o.name] for o in model.graph.output}


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    out = tmp_path_factory.mktemp("model")
    model = random_model(TINY, seed=4)
    manifest = export_model(model, str(out), {"note": "test"})
    return model, str(out), manifest


def test_export_writes_checked_graphs_and_manifest(exported):
    model, out, manifest = exported
    with open(os.path.join(out, "egomdm.json"), encoding="utf-8") as f:
        js = json.load(f)
    assert js["format"] == "egomdm-model" and js["version"].startswith("1.") and js["mode"] == "diffusion"
    assert (js["cond_dim"], js["x_dim"], js["hidden"], js["ctx_dim"]) == (69, 125, 24, 32)
    assert js["diffusion"] == {"schedule": "cosine", "steps": 1000, "prediction": "x0"}
    assert js["default_sampling_steps"] == 5 and js["fps"] == 60
    np.testing.assert_allclose(js["x_std"], model.x_std.numpy())
    allowed = supported_ops()
    for role in ("encoder", "denoiser"):
        path = os.path.join(out, js["files"][role]["name"])
        with open(path, "rb") as f:
            assert hashlib.sha256(f.read()).hexdigest() == js["files"][role]["sha256"]
        g = onnx.load(path)
        onnx.checker.check_model(g)
        assert check_model(g, allowed) == []
        assert max(i.version for i in g.opset_import if i.domain in ("", "ai.onnx")) == 15
        for v in list(g.graph.input) + list(g.graph.output):
            d = v.type.tensor_type.shape.dim
            assert d[0].dim_param and d[1].dim_value > 0  # dynamic batch, fixed width
    enc = onnx.load(os.path.join(out, "egomdm_encoder.onnx"))
    assert [i.name for i in enc.graph.input] == ["cond", "h"] and [o.name for o in enc.graph.output] == ["ctx", "h_out"]
    den = onnx.load(os.path.join(out, "egomdm_denoiser.onnx"))
    assert [i.name for i in den.graph.input] == ["x_t", "t", "ctx"] and [o.name for o in den.graph.output] == ["x0"]


def test_exported_graphs_compute_what_torch_computes(exported):
    model, out, _ = exported
    rng = np.random.default_rng(0)
    cond = rng.normal(size=(3, 69)).astype(np.float32)
    cond[:, 45:47] = [[1, 1], [0, 1], [1, 0]]
    cond[2, 5] = 50.0  # beyond the clamp
    h = rng.uniform(-0.5, 0.5, (3, 24)).astype(np.float32)
    x_t = rng.normal(size=(3, 125)).astype(np.float32)
    t = np.array([[0.0], [399.0], [999.0]], np.float32)
    with torch.no_grad():
        ctx, h_out = model.encoder_step(torch.from_numpy(cond), torch.from_numpy(h))
        x0 = model.denoise(torch.from_numpy(x_t), torch.from_numpy(t), ctx)
    e = run_onnx(onnx.load(os.path.join(out, "egomdm_encoder.onnx")), {"cond": cond, "h": h})
    d = run_onnx(onnx.load(os.path.join(out, "egomdm_denoiser.onnx")), {"x_t": x_t, "t": t, "ctx": ctx.numpy()})
    np.testing.assert_allclose(e["ctx"], ctx.numpy(), atol=1e-5)
    np.testing.assert_allclose(e["h_out"], h_out.numpy(), atol=1e-5)
    np.testing.assert_allclose(d["x0"], x0.numpy(), atol=1e-4)


def test_opcheck_refuses_recurrent_ops_unknown_ops_and_new_opsets():
    x = helper.make_tensor_value_info("x", TensorProto.FLOAT, [1, 2])
    y = helper.make_tensor_value_info("y", TensorProto.FLOAT, [1, 2])
    ok = helper.make_model(helper.make_graph([helper.make_node("Relu", ["x"], ["y"])], "g", [x], [y]),
                           opset_imports=[helper.make_opsetid("", 15)])
    assert check_model(ok) == []
    new = helper.make_model(helper.make_graph([helper.make_node("Relu", ["x"], ["y"])], "g", [x], [y]),
                            opset_imports=[helper.make_opsetid("", 17)])
    assert any("opset 17" in p for p in check_model(new))
    gru = helper.make_model(helper.make_graph([helper.make_node("GRU", ["x", "w", "r"], ["y"])], "g", [x], [y]),
                            opset_imports=[helper.make_opsetid("", 14)])
    assert any("GRU" in p for p in check_model(gru))
    odd = helper.make_model(helper.make_graph([helper.make_node("Celu", ["x"], ["y"])], "g", [x], [y]),
                            opset_imports=[helper.make_opsetid("", 15)])
    assert any("Celu" in p for p in check_model(odd, allowed={"Relu"}))
    # a forbidden op hidden in a subgraph is still found
    sub = helper.make_graph([helper.make_node("Loop", [], [])], "body", [], [])
    nested = helper.make_model(helper.make_graph([helper.make_node("If", ["x"], ["y"], then_branch=sub, else_branch=sub)],
                                                 "g", [x], [y]), opset_imports=[helper.make_opsetid("", 15)])
    problems = check_model(nested)
    assert any("If" in p for p in problems) and any("Loop" in p for p in problems)


def test_model_golden_is_the_online_run(exported, tmp_path):
    model, _, _ = exported
    path = write_model_golden(model, str(tmp_path))
    g = read_golden(path)
    for key, n in (("cond", 69), ("h", 24), ("ctx", 32), ("h_out", 24), ("x_t", 125), ("t", 1), ("x0", 125)):
        assert g[key].shape == (n,), key
    with torch.no_grad():
        ctx, h_out = model.encoder_step(torch.tensor(g["cond"], dtype=torch.float32)[None],
                                        torch.tensor(g["h"], dtype=torch.float32)[None])
    np.testing.assert_allclose(g["h_out"], h_out[0].numpy(), atol=1e-6)
    seq = np.stack([g[f"seq_cond_{i}"] for i in range(10)]).astype(np.float32)
    assert np.all(seq[4:7, 46] == 0) and np.all(seq[4:7, 39:45] == 0) and np.all(seq[:, 45] == 1)
    x = predict_sequence(model, seq, steps=5, seed=7)
    np.testing.assert_allclose(np.stack([g[f"seq_x_{i}"] for i in range(10)]), x, atol=2e-5)
    x0n = np.stack([g[f"seq_x0_{i}"] for i in range(10)])
    np.testing.assert_allclose(x0n * model.x_std.numpy() + model.x_mean.numpy(), x, atol=2e-5)


def test_regression_model_exports(tmp_path):
    m = random_model(ModelConfig(**{**TINY.__dict__, "mode": "regression"}), seed=1)
    js = export_model(m, str(tmp_path), None)
    assert js["mode"] == "regression"
    g = read_golden(write_model_golden(m, str(tmp_path)))
    x = predict_sequence(m, np.stack([g[f"seq_cond_{i}"] for i in range(10)]).astype(np.float32), 5, 7)
    np.testing.assert_allclose(np.stack([g[f"seq_x_{i}"] for i in range(10)]), x, atol=2e-5)


def test_export_command_from_a_trained_run(tmp_path):
    from egomdm_train.config import load_config, resolve_path
    from egomdm_train.export import main
    from egomdm_train.train import synthetic_data, train
    cfg = load_config(resolve_path("Training~/configs/tiny.json"))
    train(cfg, synthetic_data(clips=6, seed=0, min_len=40, max_len=60), str(tmp_path / "run"), max_steps=3, quiet=True)
    assert main(["--run", str(tmp_path / "run"), "--out", str(tmp_path / "models"), "--golden", str(tmp_path / "golden")]) == 0
    with open(tmp_path / "models" / "egomdm.json", encoding="utf-8") as f:
        js = json.load(f)
    assert js["training"]["steps"] == 3 and js["training"]["checkpoint"] in ("best.pt", "last.pt")
    for name in ("schedule.txt", "model.txt"):
        assert os.path.isfile(tmp_path / "golden" / name)
