"""Golden vectors for the C# diffusion schedule (schedule.txt) and the exported model (model.txt).

model.txt (one frame per key, batch 1):
  cond [69], h [H] -> encoder -> ctx [C], h_out [H];  x_t [125], t [1], ctx -> denoiser -> x0 [125] (normalised)
  a 10-frame online run: state from zeros, noise from one Pcg32(7) (125 gaussians per frame, element order),
  DDIM K = 5: seq_cond_<i> [69] -> seq_x0_<i> [125] (normalised denoiser output) and seq_x_<i> [125]
  (de-normalised with egomdm.json's x_mean/x_std).
"""
from __future__ import annotations

import argparse
import os

import numpy as np
import torch

from .diffusion import cosine_alphabar, ddim_sample, ddim_taus
from .golden_format import GOLDEN_DIR, write_golden
from .layout import COND_DIM, X_DIM

SCHEDULE_KS = (1, 2, 5, 10, 50, 100, 1000)


def write_schedule(out_dir: str = GOLDEN_DIR) -> str:
    entries = {"alphabar": cosine_alphabar()}
    for k in SCHEDULE_KS:
        entries[f"taus_{k}"] = np.asarray(ddim_taus(k), dtype=np.int64)
    return write_golden("schedule.txt", entries, header="Cosine schedule (T=1000, float64) and DDIM timesteps; "
                        "written by Training~/egomdm_train/golden_model.py", directory=out_dir)


SEQ_FRAMES = 10
SEQ_SEED = 7
SEQ_STEPS = 5
SEQ_MIX_REFRESH = 0.5


def golden_sequence_cond(model, frames: int = SEQ_FRAMES) -> np.ndarray:
    """A smooth, plausible cond sequence (around the training statistics) with the right controller's
    position masked on frames 4..6, built with the trainer's own apply_mask."""
    from .masking import apply_mask
    mean, std = model.cond_mean.numpy().astype(np.float64), model.cond_std.numpy().astype(np.float64)
    k = np.arange(COND_DIM)
    cond = np.stack([mean + 0.5 * std * np.sin(0.3 * f + 0.7 * k) for f in range(frames)]).astype(np.float32)
    cond[:, 47:] = mean[47:]
    mask = np.ones((frames, 2), dtype=np.float32)
    mask[4:7, 1] = 0.0
    return apply_mask(cond, mask)


@torch.no_grad()
def write_model_golden(model, out_dir: str = GOLDEN_DIR) -> str:
    from .sampling import frame_noise
    model = model.cpu().eval()
    rng = np.random.default_rng(20261213)
    cond = golden_sequence_cond(model, 1)[0].copy()
    cond[33:39] += rng.normal(0, 0.05, 6).astype(np.float32)
    cond[45] = 1.0
    h = rng.uniform(-0.8, 0.8, model.hidden).astype(np.float32)
    x_t = rng.normal(0, 1, X_DIM).astype(np.float32)
    t = np.array([399.0], dtype=np.float32)
    ctx, h_out = model.encoder_step(torch.from_numpy(cond)[None], torch.from_numpy(h)[None])
    x0 = model.denoise(torch.from_numpy(x_t)[None], torch.from_numpy(t)[None], ctx)
    entries = {"cond": cond, "h": h, "ctx": ctx[0].numpy(), "h_out": h_out[0].numpy(), "x_t": x_t, "t": t,
               "x0": x0[0].numpy()}
    seq = golden_sequence_cond(model)
    # Two runs of the same inputs: "seq" with the default temporally coherent noise (refresh 0: one draw
    # reused), "seqmix" with SEQ_MIX_REFRESH, which exercises the float32 noise recursion of model.md.
    for prefix, refresh in (("seq", 0.0), ("seqmix", SEQ_MIX_REFRESH)):
        noise = frame_noise(SEQ_SEED, SEQ_FRAMES, refresh)
        state = torch.zeros(1, model.hidden)
        for i in range(SEQ_FRAMES):
            c, state = model.encoder_step(torch.from_numpy(seq[i])[None], state)
            if model.mode == "regression":
                x0n = model.regress(c)
            else:
                x0n = ddim_sample(lambda x, tt: model.denoise(x, tt, c), torch.from_numpy(noise[i])[None], SEQ_STEPS)
            if prefix == "seq":
                entries[f"seq_cond_{i}"] = seq[i]
            entries[f"{prefix}_x0_{i}"] = x0n[0].numpy()
            entries[f"{prefix}_x_{i}"] = model.denormalise_x(x0n)[0].numpy()
    entries["seqmix_refresh"] = [SEQ_MIX_REFRESH]
    header = (f"Exported model ({model.mode}, hidden {model.hidden}, ctx {model.ctx_dim}) on fixed inputs; "
              f"written by Training~/egomdm_train/golden_model.py with the export.\n"
              f"seq: state from zeros, noise Pcg32({SEQ_SEED}) 125 gaussians per frame, coherent with refresh 0 "
              f"(seqmix: refresh {SEQ_MIX_REFRESH}), DDIM K={SEQ_STEPS}; *_x0 normalised, *_x de-normalised.")
    return write_golden("model.txt", entries, header=header, directory=out_dir)


def main() -> None:
    p = argparse.ArgumentParser(description="Write Tests/Golden/schedule.txt (no model needed)")
    p.add_argument("--out", default=GOLDEN_DIR)
    a = p.parse_args()
    print(write_schedule(a.out))


if __name__ == "__main__":
    main()
