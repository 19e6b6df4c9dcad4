"""A typed client of the m3plan planning service (m3plan.v1.Planner and grpc.health.v1.Health).

Calls return the response messages of proto/m3plan/v1/planner.proto. A call the server refuses
raises ``grpc.RpcError``: ``error.code()`` is the status (INVALID_ARGUMENT, NOT_FOUND, …) and
``error.details()`` the server's message naming the field or the unknown thing; a server with
tokens refuses a Planner call without a valid one as UNAUTHENTICATED.
"""

from __future__ import annotations

import collections
import json
import os
import queue
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any
from xml.etree import ElementTree

import grpc
import yaml
from google.protobuf import json_format
from google.protobuf.message import Message

from ._stubs import health_pb2, health_pb2_grpc, planner_pb2, planner_pb2_grpc, types_pb2
from .poses import PoseLike, as_pose

# A query: a ResolveQuery, or its fields as keywords, e.g. {"robot": "r1", "object_pose": (x, y, z, r, p, y)}.
QueryLike = planner_pb2.ResolveQuery | Mapping[str, Any]
ObstacleLike = types_pb2.DynamicObstacle | Mapping[str, Any]
ProgressCallback = Callable[[planner_pb2.PlanProgress], None]
# A problem to send: a problem file (uploaded with upload_scene) or an InlineProblem.
SceneLike = str | os.PathLike[str] | planner_pb2.InlineProblem

# Plans and octrees can be large: no client-side message limit (the server has its own).
_CHANNEL_OPTIONS = [("grpc.max_receive_message_length", -1), ("grpc.max_send_message_length", -1)]
# The C++ CLI's service config (clients/cli/planner_client.cpp, channelServiceConfig): any replica
# serves any request, so calls go round robin over every address of the target (e.g.
# "ipv4:10.0.0.1:50051,10.0.0.2:50051", or a DNS name with several records), and a call refused
# as UNAVAILABLE (a replica down or draining) is retried, on another replica.
SERVICE_CONFIG = json.dumps(
    {
        "loadBalancingConfig": [{"round_robin": {}}],
        "methodConfig": [
            {
                "name": [{"service": "m3plan.v1.Planner"}],
                "retryPolicy": {
                    "maxAttempts": 4,
                    "initialBackoff": "0.1s",
                    "maxBackoff": "1s",
                    "backoffMultiplier": 2,
                    "retryableStatusCodes": ["UNAVAILABLE"],
                },
            }
        ],
    }
)
# Where a package:// reference's package is looked for after the description's `packages:`, in order.
_PACKAGE_PATHS = ("M3PLAN_PACKAGE_PATH", "ROS_PACKAGE_PATH")
# The bearer token's environment variable when the constructor is given none (as the C++ CLI).
_TOKEN_ENV = "M3PLAN_TOKEN"


def resolve_query(
    robot: str,
    object_pose: PoseLike | None = None,
    *,
    grasp_pose: PoseLike | None = None,
    current: Sequence[float] | None = None,
) -> planner_pb2.ResolveQuery:
    """One robot to resolve: where it holds the object (the object's pose, or its grasp pose) and,
    optionally, its configuration now (the warm start; on a stream, needed only the first time)."""
    if (object_pose is None) == (grasp_pose is None):
        raise ValueError("resolve_query: give exactly one of object_pose and grasp_pose")
    query = planner_pb2.ResolveQuery(robot=robot)
    if object_pose is not None:
        query.object_pose.CopyFrom(as_pose(object_pose))
    else:
        query.grasp_pose.CopyFrom(as_pose(grasp_pose))
    if current is not None:
        query.current.values.extend(current)
    return query


def dynamic_obstacle(position: Sequence[float], radius_m: float, obstacle_id: str = "") -> types_pb2.DynamicObstacle:
    """A moving obstacle where it is now: a sphere at `position` (x, y, z) [m] of `radius_m` [m]."""
    x, y, z = (float(v) for v in position)
    return types_pb2.DynamicObstacle(id=obstacle_id, position=types_pb2.Vector3(x=x, y=y, z=z), radius_m=radius_m)


