"""Lets ``pytest Training~/tests`` import ``egomdm_train`` from any working directory."""
import os
import sys

sys.path.insert(0, os.path.abspath(os.path.join(os.path.dirname(__file__), "..")))

import numpy as np
import pytest

# numpy's vectorised transcendental functions take another code path on CPUs with other SIMD extensions
# (AVX-512 against AVX2 or SSE), and their results may differ from the scalar maths by an ulp or so. This
# fixture puts every result of those functions one ulp off, so a test run here shows that a comparison holds on
# such a machine too.
_TRANSCENDENTALS = ("sin", "cos", "tan", "arcsin", "arccos", "arctan", "arctan2", "exp", "expm1", "log", "log1p",
                    "log2", "log10", "sinh", "cosh", "tanh", "power")


@pytest.fixture
def transcendentals_one_ulp_off(monkeypatch):
    def off(f):
        def g(*args, **kwargs):
            r = f(*args, **kwargs)
            if isinstance(r, (np.ndarray, np.floating, float)) and np.issubdtype(np.asarray(r).dtype, np.floating):
                return np.nextafter(r, np.inf)
            return r
        return g
    for name in _TRANSCENDENTALS:
        monkeypatch.setattr(np, name, off(getattr(np, name)))
