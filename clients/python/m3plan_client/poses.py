"""Pose messages from and to (x, y, z, roll, pitch, yaw), and poses between two poses.

The rotation is R = Rz(yaw) · Ry(pitch) · Rx(roll), the convention of the problem files and of
``m3plan::makePose``; quaternions are Hamilton (x, y, z, w), like ``m3plan.v1.Quaternion``.
"""

from __future__ import annotations

import math
from typing import Sequence, Tuple, Union

from ._stubs import types_pb2

Quaternion = Tuple[float, float, float, float]  # (x, y, z, w)
XyzRpy = Tuple[float, float, float, float, float, float]
PoseLike = Union["types_pb2.Pose", Sequence[float]]


def quaternion_from_rpy(roll: float, pitch: float, yaw: float) -> Quaternion:
    """The unit quaternion (x, y, z, w) of Rz(yaw) · Ry(pitch) · Rx(roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def rpy_from_quaternion(x: float, y: float, z: float, w: float) -> Tuple[float, float, float]:
    """(roll, pitch, yaw) with R = Rz(yaw) · Ry(pitch) · Rx(roll); pitch in [-π/2, π/2].

    The quaternion is normalised first; an all-zero one (an unset orientation) is the identity.
    """
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    if norm == 0.0:
        return (0.0, 0.0, 0.0)
    x, y, z, w = x / norm, y / norm, z / norm, w / norm
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return (roll, pitch, yaw)


def make_pose(x: float, y: float, z: float, roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0) -> types_pb2.Pose:
    """A Pose message at (x, y, z) [m] rotated by Rz(yaw) · Ry(pitch) · Rx(roll) [rad]."""
    qx, qy, qz, qw = quaternion_from_rpy(roll, pitch, yaw)
    return types_pb2.Pose(
        position=types_pb2.Vector3(x=x, y=y, z=z),
        orientation=types_pb2.Quaternion(x=qx, y=qy, z=qz, w=qw),
    )


def pose_to_xyzrpy(pose: types_pb2.Pose) -> XyzRpy:
    """(x, y, z, roll, pitch, yaw) of a Pose message; an unset orientation is the identity."""
    p, q = pose.position, pose.orientation
    return (p.x, p.y, p.z) + rpy_from_quaternion(q.x, q.y, q.z, q.w)


def as_pose(pose: PoseLike) -> types_pb2.Pose:
    """A Pose message from a Pose or from six numbers (x, y, z, roll, pitch, yaw)."""
    if isinstance(pose, types_pb2.Pose):
        return pose
    values = [float(v) for v in pose]
    if len(values) != 6:
        raise ValueError(f"a pose needs 6 numbers (x, y, z, roll, pitch, yaw), got {len(values)}")
    return make_pose(*values)


def interpolate_pose(a: types_pb2.Pose, b: types_pb2.Pose, s: float) -> types_pb2.Pose:
    """The pose a fraction s ∈ [0, 1] of the way from a to b: linear in position, slerp in rotation."""
    pa, pb = a.position, b.position
    qa = _unit(a.orientation)
    qb = _unit(b.orientation)
    dot = sum(u * v for u, v in zip(qa, qb))
    if dot < 0.0:  # the shorter way round
        qb, dot = tuple(-v for v in qb), -dot
    if dot > 0.9995:  # nearly equal: lerp avoids dividing by sin(θ) ≈ 0
        q = tuple(u + s * (v - u) for u, v in zip(qa, qb))
    else:
        theta = math.acos(dot)
        wa, wb = math.sin((1 - s) * theta) / math.sin(theta), math.sin(s * theta) / math.sin(theta)
        q = tuple(wa * u + wb * v for u, v in zip(qa, qb))
    qx, qy, qz, qw = _normalised(q)
    return types_pb2.Pose(
        position=types_pb2.Vector3(x=pa.x + s * (pb.x - pa.x), y=pa.y + s * (pb.y - pa.y), z=pa.z + s * (pb.z - pa.z)),
        orientation=types_pb2.Quaternion(x=qx, y=qy, z=qz, w=qw),
    )


def _unit(q: types_pb2.Quaternion) -> Quaternion:
    if q.x == q.y == q.z == q.w == 0.0:  # unset: the identity
        return (0.0, 0.0, 0.0, 1.0)
    return _normalised((q.x, q.y, q.z, q.w))


def _normalised(q: Sequence[float]) -> Quaternion:
    norm = math.sqrt(sum(v * v for v in q))
    return (q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm)