class PlannerClient:
    """A connection to an m3plan-server.

    ``address`` is a gRPC target: one server ("127.0.0.1:50051") or several replicas
    ("ipv4:127.0.0.1:5001,127.0.0.1:5002", "dns:///m3plan.ns.svc.cluster.local:50051"), which
    calls go to round robin (SERVICE_CONFIG). ``timeout`` is the deadline of each call in seconds
    (None: no deadline); a plan needs one longer than its ``time_limit_s``. Usable as a context
    manager, which closes the channel.

    Security, as the C++ CLI's --tls-ca, --tls-cert, --tls-key and --token-file (docs/server.md,
    "Security"): ``tls_ca``, the PEM file of the CA that signed the server's certificate, makes
    the channel TLS (else it is plaintext); ``tls_cert`` and ``tls_key``, a PEM client certificate
    and its key, are for a server that requires them (mutual TLS). ``token`` is sent with every
    Planner call as ``authorization: Bearer <token>`` (health checks go without: the server
    needs none for them); None takes $M3PLAN_TOKEN, an empty token sends none. A PEM file that
    does not exist raises FileNotFoundError, one that is unreadable or not PEM ValueError, each
    naming the argument and the path.
    """

    def __init__(
        self,
        address: str,
        timeout: float | None = None,
        *,
        tls_ca: str | os.PathLike[str] | None = None,
        tls_cert: str | os.PathLike[str] | None = None,
        tls_key: str | os.PathLike[str] | None = None,
        token: str | None = None,
    ) -> None:
        self.address = address
        self.timeout = timeout
        options = [*_CHANNEL_OPTIONS, ("grpc.service_config", SERVICE_CONFIG)]
        credentials = _channel_credentials(tls_ca, tls_cert, tls_key)
        if credentials is None:
            self._channel = grpc.insecure_channel(address, options=options)
        else:
            self._channel = grpc.secure_channel(address, credentials, options=options)
        token = (os.environ.get(_TOKEN_ENV, "") if token is None else token).strip()
        # The token goes on the Planner stub's calls only, by an interceptor: every call, unary or
        # streamed, carries it, and the health stub's calls, on the channel itself, do not.
        planner_channel = grpc.intercept_channel(self._channel, _BearerToken(token)) if token else self._channel
        self._planner = planner_pb2_grpc.PlannerStub(planner_channel)
        self._health = health_pb2_grpc.HealthStub(self._channel)

    def close(self) -> None:
        """Closes the channel; open streams end."""
        self._channel.close()

    def __enter__(self) -> PlannerClient:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def wait_until_ready(self, timeout: float = 10.0) -> None:
        """Blocks until the channel is connected; raises grpc.FutureTimeoutError after `timeout` s."""
        grpc.channel_ready_future(self._channel).result(timeout=timeout)

    # -- service state ---------------------------------------------------------------------------

    def health(self, service: str = "") -> str:
        """The grpc.health.v1 serving status of `service` (empty: the server) by name, e.g. "SERVING"."""
        response = self._health.Check(health_pb2.HealthCheckRequest(service=service), timeout=self.timeout)
        return health_pb2.HealthCheckResponse.ServingStatus.Name(response.status)

    def server_info(self) -> planner_pb2.GetServerInfoResponse:
        """The server's version, limits and load."""
        return self._planner.GetServerInfo(planner_pb2.GetServerInfoRequest(), timeout=self.timeout)

    def list_problems(self) -> list[planner_pb2.ProblemInfo]:
        """The loaded problems."""
        return list(self._planner.ListProblems(planner_pb2.ListProblemsRequest(), timeout=self.timeout).problems)

    def list_robots(self) -> list[planner_pb2.RobotInfo]:
        """The loaded robot models."""
        return list(self._planner.ListRobots(planner_pb2.ListRobotsRequest(), timeout=self.timeout).robots)

    def list_environments(self) -> list[planner_pb2.EnvironmentInfo]:
        """The loaded environments."""
        request = planner_pb2.ListEnvironmentsRequest()
        return list(self._planner.ListEnvironments(request, timeout=self.timeout).environments)

    def list_plugins(self) -> planner_pb2.ListPluginsResponse:
        """The sampler and metric plugins that loaded, and the libraries that were refused."""
        return self._planner.ListPlugins(planner_pb2.ListPluginsRequest(), timeout=self.timeout)

    def list_planners(self) -> planner_pb2.ListPlannersResponse:
        """The OMPL planners and the frameworks PlanObjectPath accepts."""
        return self._planner.ListPlanners(planner_pb2.ListPlannersRequest(), timeout=self.timeout)

    # -- models ----------------------------------------------------------------------------------

    def load_robot(self, description: str | os.PathLike[str]) -> planner_pb2.LoadRobotModelResponse:
        """Uploads a robot description YAML, the URDF its `urdf:` key names (relative to it) and the
        collision meshes and SRDF they name (see read_robot_model)."""
        source = read_robot_model(description)
        return self._planner.LoadRobotModel(planner_pb2.LoadRobotModelRequest(source=source), timeout=self.timeout)

    def load_environment(
        self, octree: str | os.PathLike[str], name: str | None = None
    ) -> planner_pb2.LoadEnvironmentResponse:
        """Uploads an OctoMap .bt/.ot file; its name defaults to the file's stem."""
        source = _octree_source(Path(octree), name)
        return self._planner.LoadEnvironment(planner_pb2.LoadEnvironmentRequest(source=source), timeout=self.timeout)

    def upload_scene(self, path: str | os.PathLike[str]) -> planner_pb2.InlineProblem:
        """Uploads what a problem file refers to and returns the problem to send with a request.

        Every distinct `team[].robot` (a robot description, relative to the problem file) is
        loaded with its URDF, collision meshes and SRDF (load_robot), and `environment.file` (an
        octree) when set; each is loaded by content, so a model the server has already costs
        nothing. The returned InlineProblem has the file's YAML and `references` from each
        reference as written to the loaded ID.

        Behind several replicas the uploads and a later call may reach different ones: the plan
        methods then send the scene whole (self_contained_scene) instead.
        """
        scene = Path(path)
        problem = planner_pb2.InlineProblem(problem_yaml=scene.read_text(encoding="utf-8"))
        for kind, ref, file in _scene_models(scene, problem.problem_yaml):
            if kind == "robot":
                problem.references[ref] = self.load_robot(file).robot_id
            else:
                problem.references[ref] = self.load_environment(file).environment_id
        return problem

    def load_problem(self, scene: SceneLike) -> planner_pb2.LoadProblemResponse:
        """Loads a problem (a problem file, uploaded with upload_scene, or an InlineProblem)."""
        request = planner_pb2.LoadProblemRequest(problem=self._inline(scene))
        return self._planner.LoadProblem(request, timeout=self.timeout)

    # -- planning --------------------------------------------------------------------------------

    def plan(
        self,
        problem_id: str | None = None,
        scene: SceneLike | None = None,
        **options: Any,
    ) -> planner_pb2.PlanObjectPathResponse:
        """Plans a loaded problem (`problem_id`: ID or name) or a `scene` (a problem file, uploaded
        first, or an InlineProblem). `options` are PlanObjectPathRequest fields, e.g.
        ``time_limit_s=30, seed=2, planner="RRTstar", metric="manipulability",
        goal_object_pose=(x, y, z, roll, pitch, yaw), start_configurations=[q1, q2]``.

        A plan that ran returns its status (PLAN_STATUS_SOLVED, …); one that could not run raises
        grpc.RpcError. A problem file whose uploads reached another replica than the plan (NOT_FOUND
        naming an uploaded ID) is planned once more, with its models in the request
        (self_contained_scene)."""
        request = self._plan_request(problem_id, scene, options)
        try:
            return self._planner.PlanObjectPath(request, timeout=self.timeout)
        except grpc.RpcError as error:
            retry = self._with_models(request, scene, error)
            if retry is None:
                raise
        return self._planner.PlanObjectPath(retry, timeout=self.timeout)

    def plan_with_progress(
        self,
        problem_id: str | None = None,
        scene: SceneLike | None = None,
        on_progress: ProgressCallback | None = None,
        **options: Any,
    ) -> planner_pb2.PlanObjectPathResponse:
        """plan() over PlanObjectPathStream: `on_progress` gets each PlanProgress (5 Hz) while the
        plan runs; the result is returned."""
        result: planner_pb2.PlanObjectPathResponse | None = None
        for event in self.plan_events(problem_id, scene, **options):
            if event.HasField("progress"):
                if on_progress is not None:
                    on_progress(event.progress)
            elif event.HasField("result"):
                result = event.result
        if result is None:
            raise RuntimeError("PlanObjectPathStream ended without a result")
        return result

    def plan_events(
        self,
        problem_id: str | None = None,
        scene: SceneLike | None = None,
        **options: Any,
    ) -> Iterator[planner_pb2.PlanObjectPathEvent]:
        """The PlanObjectPathStream events as they come: progress, then the result. Stopping the
        iteration early (closing the generator) cancels the plan. A problem file is sent whole
        once more on a NOT_FOUND naming an uploaded ID, as by plan(); the server sends its QUEUED
        progress before it loads an inline problem, so the events then start again."""
        request = self._plan_request(problem_id, scene, options)
        try:
            yield from self._plan_stream(request)
            return
        except grpc.RpcError as error:
            retry = self._with_models(request, scene, error)
            if retry is None:
                raise
        yield from self._plan_stream(retry)

    # -- redundancy resolution -------------------------------------------------------------------

    def resolve(
        self,
        problem_id: str,
        queries: Iterable[QueryLike],
        obstacles: Iterable[ObstacleLike] = (),
        **options: Any,
    ) -> planner_pb2.ResolveRedundancyResponse:
        """Eq. (13) for one or more robots of a loaded problem: the configuration holding each
        query's grasp with the best f_RC, clear of `obstacles` (moving obstacles, now). Every query
        needs `current`. `options` are ResolveRedundancyRequest fields: metric, time_budget_s,
        max_evaluations, request_id, dynamic_safe_distance_m, motion_penalty."""
        request = resolve_request(problem_id, queries, obstacles, options)
        return self._planner.ResolveRedundancy(request, timeout=self.timeout)

    def resolve_stream(self, problem_id: str, timeout: float | None = None, **options: Any) -> ResolveStream:
        """Opens a ResolveRedundancyStream for a control loop on one problem (see ResolveStream).

        `options` are defaults of every request (ResolveRedundancyRequest fields); `timeout` is
        the deadline of the whole stream (None: none, the stream lasts as long as the loop)."""
        return ResolveStream(self._planner, problem_id, timeout, options)

    # -- helpers ---------------------------------------------------------------------------------

    def _inline(self, scene: SceneLike) -> planner_pb2.InlineProblem:
        return scene if isinstance(scene, planner_pb2.InlineProblem) else self.upload_scene(scene)

    def _plan_stream(self, request: planner_pb2.PlanObjectPathRequest) -> Iterator[planner_pb2.PlanObjectPathEvent]:
        call = self._planner.PlanObjectPathStream(request, timeout=self.timeout)
        try:
            yield from call
        finally:
            call.cancel()  # a no-op once the call has finished

    @staticmethod
    def _with_models(
        request: planner_pb2.PlanObjectPathRequest, scene: SceneLike | None, error: grpc.RpcError
    ) -> planner_pb2.PlanObjectPathRequest | None:
        """The request to send again after `error`: when `scene` is the problem file its
        inline_problem was uploaded from and the server lacks one of those uploads
        (lacks_uploaded_model, another replica got them), the request with the file sent whole
        (self_contained_scene); else None. A caller's InlineProblem or a problem ID is not retried."""
        if scene is None or isinstance(scene, planner_pb2.InlineProblem):
            return None
        if not lacks_uploaded_model(error, request.inline_problem):
            return None
        retry = planner_pb2.PlanObjectPathRequest()
        retry.CopyFrom(request)
        retry.inline_problem.CopyFrom(self_contained_scene(scene))
        return retry

    def _plan_request(
        self,
        problem_id: str | None,
        scene: SceneLike | None,
        options: Mapping[str, Any],
    ) -> planner_pb2.PlanObjectPathRequest:
        if (problem_id is None) == (scene is None):
            raise ValueError("plan: give exactly one of problem_id and scene")
        request = planner_pb2.PlanObjectPathRequest()
        if problem_id is not None:
            request.problem_id = problem_id
        else:
            request.inline_problem.CopyFrom(self._inline(scene))
        set_fields(request, options, exclude=("problem_id", "inline_problem"))
        return request


