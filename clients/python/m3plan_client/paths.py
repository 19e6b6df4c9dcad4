"""A plan's paths as functions of time: the object's pose and each robot's planned base position."""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence

from ._stubs import planner_pb2, types_pb2
from .poses import interpolate_pose


def sample_times(duration_s: float, rate_hz: float) -> list[float]:
    """0, 1/rate, 2/rate, … up to `duration_s`, which ends the list even off the grid."""
    if rate_hz <= 0:
        raise ValueError("rate_hz must be > 0")
    steps = int(math.floor(duration_s * rate_hz + 1e-9))
    times = [k / rate_hz for k in range(steps + 1)]
    if duration_s - times[-1] > 1e-9:
        times.append(duration_s)
    return times


def _segment(times: Sequence[float], t: float) -> tuple[int, float]:
    """(i, s): t lies a fraction s of the way from times[i] to times[i + 1] (clamped to the ends)."""
    if t <= times[0] or len(times) == 1:
        return 0, 0.0
    if t >= times[-1]:
        return len(times) - 2, 1.0
    i = bisect.bisect_right(times, t) - 1
    span = times[i + 1] - times[i]
    return i, (t - times[i]) / span if span > 0 else 0.0


class ObjectPath:
    """The object's pose along a plan's object path, between waypoints linear in position and
    slerped in rotation."""

    def __init__(self, plan: planner_pb2.PlanObjectPathResponse) -> None:
        if len(plan.object_path) == 0:
            raise ValueError("the plan has no object path (status %s)" % planner_pb2.PlanStatus.Name(plan.status))
        self._times = [w.time_from_start_s for w in plan.object_path]
        self._poses = [w.pose for w in plan.object_path]

    @property
    def duration_s(self) -> float:
        """Time from the start to the goal [s]."""
        return self._times[-1]

    def pose_at(self, t: float) -> types_pb2.Pose:
        """The object's pose at time t [s] (the start before 0, the goal after the end)."""
        if len(self._poses) == 1:
            return self._poses[0]
        i, s = _segment(self._times, t)
        return interpolate_pose(self._poses[i], self._poses[i + 1], s)


class BasePath:
    """One robot's planned base position (x, y) along a plan's joint trajectory."""

    def __init__(self, plan: planner_pb2.PlanObjectPathResponse, robot: str) -> None:
        trajectory = next((t for t in plan.trajectories if t.robot == robot), None)
        if trajectory is None or len(trajectory.points) == 0:
            names = ", ".join(t.robot for t in plan.trajectories)
            raise ValueError(f"the plan has no trajectory for robot {robot!r} (robots: {names})")
        self.robot = robot
        self._times = [p.time_from_start_s for p in trajectory.points]
        self._xy = [(p.positions[0], p.positions[1]) for p in trajectory.points]

    @property
    def duration_s(self) -> float:
        return self._times[-1]

    def position_at(self, t: float) -> tuple[float, float]:
        """The base's planned (x, y) [m] at time t [s]."""
        if len(self._xy) == 1:
            return self._xy[0]
        i, s = _segment(self._times, t)
        (x0, y0), (x1, y1) = self._xy[i], self._xy[i + 1]
        return (x0 + s * (x1 - x0), y0 + s * (y1 - y0))
