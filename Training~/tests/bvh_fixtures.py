"""BVH files the tests write themselves, so the converters can be tested without the dataset."""
import math

from egomdm_train.skeleton_map import load_skeleton_map

# Bandai's hierarchy (joint, parent, OFFSET in cm; the rest pose lays the bones along +X as Bandai's does).
BANDAI_TREE = [
    ("joint_Root", None, (0.0, 0.0, 0.0)), ("Hips", "joint_Root", (-0.73, 93.31, -2.0)),
    ("Spine", "Hips", (15.74, 0.0, 0.0)), ("Chest", "Spine", (8.98, -0.41, 0.0)), ("Neck", "Chest", (16.38, 0.0, 0.0)),
    ("Head", "Neck", (6.46, 0.0, 0.0)),
    ("Shoulder_L", "Chest", (12.99, -0.24, 4.98)), ("UpperArm_L", "Shoulder_L", (5.35, 0.0, 0.0)),
    ("LowerArm_L", "UpperArm_L", (24.33, 0.0, 0.0)), ("Hand_L", "LowerArm_L", (22.29, 0.0, 0.0)),
    ("Shoulder_R", "Chest", (12.99, -0.24, -4.98)), ("UpperArm_R", "Shoulder_R", (-5.35, 0.0, 0.0)),
    ("LowerArm_R", "UpperArm_R", (-24.33, 0.0, 0.0)), ("Hand_R", "LowerArm_R", (-22.29, 0.0, 0.0)),
    ("UpperLeg_L", "Hips", (-2.19, -6.47, 0.0)), ("LowerLeg_L", "UpperLeg_L", (39.08, 0.0, 0.0)),
    ("Foot_L", "LowerLeg_L", (40.99, 0.0, 0.0)), ("Toes_L", "Foot_L", (11.75, 0.0, 0.0)),
    ("UpperLeg_R", "Hips", (-2.19, 6.47, 0.0)), ("LowerLeg_R", "UpperLeg_R", (-39.08, 0.0, 0.0)),
    ("Foot_R", "LowerLeg_R", (-40.99, 0.0, 0.0)), ("Toes_R", "Foot_R", (-11.75, 0.0, 0.0)),
]
CHANNELS = ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation")
LEAVES = {"Head", "Hand_L", "Hand_R", "Toes_L", "Toes_R"}


def bandai_like_hierarchy() -> str:
    children = {}
    for name, parent, _ in BANDAI_TREE:
        children.setdefault(parent, []).append(name)
    offsets = {n: o for n, _, o in BANDAI_TREE}
    out = ["HIERARCHY"]

    def emit(name, depth):
        tab = "\t" * depth
        out.append(f"{tab}{'ROOT' if depth == 0 else 'JOINT'} {name}")
        out.append(f"{tab}{{")
        out.append(f"{tab}\tOFFSET {' '.join(str(v) for v in offsets[name])}")
        out.append(f"{tab}\tCHANNELS 6 {' '.join(CHANNELS)}")
        for c in children.get(name, []):
            emit(c, depth + 1)
        if name in LEAVES:
            out.extend([f"{tab}\tEnd Site", f"{tab}\t{{", f"{tab}\t\tOFFSET 0.0 0.0 0.0", f"{tab}\t}}"])
        out.append(f"{tab}}}")
    emit("joint_Root", 0)
    return "\n".join(out) + "\n"


def bandai_like_rows(frames: int):
    """Motion rows: the Bandai map's reference pose (arms hanging), the hips walking forward, the knees bending."""
    pose = load_skeleton_map("bandai").reference_pose
    rows = []
    for f in range(frames):
        row = []
        for name, _, off in BANDAI_TREE:
            pos = list(off)
            if name == "Hips":
                pos[2] += 1.2 * f
            rot = [pose.get(name, {}).get(c, 0.0) for c in CHANNELS[3:]]
            if name.startswith("LowerLeg"):
                rot[2] += 20.0 * math.sin(0.2 * f)
            row += pos + rot
        rows.append(" ".join(f"{v:.6g}" for v in row))
    return rows


def bandai_like_bvh(frames: int = 40, frame_time: float = 1 / 30, declared_frames: int = None) -> str:
    n = frames if declared_frames is None else declared_frames
    return (bandai_like_hierarchy() + f"MOTION\nFrames: {n}\nFrame Time: {frame_time:.7f}\n"
            + "\n".join(bandai_like_rows(frames)) + "\n")
