"""The pedestrian experiment: while the team follows a plan, a person walks across one robot's
base path, and the fleet manager streams ResolveRedundancy at a fixed rate of simulated time with
the person as a DynamicObstacle.

The person crosses *behind* the robot (after its planned base has passed the crossing point): the
object's path is fixed, so only the robot can make room, and a person crossing ahead of the team
would walk into the object. How far behind is chosen so that the person's closest approach to the
robot's *planned* base is `miss_distance_m` (centre to centre): close enough to matter, and the
robot may move away from its plan to keep clear. The person also keeps clear of the robot's arm
and the object it holds (approximated by the line from the planned base to the object's centre):
the robot cannot move those out of the way, so a person walking into them would test nothing but
the object's path.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from ._stubs import planner_pb2, types_pb2
from .client import PlannerClient, dynamic_obstacle, resolve_query
from .paths import BasePath, ObjectPath, sample_times

Point2 = tuple[float, float]
Point3 = tuple[float, float, float]


@dataclass(frozen=True)
class Pedestrian:
    """A person walking a straight line at constant velocity, seen as a sphere."""

    origin: Point2  # ground position at t = 0 [m]
    velocity: Point2  # [m/s]
    radius_m: float = 0.3
    height_m: float = 1.0  # centre of the sphere above the ground: the torso [m]
    name: str = "pedestrian"

    def ground_position(self, t: float) -> Point2:
        """Where the person is at time t [s], on the ground plane [m]."""
        return (self.origin[0] + self.velocity[0] * t, self.origin[1] + self.velocity[1] * t)

    def position(self, t: float) -> Point3:
        """The sphere's centre at time t [s] [m]."""
        x, y = self.ground_position(t)
        return (x, y, self.height_m)

    def obstacle(self, t: float) -> types_pb2.DynamicObstacle:
        """The person at time t as the server's DynamicObstacle."""
        return dynamic_obstacle(self.position(t), self.radius_m, self.name)


@dataclass(frozen=True)
class Crossing:
    """Where and when the person crosses a robot's planned base path."""

    robot: str
    point: Point2  # on the robot's planned base path [m]
    robot_time_s: float  # when the planned base is at the point [s]
    pedestrian_time_s: float  # when the person is at the point (later: behind the robot) [s]
    planned_miss_m: float  # closest approach of the person to the planned base, centre to centre [m]
    pedestrian: Pedestrian


def choose_crossing(
    plan: planner_pb2.PlanObjectPathResponse,
    robot: str,
    *,
    speed_mps: float = 1.0,
    radius_m: float = 0.3,
    height_m: float = 1.0,
    miss_distance_m: float = 1.0,
    clear_distance_m: float = 2.0,  # > safe distance 1 m + radius 0.3 m + half the base's diagonal
    passing_s: float = 3.0,
    recovery_s: float = 4.0,
    lead_in_s: float = 4.0,
    rate_hz: float = 20.0,
    arm_clearance_m: float = 0.5,
) -> Crossing:
    """A person walking at `speed_mps` across `robot`'s planned base path, at right angles to the
    base's direction of travel, from the side away from the object, behind the robot.

    Candidate crossing points are the planned base positions every 0.25 s from `lead_in_s` on.
    A candidate qualifies when the person, `passing_s` after its closest approach to the robot's
    planned base, is beyond `clear_distance_m` of it (centre to centre) and stays so for
    `recovery_s` before the goal, never comes within `miss_distance_m` of another robot's
    planned base, and keeps its surface `arm_clearance_m` from the line between the robot's
    planned base and the object's centre (where its arm and the held object are). Of those, the
    one with the best worst planned f_RC of the robot from 2 s before the crossing until the end
    of the recovery is chosen: where static obstacles leave the robot the most room, so a drop of
    f_RC is the person's doing.
    """
    object_path = ObjectPath(plan)
    times = sample_times(object_path.duration_s, rate_hz)
    bases = {t.robot: BasePath(plan, t.robot) for t in plan.trajectories}
    if robot not in bases:
        raise ValueError(f"the plan has no trajectory for robot {robot!r} (robots: {', '.join(bases)})")
    planned = {name: [path.position_at(t) for t in times] for name, path in bases.items()}
    held_at = [(pose.position.x, pose.position.y) for pose in (object_path.pose_at(t) for t in times)]
    metric_times, metric_values = _planned_metric(plan, robot)
    best: tuple[float, Crossing] | None = None
    for robot_time in sample_times(object_path.duration_s, 4.0):
        if robot_time < lead_in_s:
            continue
        crossing = _crossing_at(object_path, bases[robot], robot_time, speed_mps, radius_m, height_m,
                                times, planned[robot], miss_distance_m)
        if crossing is None:
            continue
        distances = [_distance(crossing.pedestrian.ground_position(t), p) for t, p in zip(times, planned[robot])]
        closest = min(range(len(times)), key=distances.__getitem__)
        passed = times[closest] + passing_s
        if passed + recovery_s > times[-1]:
            continue  # no time left to see the robot recover
        if any(d <= clear_distance_m for t, d in zip(times, distances) if passed <= t <= passed + recovery_s):
            continue
        if any(
            _distance(crossing.pedestrian.ground_position(t), p) < miss_distance_m
            for name, positions in planned.items()
            if name != robot
            for t, p in zip(times, positions)
        ):
            continue
        if any(
            _segment_distance(crossing.pedestrian.ground_position(t), p, held) < radius_m + arm_clearance_m
            for t, p, held in zip(times, planned[robot], held_at)
        ):
            continue
        calm = min(v for t, v in zip(metric_times, metric_values) if robot_time - 2.0 <= t <= passed + recovery_s)
        if best is None or calm > best[0]:
            best = (calm, crossing)
    if best is None:
        raise ValueError(f"no crossing of robot {robot!r}'s base path lets the person pass {miss_distance_m} m "
                         f"behind it, clear of its arm, and get clear within {passing_s} s")
    return best[1]