def _channel_credentials(
    tls_ca: str | os.PathLike[str] | None,
    tls_cert: str | os.PathLike[str] | None,
    tls_key: str | os.PathLike[str] | None,
) -> grpc.ChannelCredentials | None:
    """TLS credentials from the PEM files, or None (plaintext) without tls_ca."""
    if (tls_cert is None) != (tls_key is None):
        raise ValueError("PlannerClient: give tls_cert and tls_key together (a client certificate and its key)")
    if tls_ca is None:
        if tls_cert is not None:
            raise ValueError("PlannerClient: tls_cert and tls_key need tls_ca (the CA of the server's certificate)")
        return None
    return grpc.ssl_channel_credentials(
        root_certificates=_read_pem(tls_ca, "tls_ca"),
        private_key=_read_pem(tls_key, "tls_key"),
        certificate_chain=_read_pem(tls_cert, "tls_cert"),
    )


def _read_pem(path: str | os.PathLike[str] | None, argument: str) -> bytes | None:
    """The content of a PEM file (None for None). Raises FileNotFoundError when it does not exist
    and ValueError when it cannot be read or holds no PEM block, naming `argument` and the path."""
    if path is None:
        return None
    file = Path(path)
    try:
        pem = file.read_bytes()
    except FileNotFoundError:
        raise FileNotFoundError(f"{argument}: no file {file}") from None
    except OSError as error:
        raise ValueError(f"{argument} {file}: cannot read: {error.strerror or error}") from None
    if b"-----BEGIN " not in pem:
        raise ValueError(f"{argument} {file}: not a PEM file (no '-----BEGIN' line)")
    return pem


