"""The layouts of the condition vector and of the sample x: the one Python source of their offsets, mirroring
``Runtime/Core/Signals/ConditionLayout.cs`` (Documentation~/signals.md, "Condition vector") and
``Runtime/Core/Decoding/SampleLayout.cs`` (Documentation~/model.md, "Sample layout"). A test parses both C#
files and compares every constant and joint table with ``CONDITION_LAYOUT_CS`` and ``SAMPLE_LAYOUT_CS``.
"""
from __future__ import annotations

# ---- condition vector cond [69] -------------------------------------------------------------------------
COND_DIM = 69
# rest block (always present)
REST_START, REST_SIZE = 0, 33
HEAD_POSITION, HEAD_ROT6D, HEAD_LINEAR_VELOCITY, HEAD_ANGULAR_VELOCITY = 0, 3, 9, 12
LEFT_ROT6D, LEFT_ANGULAR_VELOCITY, RIGHT_ROT6D, RIGHT_ANGULAR_VELOCITY = 15, 21, 24, 30
# controller position components: position then linear velocity, zero when masked
POSITION_COMPONENT_SIZE = 6
LEFT_POSITION, LEFT_LINEAR_VELOCITY = 33, 36
RIGHT_POSITION, RIGHT_LINEAR_VELOCITY = 39, 42
# mask m (1 tracked, 0 masked)
MASK_START, LEFT_MASK, RIGHT_MASK = 45, 45, 46
# body: height then bone lengths L_1..L_21
BODY_START, BODY_SIZE, HEIGHT = 47, 22, 47

REST = slice(REST_START, REST_START + REST_SIZE)
LEFT_POS = slice(LEFT_POSITION, LEFT_POSITION + POSITION_COMPONENT_SIZE)
RIGHT_POS = slice(RIGHT_POSITION, RIGHT_POSITION + POSITION_COMPONENT_SIZE)
LEFT_LINVEL = slice(LEFT_LINEAR_VELOCITY, LEFT_LINEAR_VELOCITY + 3)
RIGHT_LINVEL = slice(RIGHT_LINEAR_VELOCITY, RIGHT_LINEAR_VELOCITY + 3)
MASK = slice(LEFT_MASK, RIGHT_MASK + 1)
BODY = slice(BODY_START, BODY_START + BODY_SIZE)

# ---- sample x [125] ---------------------------------------------------------------------------------------
X_DIM = 125
CONTACT_START, CONTACT_COUNT = 0, 4                   # contact probabilities
PELVIS_POSITION = 4                                   # canonical pelvis position (3)
TORSO_ROTATIONS, TORSO_ROTATION_COUNT = 7, 8          # rot6d: the pelvis (canonical global), then local
END_ROTATIONS, END_ROTATION_COUNT = 55, 4             # rot6d local rotations of the wrists and ankles
RELATIVE_POSITIONS, RELATIVE_POSITION_COUNT = 79, 8   # positions relative to the pelvis (3 each)
WRIST_IN_CONTROLLER = 103                             # wrist in its controller's frame (3 each), left, right
TWISTS, TWIST_COUNT = 109, 8                          # twist (cos, sin) pairs

CONTACT_JOINTS = (7, 8, 10, 11)                       # L_ankle, R_ankle, L_foot, R_foot
TORSO_ROT_JOINTS = (0, 3, 6, 9, 12, 15, 13, 14)       # pelvis, spine1..3, neck, head, L_collar, R_collar
END_ROT_JOINTS = (20, 21, 7, 8)                       # L_wrist, R_wrist, L_ankle, R_ankle
REL_POS_JOINTS = (18, 19, 20, 21, 4, 5, 7, 8)         # elbows, wrists, knees, ankles
TWIST_JOINTS = (16, 17, 18, 19, 1, 2, 4, 5)           # shoulders, elbows, hips, knees

CONTACTS = slice(CONTACT_START, CONTACT_START + CONTACT_COUNT)
PELVIS_POS = slice(PELVIS_POSITION, PELVIS_POSITION + 3)
TORSO_ROT = slice(TORSO_ROTATIONS, TORSO_ROTATIONS + 6 * TORSO_ROTATION_COUNT)
END_ROT = slice(END_ROTATIONS, END_ROTATIONS + 6 * END_ROTATION_COUNT)
REL_POS = slice(RELATIVE_POSITIONS, RELATIVE_POSITIONS + 3 * RELATIVE_POSITION_COUNT)
WRIST_IN_CTRL = slice(WRIST_IN_CONTROLLER, WRIST_IN_CONTROLLER + 6)
TWIST = slice(TWISTS, TWISTS + 2 * TWIST_COUNT)

# The C# names of the constants above (const int Name, static readonly int[] NameTable).
CONDITION_LAYOUT_CS = {
    "Size": COND_DIM, "RestStart": REST_START, "RestSize": REST_SIZE, "HeadPosition": HEAD_POSITION,
    "HeadRot6D": HEAD_ROT6D, "HeadLinearVelocity": HEAD_LINEAR_VELOCITY, "HeadAngularVelocity": HEAD_ANGULAR_VELOCITY,
    "LeftRot6D": LEFT_ROT6D, "LeftAngularVelocity": LEFT_ANGULAR_VELOCITY, "RightRot6D": RIGHT_ROT6D,
    "RightAngularVelocity": RIGHT_ANGULAR_VELOCITY, "LeftPositionStart": LEFT_POS.start, "LeftPosition": LEFT_POSITION,
    "LeftLinearVelocity": LEFT_LINEAR_VELOCITY, "RightPositionStart": RIGHT_POS.start, "RightPosition": RIGHT_POSITION,
    "RightLinearVelocity": RIGHT_LINEAR_VELOCITY, "PositionComponentSize": POSITION_COMPONENT_SIZE,
    "MaskStart": MASK_START, "LeftMask": LEFT_MASK, "RightMask": RIGHT_MASK, "BodyStart": BODY_START,
    "BodySize": BODY_SIZE, "Height": HEIGHT,
}
SAMPLE_LAYOUT_CS = {
    "Size": X_DIM, "Contacts": CONTACT_START, "ContactCount": CONTACT_COUNT, "PelvisPosition": PELVIS_POSITION,
    "TorsoRotations": TORSO_ROTATIONS, "TorsoRotationCount": TORSO_ROTATION_COUNT, "EndRotations": END_ROTATIONS,
    "EndRotationCount": END_ROTATION_COUNT, "RelativePositions": RELATIVE_POSITIONS,
    "RelativePositionCount": RELATIVE_POSITION_COUNT, "WristInController": WRIST_IN_CONTROLLER, "Twists": TWISTS,
    "TwistCount": TWIST_COUNT,
    "ContactJointTable": CONTACT_JOINTS, "TorsoJointTable": TORSO_ROT_JOINTS, "EndJointTable": END_ROT_JOINTS,
    "RelativeJointTable": REL_POS_JOINTS, "TwistJointTable": TWIST_JOINTS,
}
