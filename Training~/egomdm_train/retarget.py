"""From a BVH clip to our body (Documentation~/body-model.md, "From a BVH skeleton to this body").
Sources without a BVH hierarchy (``amass.py``) enter at ``retarget_globals``.

Output: a ``Motion`` at 60 fps in Unity's axes with the floor at y = 0: rest offsets (the clip's
``BodyShape``), local rotations and root positions; joint positions come from our FK.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Optional

import numpy as np

from . import body
from . import rotations as R
from .bvh import BvhClip, forward_kinematics
from .skeleton_map import SkeletonMap

TARGET_FPS = 60.0
_MIRROR_X = np.diag([-1.0, 1.0, 1.0])


@dataclass
class Motion:
    offsets: np.ndarray    # [22,3] metres, parent frame
    local_rot: np.ndarray  # [F,22,4] xyzw; entry 0 is the root's global rotation
    root: np.ndarray       # [F,3] pelvis position
    fps: float

    @property
    def num_frames(self) -> int:
        return int(self.root.shape[0])

    def joints(self) -> np.ndarray:
        return body.fk(self.offsets, self.root, self.local_rot)[0]

    def fk(self):
        return body.fk(self.offsets, self.root, self.local_rot)


def to_unity(rot: np.ndarray, pos: np.ndarray, unit_scale: float):
    """Right-handed BVH to left-handed Unity by mirroring X: ``S M S`` for rotations (the same as
    quaternion (x, -y, -z, w)), ``S p`` for positions, scaled to metres."""
    return _MIRROR_X @ rot @ _MIRROR_X, (pos * unit_scale) * np.array([-1.0, 1.0, 1.0])


def reference_pose_of_clip(reference: BvhClip, frame: int) -> Dict[str, Dict[str, float]]:
    """A reference clip's pose at ``frame`` as the skeleton maps store it (``reference_pose``): per joint, its
    rotation channels' values in degrees."""
    row = reference.motion[min(max(frame, 0), reference.num_frames - 1)]
    return {j.name: {ch: float(row[j.channel_start + c]) for c, ch in enumerate(j.channels)
                     if ch.lower().endswith("rotation")}
            for j in reference.joints if not j.is_end_site and j.channels}


def reference_motion_row(clip: BvhClip, pose: Dict[str, Dict[str, float]]) -> np.ndarray:
    """The reference pose's rotation channels (by joint and channel name) applied to ``clip``'s own skeleton
    (its offsets and position channels of frame 0), so that the alignment matches this clip's bone directions
    exactly even when its proportions differ from the reference clip's."""
    row = clip.motion[0].copy()
    for j in clip.joints:
        rj = pose.get(j.name)
        if rj is None:
            continue
        for c, ch in enumerate(j.channels):
            if ch.lower().endswith("rotation") and ch in rj:
                row[j.channel_start + c] = rj[ch]
    return row


def _reference_pose(skel: SkeletonMap, reference: Optional[BvhClip]) -> Dict[str, Dict[str, float]]:
    if reference is not None:
        return reference_pose_of_clip(reference, skel.reference_frame)
    if skel.reference_pose is None:
        raise ValueError(f"skeleton map {skel.name} has no reference pose (its 'reference_pose'): write it from its "
                         f"reference clip with python3 -m egomdm_train.skeleton_map --write-reference {skel.name}")
    return skel.reference_pose


def body_forward(pos: np.ndarray) -> np.ndarray:
    """``normalize(cross(P_R_hip - P_L_hip, +Y))`` with its y zeroed (+Z if degenerate)."""
    f = np.cross(pos[..., 2, :] - pos[..., 1, :], np.array([0.0, 1.0, 0.0]))
    f[..., 1] = 0.0
    return R.normalize_vec(f, fallback=np.array([0.0, 0.0, 1.0]))


def alignment(ref_rot: np.ndarray, ref_pos: np.ndarray) -> np.ndarray:
    """Per joint ``A_j = inv(B_j,ref) * F_w * inv(F_T)`` [22,3,3]; leaves take their parent's."""
    fwd = body_forward(ref_pos)
    up = np.array([0.0, 1.0, 0.0])
    a = np.empty((body.NUM_JOINTS, 3, 3))
    for j in range(body.NUM_JOINTS):
        c = body.MAIN_CHILD[j]
        if c < 0:
            a[j] = a[body.PARENTS[j]]  # parents precede children in the table
            continue
        hint_w = up if body.FRAME_HINT[j][1] > 0.5 else fwd
        f_w = R.frame(ref_pos[c] - ref_pos[j], hint_w)
        f_t = R.frame(body.REST_DIRECTION[j], body.FRAME_HINT[j])
        a[j] = ref_rot[j].T @ f_w @ f_t.T
    return a