class _CallDetails(
    collections.namedtuple(
        "_CallDetails", ("method", "timeout", "metadata", "credentials", "wait_for_ready", "compression")
    ),
    grpc.ClientCallDetails,
):
    """A call's details with other metadata (grpc.ClientCallDetails has no constructor)."""


class _BearerToken(
    grpc.UnaryUnaryClientInterceptor,
    grpc.UnaryStreamClientInterceptor,
    grpc.StreamUnaryClientInterceptor,
    grpc.StreamStreamClientInterceptor,
):
    """Adds `authorization: Bearer <token>` to the metadata of every call on its channel."""

    def __init__(self, token: str) -> None:
        self._header = ("authorization", f"Bearer {token}")

    def _intercept(self, continuation: Callable[..., Any], details: grpc.ClientCallDetails, request: Any) -> Any:
        metadata = [*(details.metadata or ()), self._header]
        with_token = _CallDetails(
            details.method, details.timeout, metadata, details.credentials, details.wait_for_ready, details.compression
        )
        return continuation(with_token, request)  # `request`: the request, or the requests' iterator

    intercept_unary_unary = _intercept
    intercept_unary_stream = _intercept
    intercept_stream_unary = _intercept
    intercept_stream_stream = _intercept


class ResolveStream:
    """A ResolveRedundancyStream in lockstep: each resolve() sends one request and returns its
    response, on one open call.

    The server keeps each robot's last answer for the stream: after a robot's first query, its
    `current` may be left out and the warm start is the configuration it returned last. Close it
    (or use it as a context manager) to end the call.
    """

    _END = object()  # tells the request iterator that the stream is over

    def __init__(
        self,
        planner: planner_pb2_grpc.PlannerStub,
        problem_id: str,
        timeout: float | None,
        defaults: Mapping[str, Any],
    ) -> None:
        self.problem_id = problem_id
        self._defaults = dict(defaults)
        self._requests: queue.Queue[Any] = queue.Queue()
        # gRPC pulls requests from this iterator on its own thread, as they are queued.
        self._call = planner.ResolveRedundancyStream(iter(self._requests.get, self._END), timeout=timeout)
        self._responses: Iterator[planner_pb2.ResolveRedundancyResponse] = self._call
        self._closed = False

    def resolve(
        self, queries: Iterable[QueryLike], obstacles: Iterable[ObstacleLike] = (), **options: Any
    ) -> planner_pb2.ResolveRedundancyResponse:
        """Resolves the queries now (with the obstacles where they are now) and waits for the answer.

        Raises grpc.RpcError when the server ends the stream with an error (the stream is then over)."""
        if self._closed:
            raise RuntimeError("the resolve stream is closed")
        request = resolve_request(self.problem_id, queries, obstacles, {**self._defaults, **options})
        self._requests.put(request)
        try:
            return next(self._responses)
        except StopIteration:
            self._finish()
            raise RuntimeError("the server ended the resolve stream without an answer") from None
        except grpc.RpcError:
            self._finish()
            raise

    def close(self) -> None:
        """Ends the stream (half-close) and waits for the server to finish it."""
        if self._closed:
            return
        self._finish()
        for _ in self._responses:  # none is expected: every request had its answer
            pass

    def cancel(self) -> None:
        """Ends the stream at once, without waiting for the server."""
        if not self._closed:
            self._finish()
            self._call.cancel()

    def _finish(self) -> None:
        self._closed = True
        self._requests.put(self._END)  # ends the request iterator, and gRPC's thread reading it

    def __enter__(self) -> ResolveStream:
        return self

    def __exit__(self, *exc_info: object) -> None:
        if exc_info[0] is None:
            self.close()
        else:  # do not wait on a stream that may be broken
            self.cancel()


