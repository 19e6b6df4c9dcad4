"""The generated gRPC stubs, imported once with a message saying where they come from.

The build generates them (target ``m3plan_python_stubs``) into ``build/clients/python/generated``,
which must be on ``sys.path`` (e.g. via ``PYTHONPATH``) next to this package.
"""

try:
    from m3plan.v1 import planner_pb2, planner_pb2_grpc, types_pb2
    from m3plan_health.v1 import health_pb2, health_pb2_grpc
except ImportError as error:  # pragma: no cover - depends on the environment
    raise ImportError(
        "m3plan_client needs the generated stubs (m3plan.v1, m3plan_health.v1): build the CMake target "
        "m3plan_python_stubs and put <build>/clients/python/generated on PYTHONPATH"
    ) from error

__all__ = ["planner_pb2", "planner_pb2_grpc", "types_pb2", "health_pb2", "health_pb2_grpc"]