def _crossing_at(
    object_path: ObjectPath,
    base: BasePath,
    robot_time: float,
    speed_mps: float,
    radius_m: float,
    height_m: float,
    times: Sequence[float],
    planned: Sequence[Point2],
    miss_distance_m: float,
) -> Crossing | None:
    """The crossing of the base path at its position at `robot_time` whose closest approach to the
    planned base is `miss_distance_m`; None where the base does not move."""
    point = base.position_at(robot_time)
    ahead, behind = base.position_at(robot_time + 0.5), base.position_at(robot_time - 0.5)
    tangent = (ahead[0] - behind[0], ahead[1] - behind[1])
    length = math.hypot(*tangent)
    if length < 1e-3:
        return None
    normal = (-tangent[1] / length, tangent[0] / length)
    held = object_path.pose_at(robot_time).position
    if normal[0] * (held.x - point[0]) + normal[1] * (held.y - point[1]) < 0:
        normal = (-normal[0], -normal[1])  # walk from the outer side towards the object's lane
    velocity = (speed_mps * normal[0], speed_mps * normal[1])

    def walker(lag_s: float) -> Pedestrian:
        t = robot_time + lag_s
        origin = (point[0] - velocity[0] * t, point[1] - velocity[1] * t)
        return Pedestrian(origin=origin, velocity=velocity, radius_m=radius_m, height_m=height_m)

    def miss(lag_s: float) -> float:
        person = walker(lag_s)
        return min(_distance(person.ground_position(t), p) for t, p in zip(times, planned))

    # The miss distance grows with the lag (0 at lag 0): bracket the target, then bisect.
    high = 1.0
    while miss(high) < miss_distance_m:
        high *= 2
        if high > 60.0:
            return None
    low = 0.0
    for _ in range(30):
        middle = (low + high) / 2
        low, high = (middle, high) if miss(middle) < miss_distance_m else (low, middle)
    return Crossing(
        robot=base.robot,
        point=point,
        robot_time_s=robot_time,
        pedestrian_time_s=robot_time + high,
        planned_miss_m=miss(high),
        pedestrian=walker(high),
    )


def _planned_metric(plan: planner_pb2.PlanObjectPathResponse, robot: str) -> tuple[list[float], list[float]]:
    """The robot's planned f_RC at each waypoint, with the waypoints' times."""
    metrics = next((m for m in plan.metrics if m.robot == robot), None)
    if metrics is None or len(metrics.waypoints) != len(plan.object_path):
        raise ValueError(f"the plan has no per-waypoint metrics for robot {robot!r}")
    return [w.time_from_start_s for w in plan.object_path], [m.value for m in metrics.waypoints]


@dataclass(frozen=True)
class StreamSample:
    """One step of the control loop: the person then and every robot's answer."""

    time_s: float
    pedestrian: Point3 | None  # the sphere's centre [m]; None without a person
    results: dict[str, planner_pb2.ResolveResult]  # by robot