def resolve_request(
    problem_id: str,
    queries: Iterable[QueryLike],
    obstacles: Iterable[ObstacleLike],
    options: Mapping[str, Any],
) -> planner_pb2.ResolveRedundancyRequest:
    """A ResolveRedundancyRequest from queries, obstacles and other fields by name."""
    request = planner_pb2.ResolveRedundancyRequest(problem_id=problem_id)
    for query in queries:
        _assign(request.queries.add(), query, "queries")
    for obstacle in obstacles:
        _assign(request.obstacles.add(), obstacle, "obstacles")
    set_fields(request, options, exclude=("problem_id", "queries", "obstacles"))
    return request


def set_fields(message: Message, fields: Mapping[str, Any], exclude: Sequence[str] = ()) -> None:
    """Sets a message's fields by name. Sub-messages take a message or a dict of its fields (JSON
    or proto names); besides, a Pose takes (x, y, z, roll, pitch, yaw), JointPositions a sequence
    of values and PluginChoice a plugin name. Raises TypeError for a name the message lacks."""
    descriptor = message.DESCRIPTOR
    for name, value in fields.items():
        field = descriptor.fields_by_name.get(name)
        if field is None or name in exclude:
            known = ", ".join(sorted(f for f in descriptor.fields_by_name if f not in exclude))
            raise TypeError(f"{descriptor.name} has no option {name!r} (options: {known})")
        if field.label == field.LABEL_REPEATED:
            container = getattr(message, name)
            if field.message_type is None:
                container.extend(value)
            else:
                for item in value:
                    _assign(container.add(), item, name)
        elif field.message_type is not None:
            _assign(getattr(message, name), value, name)
        else:
            setattr(message, name, value)


