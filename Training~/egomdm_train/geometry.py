"""The geometry the decoder builds from x, in torch, for a training loss in metres.

A per-block loss in the normalised space weighs every rot6d entry alike, yet the decoder (model.md steps
2-4) turns the torso's rotations into a lever: with the head anchor, the pelvis lands at the HMD's head minus
the torso chain, so a small spine error swings the pelvis and both hips. Likewise the legs' IK targets are
the sum of two predicted blocks (pelvis position + pelvis-relative joint), and only the sum reaches the body.
On the held-out split, the ground-truth torso rotations alone would take MPJPE from 3.9 to 2.2 cm, and the
ground-truth pelvis + leg positions LPE from 6.8 to 2.6 cm, while either block alone changes little: the
error sits in how the blocks combine. ``decoded_points`` returns exactly those combinations, so a loss on
them trains what the decoder uses.

Points, all in the canonical (heading) frame [..., 19, 3]:
- 0..10  ``TORSO_POINTS`` by FK of the predicted torso rotations, relative to the head joint (the head
  anchor pins the head, so these are the decoded torso joints up to a translation the HMD fixes);
- 11..12 the elbows' IK targets relative to the head: anchored pelvis + pelvis-relative elbow;
- 13..16 the knees' and ankles' IK targets relative to the canonical origin: pelvis position + relative
  position (the legs keep the unmoved pelvis, model.md step 2b).
- 17..18 the wrists' targets as the elbows'.
"""
from __future__ import annotations

import torch

from . import body as B
from . import sample as S
from .loss import masked_mean_with_velocity

TORSO_POINTS = (0, 1, 2, 3, 6, 9, 12, 13, 14, 16, 17)
ARM_TARGETS = (18, 19)
LEG_TARGETS = (4, 5, 7, 8)
WRIST_TARGETS = (20, 21)
NUM_POINTS = len(TORSO_POINTS) + len(ARM_TARGETS) + len(LEG_TARGETS) + len(WRIST_TARGETS)
SCALE_M = 0.1  # the loss measures distances in units of 10 cm, so a 4 cm error costs 0.16 like ~0.1 of x's MSE

_TORSO_CHAIN = (3, 6, 9, 12, 15, 13, 14)  # FK order below the pelvis (each parent comes first)
_EPS = 1e-6


def rot6d_to_matrix(r6: torch.Tensor) -> torch.Tensor:
    """[..., 6] -> [..., 3, 3] by Gram-Schmidt on the two columns (model.md step 1), differentiable."""
    c0, c1 = r6[..., 0:3], r6[..., 3:6]
    a1 = c0 / c0.norm(dim=-1, keepdim=True).clamp_min(_EPS)
    p = c1 - (a1 * c1).sum(-1, keepdim=True) * a1
    a2 = p / p.norm(dim=-1, keepdim=True).clamp_min(_EPS)
    a3 = torch.cross(a1, a2, dim=-1)
    return torch.stack([a1, a2, a3], dim=-1)


def _rot(x: torch.Tensor, joint: int) -> torch.Tensor:
    s = S._ROT6D_START[joint]
    return rot6d_to_matrix(x[..., s:s + 6])


def _rel(x: torch.Tensor, joint: int) -> torch.Tensor:
    s = S._REL_START[joint]
    return x[..., s:s + 3]


def _apply(m: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    return (m * v.unsqueeze(-2)).sum(-1)


def decoded_points(x: torch.Tensor, offsets: torch.Tensor) -> torch.Tensor:
    """x [B, T, 125] (de-normalised), offsets [B, 22, 3] -> points [B, T, NUM_POINTS, 3] (module docstring)."""
    o = offsets.to(x.dtype).unsqueeze(1)  # [B, 1, 22, 3]
    glob = {0: _rot(x, 0)}
    pos = {0: torch.zeros_like(x[..., 0:3])}
    for j in (1, 2):
        pos[j] = _apply(glob[0], o[..., j, :])
    for j in _TORSO_CHAIN:
        p = int(B.PARENTS[j])
        pos[j] = pos[p] + _apply(glob[p], o[..., j, :])
        glob[j] = glob[p] @ _rot(x, j)
    for j in (16, 17):
        p = int(B.PARENTS[j])
        pos[j] = pos[p] + _apply(glob[p], o[..., j, :])
    head = pos[15]
    pelvis_from_head = -head
    pts = [pos[j] - head for j in TORSO_POINTS]
    pts += [pelvis_from_head + _rel(x, j) for j in ARM_TARGETS]
    pelvis = x[..., S.PELVIS_POS]
    pts += [pelvis + _rel(x, j) for j in LEG_TARGETS]
    pts += [pelvis_from_head + _rel(x, j) for j in WRIST_TARGETS]
    return torch.stack(pts, dim=-2)


LEG_POINTS = tuple(range(len(TORSO_POINTS) + len(ARM_TARGETS),
                        len(TORSO_POINTS) + len(ARM_TARGETS) + len(LEG_TARGETS)))  # 13..16 in the points


def point_weights(legs: float) -> torch.Tensor:
    """[NUM_POINTS] weights of the points in the loss: 1 each, ``legs`` for the knees' and ankles' targets.
    Not renormalised, so a heavier leg weight adds to the loss instead of taking weight from the torso."""
    w = torch.ones(NUM_POINTS)
    w[list(LEG_POINTS)] = legs
    return w


def geometry_loss(pred_x: torch.Tensor, target_x: torch.Tensor, offsets: torch.Tensor, valid: torch.Tensor,
                  w_vel: float, legs: float = 1.0, w_jerk: float = 0.0):
    """Mean squared distance of ``decoded_points`` (units of ``SCALE_M``) over valid frames, plus ``w_vel``
    times the same of their frame-to-frame steps and ``w_jerk`` times that of their third differences;
    ``legs`` weighs the leg targets (``point_weights``).
    Returns (total, main, velocity)."""
    p = decoded_points(pred_x, offsets) / SCALE_M
    g = decoded_points(target_x, offsets) / SCALE_M
    if legs == 1.0:  # the plain mean, so runs without the option stay bit-identical
        return masked_mean_with_velocity(p, g, valid, lambda d2: d2.sum(-1).mean(-1), w_vel, w_jerk)
    w = point_weights(legs).to(device=p.device, dtype=p.dtype)
    return masked_mean_with_velocity(p, g, valid, lambda d2: (d2.sum(-1) * w).sum(-1) / NUM_POINTS, w_vel,
                                     w_jerk)
