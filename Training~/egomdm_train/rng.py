"""Pcg32 (PCG-XSH-RR 64/32), bit-identical to the C# core (Documentation~/signals.md).

Pure Python integers masked to 64/32 bits, so results never depend on numpy's overflow rules.
"""
from __future__ import annotations

import math

_MASK64 = (1 << 64) - 1
_MASK32 = (1 << 32) - 1
_MULTIPLIER = 6364136223846793005
_INCREMENT = ((0xDA3E39CB94B95BDB << 1) | 1) & _MASK64


class Pcg32:
    __slots__ = ("state", "inc")

    def __init__(self, seed: int):
        self.state = 0
        self.inc = _INCREMENT
        self.next_uint()
        self.state = (self.state + (seed & _MASK64)) & _MASK64
        self.next_uint()

    def next_uint(self) -> int:
        old = self.state
        self.state = (old * _MULTIPLIER + self.inc) & _MASK64
        xorshifted = (((old >> 18) ^ old) >> 27) & _MASK32
        rot = old >> 59
        return ((xorshifted >> rot) | (xorshifted << ((32 - rot) & 31))) & _MASK32

    def next_double(self) -> float:
        """Uniform in [0, 1) with 32 random bits."""
        return self.next_uint() / 4294967296.0

    def next_gaussian(self) -> float:
        """Box-Muller, one value per call (the sine partner is discarded so both sides stay in step)."""
        u1 = self.next_double()
        u2 = self.next_double()
        return math.sqrt(-2.0 * math.log(1.0 - u1)) * math.cos(2.0 * math.pi * u2)
