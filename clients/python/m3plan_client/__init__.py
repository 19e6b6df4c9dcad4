"""Python client of the m3plan planning service (proto/m3plan/v1).

    from m3plan_client import PlannerClient
    with PlannerClient("127.0.0.1:50051") as client:
        plan = client.plan("b", time_limit_s=30)

The generated stubs (m3plan.v1.*_pb2, m3plan_health.v1.health_pb2) must be importable: see
clients/python/README.md.
"""

from ._stubs import health_pb2, planner_pb2, types_pb2
from .client import (
    SERVICE_CONFIG,
    PlannerClient,
    ResolveStream,
    dynamic_obstacle,
    lacks_uploaded_model,
    read_robot_model,
    resolve_query,
    self_contained_scene,
)
from .paths import BasePath, ObjectPath, sample_times
from .poses import as_pose, interpolate_pose, make_pose, pose_to_xyzrpy, quaternion_from_rpy, rpy_from_quaternion

__all__ = [
    "PlannerClient",
    "ResolveStream",
    "SERVICE_CONFIG",
    "BasePath",
    "ObjectPath",
    "as_pose",
    "dynamic_obstacle",
    "health_pb2",
    "interpolate_pose",
    "lacks_uploaded_model",
    "make_pose",
    "planner_pb2",
    "pose_to_xyzrpy",
    "quaternion_from_rpy",
    "read_robot_model",
    "resolve_query",
    "rpy_from_quaternion",
    "self_contained_scene",
    "sample_times",
    "types_pb2",
]
