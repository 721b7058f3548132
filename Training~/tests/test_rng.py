import math

import numpy as np

from egomdm_train.rng import Pcg32


class ReferencePcg:
    """PCG-XSH-RR written with numpy uint64 wrap-around and the generic (initstate, initseq) seeding of
    the PCG paper; the contract's Pcg32(seed) is initseq = 0xda3e39cb94b95bdb."""

    def __init__(self, initstate, initseq):
        self.s = np.uint64(0)
        self.inc = np.uint64((int(initseq) << 1) & 0xFFFFFFFFFFFFFFFF) | np.uint64(1)
        self.step()
        with np.errstate(over="ignore"):
            self.s = self.s + np.uint64(initstate)
        self.step()

    def step(self):
        with np.errstate(over="ignore"):
            old = self.s
            self.s = old * np.uint64(6364136223846793005) + self.inc
        x = int(((old >> np.uint64(18)) ^ old) >> np.uint64(27)) & 0xFFFFFFFF
        r = int(old >> np.uint64(59))
        return x if r == 0 else ((x >> r) | (x << (32 - r))) & 0xFFFFFFFF


def test_reference_matches_published_pcg32_demo():
    ref = ReferencePcg(42, 54)  # pcg32-demo: seed 42, sequence 54
    assert [ref.step() for _ in range(6)] == [0xA15C02B7, 0x7B47F409, 0xBA1D3330, 0x83D2F293, 0xBFA4784B, 0xCBED606E]


def test_pcg32_matches_reference():
    for seed in (0, 1, 42, 123456789, 2**63 + 5, 2**64 - 1):
        a, b = Pcg32(seed), ReferencePcg(seed, 0xDA3E39CB94B95BDB)
        assert [a.next_uint() for _ in range(200)] == [b.step() for _ in range(200)]


def test_double_and_gaussian():
    r = Pcg32(7)
    ref = ReferencePcg(7, 0xDA3E39CB94B95BDB)
    for _ in range(50):
        assert r.next_double() == ref.step() / 2.0 ** 32
    g = Pcg32(9)
    ref = ReferencePcg(9, 0xDA3E39CB94B95BDB)
    for _ in range(50):
        u1, u2 = ref.step() / 2.0 ** 32, ref.step() / 2.0 ** 32
        assert g.next_gaussian() == math.sqrt(-2.0 * math.log(1.0 - u1)) * math.cos(2.0 * math.pi * u2)


def test_gaussian_statistics():
    r = Pcg32(2024)
    v = np.array([r.next_gaussian() for _ in range(20000)])
    assert abs(v.mean()) < 0.03 and abs(v.std() - 1.0) < 0.03
