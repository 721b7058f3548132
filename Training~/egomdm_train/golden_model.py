"""Golden vectors for the C# diffusion schedule (schedule.txt) and the exported model (model.txt)."""
from __future__ import annotations

import argparse
import os

from .diffusion import cosine_alphabar, ddim_taus
from .golden_format import GOLDEN_DIR, write_golden

SCHEDULE_KS = (1, 2, 5, 10, 50, 100, 1000)


def write_schedule(out_dir: str = GOLDEN_DIR) -> str:
    entries = {"alphabar": cosine_alphabar()}
    for k in SCHEDULE_KS:
        import numpy as np
        entries[f"taus_{k}"] = np.asarray(ddim_taus(k), dtype=np.int64)
    return write_golden("schedule.txt", entries, header="Cosine schedule (T=1000, float64) and DDIM timesteps; "
                        "written by Training~/egomdm_train/golden_model.py", directory=out_dir)


def main() -> None:
    p = argparse.ArgumentParser(description="Write Tests/Golden/schedule.txt (no model needed)")
    p.add_argument("--out", default=GOLDEN_DIR)
    a = p.parse_args()
    print(write_schedule(a.out))


if __name__ == "__main__":
    main()