def _assign(target: Message, value: Any, field: str) -> None:
    """Copies `value` into the sub-message `target` (see set_fields for what it may be)."""
    kind = target.DESCRIPTOR.full_name
    if isinstance(value, Message):
        target.CopyFrom(value)
    elif isinstance(value, Mapping):
        if kind == "m3plan.v1.ResolveQuery":
            target.CopyFrom(resolve_query(**value))
        elif kind == "m3plan.v1.DynamicObstacle" and not isinstance(value.get("position"), Mapping):
            target.CopyFrom(dynamic_obstacle(value["position"], value.get("radius_m", 0.0), value.get("id", "")))
        else:
            json_format.ParseDict(value, target)
    elif kind == "m3plan.v1.Pose":
        target.CopyFrom(as_pose(value))
    elif kind == "m3plan.v1.JointPositions":
        target.values.extend(value)
    elif kind == "m3plan.v1.PluginChoice" and isinstance(value, str):
        target.name = value
    else:
        raise TypeError(f"{field}: cannot make a {kind} from {type(value).__name__}")


def self_contained_scene(path: str | os.PathLike[str]) -> planner_pb2.InlineProblem:
    """A problem file with every model it names carried in the message: `robots` from each
    `team[].robot` reference as written to its read_robot_model, `environments` from
    `environment.file` to its octree (named by the file's stem). Any replica can serve it without
    uploads; it is larger than upload_scene's problem on every call."""
    scene = Path(path)
    problem = planner_pb2.InlineProblem(problem_yaml=scene.read_text(encoding="utf-8"))
    for kind, ref, file in _scene_models(scene, problem.problem_yaml):
        if kind == "robot":
            problem.robots[ref].CopyFrom(read_robot_model(file))
        else:
            problem.environments[ref].CopyFrom(_octree_source(file))
    return problem