def retarget_frames(clip: BvhClip, skel: SkeletonMap, reference: Optional[BvhClip] = None):
    """Source-rate (offsets [22,3], local_rot [F,22,4], root [F,3], joint positions [F,22,3]) in Unity metres,
    before resampling and floor levelling; the positions are the BVH's, for checking our FK against. The
    alignment pose is the skeleton map's ``reference_pose``, or ``reference``'s frame where a clip is given."""
    node_rot, node_pos = forward_kinematics(clip)
    brot, bpos = to_unity(*skel.mapped(clip, node_rot, node_pos), skel.unit_scale)
    ref_row = reference_motion_row(clip, _reference_pose(skel, reference))[None]
    r_rot, r_pos = forward_kinematics(clip, ref_row)
    rrot, rpos = to_unity(*skel.mapped(clip, r_rot, r_pos), skel.unit_scale)
    return retarget_globals(brot, bpos, rrot[0], rpos[0])


def retarget_globals(brot: np.ndarray, bpos: np.ndarray, ref_rot: np.ndarray, ref_pos: np.ndarray):
    """Steps 2 and 3 for any source that gives, in Unity metres, each body joint's global rotation
    ``B_j`` [F,22,3,3] and position [F,22,3] plus the same at its reference pose ([22,3,3], [22,3]).
    Returns what ``retarget_frames`` returns (``bpos`` as the source's positions)."""
    a = alignment(ref_rot, ref_pos)
    g = brot @ a  # our global rotations as matrices [F,22,3,3]
    parents = body.PARENTS
    g_par = g[:, np.maximum(parents, 0)]
    g_par_t = np.swapaxes(g_par, -1, -2)
    local = g_par_t @ g
    local[:, 0] = g[:, 0]
    offsets = np.einsum("fjba,fjb->fja", g_par, bpos - bpos[:, np.maximum(parents, 0)]).mean(axis=0)
    offsets[0] = 0.0
    for j in range(1, body.NUM_JOINTS):
        d = body.rest_direction_of_child(j)
        if d is not None:
            offsets[j] = np.linalg.norm(offsets[j]) * d
    return offsets, R.from_matrix(local), bpos[:, 0].copy(), bpos


def resample(local_rot: np.ndarray, root: np.ndarray, src_fps: float, dst_fps: float = TARGET_FPS):
    """Slerp local rotations and lerp the root at ``dst_fps`` over the clip's duration (no extrapolation)."""
    n = local_rot.shape[0]
    if n < 2 or abs(src_fps - dst_fps) < 1e-9:
        return local_rot.copy(), root.copy()
    duration = (n - 1) / src_fps
    m = int(np.floor(duration * dst_fps + 1e-6)) + 1
    s = np.arange(m) * (src_fps / dst_fps)
    i0 = np.minimum(np.floor(s + 1e-9).astype(np.int64), n - 1)
    i1 = np.minimum(i0 + 1, n - 1)
    w = np.clip(s - i0, 0.0, 1.0)
    q = R.slerp(local_rot[i0], local_rot[i1], np.broadcast_to(w[:, None], (m, local_rot.shape[1])))
    p = root[i0] + (root[i1] - root[i0]) * w[:, None]
    return q, p


def level_floor(offsets: np.ndarray, local_rot: np.ndarray, root: np.ndarray) -> np.ndarray:
    """Root shifted so that the lowest joint over the whole clip sits at y = 0."""
    pos, _ = body.fk(offsets, root, local_rot)
    out = root.copy()
    out[:, 1] -= pos[..., 1].min()
    return out


def finish(offsets: np.ndarray, local: np.ndarray, root: np.ndarray, src_fps: float) -> Motion:
    """Step 4: resampled to 60 fps with the floor at y = 0."""
    q, p = resample(local, root, src_fps)
    return Motion(offsets=offsets, local_rot=q, root=level_floor(offsets, q, p), fps=TARGET_FPS)


def retarget(clip: BvhClip, skel: SkeletonMap, reference: Optional[BvhClip] = None, src_fps: float = None) -> Motion:
    offsets, local, root, _ = retarget_frames(clip, skel, reference)
    return finish(offsets, local, root, clip.fps if src_fps is None else src_fps)