def stream_along_path(
    client: PlannerClient,
    problem_id: str,
    plan: planner_pb2.PlanObjectPathResponse,
    *,
    rate_hz: float = 20.0,
    pedestrian: Pedestrian | None = None,
    safe_distance_m: float = 1.0,
    max_evaluations: int = 0,
) -> list[StreamSample]:
    """Follows the plan's object path at `rate_hz` of simulated time on one ResolveRedundancyStream,
    every robot resolved at each step, with `pedestrian` (if any) where it is then.

    Each robot starts from its planned start; afterwards the stream's warm start is used, so
    the robots react to the person instead of replaying the plan.
    """
    object_path = ObjectPath(plan)
    starts = {t.robot: list(t.points[0].positions) for t in plan.trajectories}
    samples: list[StreamSample] = []
    options = {"dynamic_safe_distance_m": safe_distance_m, "max_evaluations": max_evaluations}
    with client.resolve_stream(problem_id, **options) as stream:
        for step, t in enumerate(sample_times(object_path.duration_s, rate_hz)):
            pose = object_path.pose_at(t)
            queries = [resolve_query(r, pose, current=q if step == 0 else None) for r, q in starts.items()]
            obstacles = [pedestrian.obstacle(t)] if pedestrian else []
            response = stream.resolve(queries, obstacles, request_id=f"step-{step}")
            samples.append(
                StreamSample(
                    time_s=t,
                    pedestrian=pedestrian.position(t) if pedestrian else None,
                    results={result.robot: result for result in response.results},
                )
            )
    return samples


@dataclass(frozen=True)
class RobotStep:
    """The crossing robot at one step, with the run without the person at the same time."""

    time_s: float
    status: str  # ResolveStatus name
    f_rc: float
    dexterity: float  # μ
    formation: float  # F
    clearance: float  # B
    baseline_f_rc: float  # f_RC at this time without the person
    baseline_dexterity: float
    dynamic_clearance_m: float | None  # the server's base clearance to the person; None if unset
    centre_distance_m: float  # base centre to the person's centre, on the ground [m]
    position_residual_m: float


@dataclass(frozen=True)
class PedestrianRun:
    """The experiment's outcome: the same control loop without and with the person."""

    crossing: Crossing
    safe_distance_m: float
    baseline: list[StreamSample]
    samples: list[StreamSample]

    def steps(self) -> list[RobotStep]:
        """The crossing robot's step by step record."""
        robot = self.crossing.robot
        rows = []
        for with_person, without in zip(self.samples, self.baseline):
            result, reference = with_person.results[robot], without.results[robot]
            base = (result.configuration.values[0], result.configuration.values[1])
            person = self.crossing.pedestrian.ground_position(with_person.time_s)
            rows.append(
                RobotStep(
                    time_s=with_person.time_s,
                    status=planner_pb2.ResolveStatus.Name(result.status),
                    f_rc=result.metric.value,
                    dexterity=result.metric.dexterity,
                    formation=result.metric.formation,
                    clearance=result.metric.clearance,
                    baseline_f_rc=reference.metric.value,
                    baseline_dexterity=reference.metric.dexterity,
                    dynamic_clearance_m=(
                        result.dynamic_clearance_m if result.HasField("dynamic_clearance_m") else None
                    ),
                    centre_distance_m=_distance(base, person),
                    position_residual_m=result.position_residual_m,
                )
            )
        return rows

    def encounter(self) -> tuple[float, float] | None:
        """The first and last time [s] the server saw the person within the safe distance of the
        crossing robot's base (None if it never did); the person has passed after the last."""
        near = [
            s.time_s
            for s in self.steps()
            if s.dynamic_clearance_m is not None and s.dynamic_clearance_m < self.safe_distance_m
        ]
        return (near[0], near[-1]) if near else None


def run_pedestrian_experiment(
    client: PlannerClient,
    problem_id: str,
    plan: planner_pb2.PlanObjectPathResponse,
    robot: str,
    *,
    rate_hz: float = 20.0,
    speed_mps: float = 1.0,
    radius_m: float = 0.3,
    miss_distance_m: float = 1.0,
    safe_distance_m: float = 1.0,
) -> PedestrianRun:
    """Chooses the crossing (choose_crossing), then runs the control loop along the plan without
    the person (the baseline) and with it."""
    crossing = choose_crossing(
        plan, robot, speed_mps=speed_mps, radius_m=radius_m, miss_distance_m=miss_distance_m, rate_hz=rate_hz
    )
    run = dict(rate_hz=rate_hz, safe_distance_m=safe_distance_m)
    baseline = stream_along_path(client, problem_id, plan, **run)
    samples = stream_along_path(client, problem_id, plan, pedestrian=crossing.pedestrian, **run)
    return PedestrianRun(crossing=crossing, safe_distance_m=safe_distance_m, baseline=baseline, samples=samples)


def _distance(a: Sequence[float], b: Sequence[float]) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


def _segment_distance(point: Sequence[float], a: Sequence[float], b: Sequence[float]) -> float:
    """The ground distance from `point` to the segment from `a` to `b`."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 < 1e-12 else max(0.0, min(1.0, ((point[0] - a[0]) * dx + (point[1] - a[1]) * dy) / length2))
    return _distance(point, (a[0] + t * dx, a[1] + t * dy))