def lacks_uploaded_model(error: grpc.RpcError, problem: planner_pb2.InlineProblem) -> bool:
    """True when `error` is the NOT_FOUND of a server that lacks a model `problem`'s `references`
    name: its message names the ID quoted ('robot-…'), as a replica other than the one the upload
    went to answers. Any other error (an unknown problem ID, say) is False."""
    if not isinstance(error, grpc.Call) or error.code() != grpc.StatusCode.NOT_FOUND:
        return False
    details = error.details() or ""
    return any(f"'{loaded}'" in details for loaded in problem.references.values())


def read_robot_model(description: str | os.PathLike[str]) -> types_pb2.RobotModelSource:
    """A robot description YAML with the URDF its `urdf:` key names and the files they name.

    `files` holds the content of every collision mesh of the URDF (visual meshes are not needed)
    and of the description's `srdf:`, keyed by the reference as written there. They are found as
    the server finds them on disk (_find_file). Raises ValueError naming what refers to a file
    that cannot be found and where it was looked for.
    """
    path = Path(description)
    text = path.read_text(encoding="utf-8")
    root = yaml.safe_load(text)
    urdf = root.get("urdf") if isinstance(root, Mapping) else None
    if not urdf:
        raise ValueError(f"{path}: missing required key 'urdf'")
    urdf_path = _relative_to(path, str(urdf))
    urdf_xml = urdf_path.read_text(encoding="utf-8")
    packages = root.get("packages") or {}
    if not isinstance(packages, Mapping):
        raise ValueError(f"{path}: 'packages' must be a mapping {{NAME: directory}}")
    packages = {str(name): _relative_to(path, str(directory)) for name, directory in packages.items()}
    files: dict[str, bytes] = {}
    for reference, user in _model_files(urdf_path, urdf_xml, root.get("srdf")):
        if reference not in files:
            try:
                files[reference] = _find_file(reference, path.parent, packages).read_bytes()
            except FileNotFoundError as error:
                raise ValueError(f"{path}: {user} '{reference}': {error}") from None
    return types_pb2.RobotModelSource(description_yaml=text, urdf_xml=urdf_xml, files=files)


