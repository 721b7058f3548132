"""layout.py equals the C# layouts it mirrors, parsed from their source files."""
import os
import re

from egomdm_train import layout as L

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def _csharp_constants(rel):
    text = open(os.path.join(ROOT, rel), encoding="utf-8").read()
    out = {m.group(1): int(m.group(2)) for m in re.finditer(r"public const int (\w+) = (-?\d+);", text)}
    for m in re.finditer(r"static readonly int\[\] (\w+) = \{([^}]*)\};", text):
        out[m.group(1)] = tuple(int(v) for v in m.group(2).split(","))
    assert out, rel
    return out


def test_condition_layout_is_the_csharp_one():
    assert L.CONDITION_LAYOUT_CS == _csharp_constants("Runtime/Core/Signals/ConditionLayout.cs")


def test_sample_layout_is_the_csharp_one():
    assert L.SAMPLE_LAYOUT_CS == _csharp_constants("Runtime/Core/Decoding/SampleLayout.cs")


def test_blocks_tile_the_vectors():
    cond = [L.REST, L.LEFT_POS, L.RIGHT_POS, L.MASK, L.BODY]
    x = [L.CONTACTS, L.PELVIS_POS, L.TORSO_ROT, L.END_ROT, L.REL_POS, L.WRIST_IN_CTRL, L.TWIST]
    for blocks, size in ((cond, L.COND_DIM), (x, L.X_DIM)):
        assert blocks[0].start == 0 and blocks[-1].stop == size
        assert all(a.stop == b.start for a, b in zip(blocks, blocks[1:]))


def test_modules_use_the_one_layout():
    from egomdm_train import masking, model, sample, signals
    assert model.COND_DIM is L.COND_DIM and signals.COND_DIM is L.COND_DIM and sample.X_DIM is L.X_DIM
    assert (masking.LEFT_POS, masking.RIGHT_POS, model.MASK, model.BODY) == (L.LEFT_POS, L.RIGHT_POS, L.MASK, L.BODY)