def _model_files(urdf_path: Path, urdf_xml: str, srdf: Any) -> Iterator[tuple[str, str]]:
    """(reference, what names it) of each file a model is built from: the URDF's collision meshes
    and the SRDF, if any."""
    try:
        robot = ElementTree.fromstring(urdf_xml)
    except ElementTree.ParseError as error:
        raise ValueError(f"{urdf_path}: not XML: {error}") from None
    for link in robot.iter("link"):
        for mesh in link.iterfind("collision/geometry/mesh"):
            yield mesh.get("filename", ""), f"link '{link.get('name')}' mesh"
    if srdf is not None:
        yield str(srdf), "srdf"


def _find_file(reference: str, base: Path, packages: Mapping[str, Path]) -> Path:
    """The file a model file reference names, by the rules of the C++ FileRobotResources:
    package://NAME/rest is rest in package NAME (_find_package); file:///abs is absolute; file://rel
    and plain paths are relative to `base`, the description's directory. Raises FileNotFoundError."""
    if reference.startswith("package://"):
        name, _, rest = reference.removeprefix("package://").partition("/")
        if not name or not rest:
            raise FileNotFoundError("not a package URI: package://NAME/path/to/file")
        root = _find_package(name, packages)
        file = root / rest
        if not file.is_file():
            raise FileNotFoundError(f"package '{name}' is at {root} but has no file {file}")
        return file
    relative = reference.removeprefix("file://")
    if not relative:
        raise FileNotFoundError("empty file reference")
    file = base / relative
    if not file.is_file():
        raise FileNotFoundError(f"no file {file}")
    return file


def _find_package(name: str, packages: Mapping[str, Path]) -> Path:
    """The root of package `name`: the description's `packages`, else the first directory D of
    M3PLAN_PACKAGE_PATH, then ROS_PACKAGE_PATH, with D/name/package.xml (or D named `name` with
    D/package.xml)."""
    if name in packages:
        return packages[name]
    search = {var: [Path(d) for d in os.environ.get(var, "").split(":") if d] for var in _PACKAGE_PATHS}
    for directories in search.values():
        for directory in directories:
            if (directory / name / "package.xml").is_file():
                return directory / name
            if directory.name == name and (directory / "package.xml").is_file():
                return directory
    known = ", ".join(f"{package} → {directory}" for package, directory in packages.items()) or "none"
    paths = " or ".join(f"{var} ({':'.join(map(str, dirs)) or 'unset'})" for var, dirs in search.items())
    raise FileNotFoundError(
        f"no package '{name}' in the description's packages ({known}), {paths}; "
        f"a directory there must hold {name}/package.xml"
    )


def _scene_models(scene: Path, problem_yaml: str) -> Iterator[tuple[str, str, Path]]:
    """(kind, reference as written, file) of each model a problem file names: "robot" for every
    distinct `team[].robot` (a robot description), in order, then "environment" for
    `environment.file` (an octree) when set; files relative to the problem file. Malformed
    entries are left for the server to name."""
    root = yaml.safe_load(problem_yaml)
    if not isinstance(root, Mapping):
        return
    team = root.get("team")
    robots: list[str] = []
    if isinstance(team, list):
        for member in team:
            if isinstance(member, Mapping) and member.get("robot") is not None and str(member["robot"]) not in robots:
                robots.append(str(member["robot"]))
    for ref in robots:
        yield "robot", ref, _relative_to(scene, ref)
    environment = root.get("environment")
    if isinstance(environment, Mapping) and environment.get("file") is not None:
        ref = str(environment["file"])
        yield "environment", ref, _relative_to(scene, ref)


def _octree_source(path: Path, name: str | None = None) -> types_pb2.EnvironmentSource:
    """An OctoMap file as an EnvironmentSource, named `name` or else the file's stem."""
    return types_pb2.EnvironmentSource(octree=path.read_bytes(), name=name if name is not None else path.stem)


def _relative_to(file: Path, reference: str) -> Path:
    """`reference` as a path: absolute, or relative to the directory of `file`."""
    path = Path(reference)
    return path if path.is_absolute() else file.parent / path
