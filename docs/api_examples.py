#!/usr/bin/python3
"""Regenerates the examples of docs/api.md from real calls to a real m3plan-server.

Run it from anywhere, with Debian's Python (the `python3` first on PATH may lack grpcio), after
the build has made the server and the Python stubs:

    PYTHONPATH=build/clients/python/generated:clients/python \\
        /usr/bin/python3 docs/api_examples.py --out /tmp/api-examples.md

(The script also puts those two directories on sys.path itself, so PYTHONPATH may be left out.)

By default it starts its own server, exactly as docs/api.md describes:

    build/server/m3plan-server --config configs/server.yaml --listen 127.0.0.1:0 \\
        --port-file /tmp/apidoc-port

waits for the port file, runs every example against it, and ends with the drain example: it
sends the server SIGTERM while a plan runs and checks that the server exits 0 (this takes about
10 s: the running plan is cancelled after the config's drain_grace_s of 10 s). The whole run takes
about 30 s, of which the standalone control loop (5 × 300 resolves) takes about 10 s. With
`--server HOST:PORT` it uses a server that is already running instead (it must have been started
with configs/server.yaml and nothing loaded since, for the IDs and lists to match; what it loads
stays loaded: the environment `low wall`, the two environments named `pillar hall`, the problem
low_wall and the two problems named twin) and skips the drain example.
The script asserts the outcome of every call (code or status) and fails if one differs.

Output: Markdown, one section per example, with the request and the response (or the gRPC error)
in protobuf's canonical JSON mapping: google.protobuf.json_format.MessageToJson with its default
options (lowerCamelCase names, enums as strings, 64-bit integers as strings, fields at their
default value left out). For readability, containers that fit on one line are printed on one line,
long repeated fields are shortened (the first items are kept and a `// …` comment line says how
many were left out) and a few long strings (file contents) are cut with a `//` comment saying so.
No value is changed: each printed message is checked against MessageToJson's output.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import signal
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any, Callable

REPO = Path(__file__).resolve().parent.parent
for extra in (REPO / "clients" / "python", REPO / "build" / "clients" / "python" / "generated"):
    if str(extra) not in sys.path:
        sys.path.insert(0, str(extra))

try:
    import grpc
    from google.protobuf import json_format
    from google.protobuf.message import Message
    from m3plan.v1 import planner_pb2_grpc
    from m3plan_client import PlannerClient, planner_pb2, read_robot_model, resolve_query, types_pb2
    from m3plan_client.client import resolve_request, set_fields
except ImportError as error:  # pragma: no cover - depends on the environment
    sys.exit(f"api_examples.py: {error}\nRun it with /usr/bin/python3 after building (see its docstring).")

WIDTH = 100  # containers whose one-line form fits in this many columns are printed on one line
PORT_FILE = Path("/tmp/apidoc-port")

# ---------------------------------------------------------------------------------------------
# Printing: canonical JSON, compacted and shortened, checked against MessageToJson.

Shorten = dict[str, Any]  # JSON path suffix -> items kept (int), or a function of the list -> kept indices


def canonical(message: Message) -> Any:
    """The message as protobuf's canonical JSON (MessageToJson with default options), parsed."""
    return json.loads(json_format.MessageToJson(message))


def _match(spec: Shorten, path: str) -> Any:
    for key, rule in spec.items():
        if path == key or path.endswith("." + key):
            return rule
    return None


def _needs_shortening(value: Any, path: str, spec: Shorten) -> bool:
    rule = _match(spec, path)
    if isinstance(value, list):
        if rule is not None and not isinstance(rule, int) or isinstance(rule, int) and len(value) > rule:
            return True
        return any(_needs_shortening(v, path + "[]", spec) for v in value)
    if isinstance(value, dict):
        return any(_needs_shortening(v, f"{path}.{k}" if path else k, spec) for k, v in value.items())
    return isinstance(value, str) and isinstance(rule, int) and len(value) > rule


def _one_line(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False, separators=(", ", ": "))


def _lines(value: Any, indent: int, prefix: str, suffix: str, path: str, spec: Shorten) -> list[str]:
    pad = " " * indent
    if isinstance(value, str):
        rule = _match(spec, path)
        if isinstance(rule, int) and len(value) > rule:
            return [f"{pad}{prefix}{_one_line(value[:rule] + '…')}{suffix}  // shortened: {len(value)} characters in all"]
        return [pad + prefix + _one_line(value) + suffix]
    if not isinstance(value, (dict, list)):
        return [pad + prefix + _one_line(value) + suffix]
    one = pad + prefix + _one_line(value) + suffix
    if len(one) <= WIDTH and not _needs_shortening(value, path, spec):
        return [one]
    if isinstance(value, list) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value) \
            and _match(spec, path) is None:
        # Numbers: as many on a line as fit.
        out, line = [pad + prefix + "["], pad + "  "
        for i, item in enumerate(value):
            piece = _one_line(item) + ("," if i + 1 < len(value) else "")
            if line.strip() and len(line) + len(piece) > WIDTH:
                out.append(line.rstrip())
                line = pad + "  "
            line += piece + " "
        return out + [line.rstrip(), pad + "]" + suffix]
    if isinstance(value, dict):
        out = [pad + prefix + "{"]
        items = list(value.items())
        for i, (k, v) in enumerate(items):
            out += _lines(v, indent + 2, _one_line(k) + ": ", "," if i + 1 < len(items) else "",
                          f"{path}.{k}" if path else k, spec)
        return out + [pad + "}" + suffix]
    rule = _match(spec, path)
    if rule is None:
        kept = list(range(len(value)))
    elif isinstance(rule, int):
        kept = list(range(min(rule, len(value))))
    else:
        kept = list(rule(value))
    left_out = len(value) - len(kept)
    out = [pad + prefix + "["]
    for n, i in enumerate(kept):
        last = n + 1 == len(kept) and left_out == 0
        out += _lines(value[i], indent + 2, "", "" if last else ",", path + "[]", spec)
    if left_out:
        out.append(f"{pad}  // … {left_out} more not shown ({len(value)} in all)")
    return out + [pad + "]" + suffix]


def show(message: Message, spec: Shorten | None = None) -> str:
    """The message as canonical JSON, compacted and shortened by `spec`; checked to hold the same
    values as MessageToJson's output."""
    value = canonical(message)
    full = "\n".join(_lines(value, 0, "", "", "", {}))
    if json.loads(full) != value:  # the compaction changed nothing
        raise AssertionError("rendering changed a value")
    return "\n".join(_lines(value, 0, "", "", "", spec or {}))


class Report:
    """Collects the examples as Markdown."""

    def __init__(self) -> None:
        self.parts: list[str] = []

    def section(self, title: str, text: str = "") -> None:
        self.parts.append(f"\n## {title}\n\n")
        if text:
            self.parts.append(text + "\n\n")

    def block(self, label: str, body: str, lang: str = "jsonc") -> None:
        self.parts.append((f"{label}\n\n" if label else "") + f"```{lang}\n{body}\n```\n\n")

    def request(self, message: Message, spec: Shorten | None = None) -> None:
        self.block(f"Request (`{message.DESCRIPTOR.full_name}`):", show(message, spec))

    def response(self, message: Message, spec: Shorten | None = None, label: str = "Response") -> None:
        self.block(f"{label} (`{message.DESCRIPTOR.full_name}`):", show(message, spec))

    def error(self, error: grpc.RpcError, label: str = "Error") -> None:
        self.block(f"{label}:", f"{error.code().name}: {error.details()}", "text")

    def text(self, text: str) -> None:
        self.parts.append(text + "\n\n")

    def markdown(self) -> str:
        return "# m3plan API examples (generated by docs/api_examples.py)\n" + "".join(self.parts)


def call(report: Report, request: Message, send: Callable[[], Message], spec: Shorten | None = None,
         expect: str = "OK") -> Message | None:
    """Prints the request, sends it, prints the response or the error; checks the outcome."""
    report.request(request, spec)
    try:
        response = send()
    except grpc.RpcError as error:
        report.error(error)
        if error.code().name != expect:
            raise AssertionError(f"expected {expect}, got {error.code().name}: {error.details()}") from None
        return None
    if expect != "OK":
        raise AssertionError(f"expected {expect}, got OK")
    report.response(response, spec)
    return response


def error_table(report: Report, rows: list[tuple[str, Callable[[], Any]]]) -> None:
    """A table of refused requests: what was wrong, the code and the server's message."""
    lines = ["| request | code | message |", "|---|---|---|"]
    for what, send in rows:
        try:
            send()
        except grpc.RpcError as error:
            message = error.details().replace("|", "\\|")
            lines.append(f"| {what} | {error.code().name} | `{message}` |")
            continue
        raise AssertionError(f"{what}: accepted")
    report.text("\n".join(lines))


# ---------------------------------------------------------------------------------------------
# The examples.

PLAN_SPEC: Shorten = {"objectPath": 2, "trajectories[].points": 2, "metrics[].waypoints": 2}

LOW_WALL_YAML = """\
name: low_wall
description: a low wall the panel can cross but the bases cannot
environment:
  workspace: {min: [0, 0, 0], max: [16, 12, 3]}
  file: low wall
object: {size: [2.0, 0.6, 0.08]}
team:
  - {name: r1, robot: ur5_omni, grasp: {xyz: [-1, 0, 0], rpy: [0, 1.5707963, 0]},
     start: [3, 2.5, 1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, 1.570796]}
  - {name: r2, robot: ur5_omni, grasp: {xyz: [1, 0, 0], rpy: [0, -1.5707963, 0]},
     start: [3, 6.5, -1.570796, -0.183647, -1.092649, 1.121065, -3.170009, -1.387149, -1.570796]}
start: {xyz: [3, 4.5, 1], rpy: [0, 0, 1.5707963]}
goal: {xyz: [13, 4.5, 1], rpy: [0, 0, 1.5707963]}
bounds: {x: [0.5, 15.5], y: [0.5, 11.5], z: [0.7, 1.4], roll: [-0.25, 0.25], pitch: [-0.25, 0.25], yaw: [-3.1416, 3.1416]}
"""


def plan_request(problem_id: str, **options: Any) -> planner_pb2.PlanObjectPathRequest:
    """What PlannerClient.plan(problem_id, **options) sends (the same set_fields)."""
    request = planner_pb2.PlanObjectPathRequest(problem_id=problem_id)
    set_fields(request, options)
    return request


def models_and_lists(report: Report, client: PlannerClient, stub: planner_pb2_grpc.PlannerStub) -> None:
    report.section("Health")
    report.block("`grpc.health.v1.Health/Check` with an empty service name answers:", client.health(), "text")
    report.block("With the service name `m3plan.v1.Planner`:", client.health("m3plan.v1.Planner"), "text")
    try:
        client.health("m3plan.v1.Nothing")
        raise AssertionError("health answered for an unknown service")
    except grpc.RpcError as error:
        assert error.code().name == "NOT_FOUND"
        report.error(error, "With another name (`m3plan.v1.Nothing`)")

    report.section("ListRobots")
    call(report, planner_pb2.ListRobotsRequest(),
         lambda: planner_pb2.ListRobotsResponse(robots=client.list_robots()))

    report.section("ListProblems", "Only problem `b` is shown; the other five preloaded scenes are left out.")
    call(report, planner_pb2.ListProblemsRequest(),
         lambda: planner_pb2.ListProblemsResponse(problems=client.list_problems()),
         {"problems": lambda items: [i for i, p in enumerate(items) if p["name"] == "b"]})

    report.section("ListPlugins")
    call(report, planner_pb2.ListPluginsRequest(), client.list_plugins)

    report.section("ListPlanners")
    call(report, planner_pb2.ListPlannersRequest(), client.list_planners)

    report.section("LoadRobotModel", "`configs/robots/ur5_omni.yaml` and its URDF, as `PlannerClient.load_robot` "
                   "sends them (the two strings are cut here). The server preloaded the same files, so the "
                   "model is already loaded and its `source` is the preloaded file.")
    request = request_robot = planner_pb2.LoadRobotModelRequest(
        source=read_robot_model(REPO / "configs/robots/ur5_omni.yaml"))
    call(report, request, lambda: client.load_robot(REPO / "configs/robots/ur5_omni.yaml"),
         {"descriptionYaml": 120, "urdfXml": 120})
    report.text("An error: a broken URDF.")
    broken = planner_pb2.LoadRobotModelRequest()
    broken.CopyFrom(request)
    broken.source.urdf_xml = "<robot name='broken'><link name='a'></robot>"
    call(report, broken, lambda: stub.LoadRobotModel(broken), {"descriptionYaml": 120}, expect="INVALID_ARGUMENT")

    report.section("LoadEnvironment", "Obstacle primitives: one wall, 0.5 m high, across most of a "
                   "16 m × 12 m hall.")
    source = json_format.ParseDict({
        "name": "low wall",
        "workspace": {"min": {"x": 0, "y": 0, "z": 0}, "max": {"x": 16, "y": 12, "z": 3}},
        "primitives": {"resolutionM": 0.05, "obstacles": [
            {"box": {"centerXM": 8.0, "centerYM": 4.25, "sizeXM": 0.6, "sizeYM": 8.5}, "heightM": 0.5}]},
    }, types_pb2.EnvironmentSource())
    request = planner_pb2.LoadEnvironmentRequest(source=source)
    call(report, request, lambda: stub.LoadEnvironment(request))
    report.text("The same request again:")
    report.response(stub.LoadEnvironment(request))
    report.text("An error: a resolution out of range.")
    bad = planner_pb2.LoadEnvironmentRequest()
    bad.CopyFrom(request)
    bad.source.primitives.resolution_m = 0.001
    call(report, bad, lambda: stub.LoadEnvironment(bad), expect="INVALID_ARGUMENT")

    report.section("ListEnvironments", "After the LoadEnvironment above, before the standalone example loads "
                   "`pillar hall` (the preloaded scenes have inline obstacles, so the list starts empty).")
    call(report, planner_pb2.ListEnvironmentsRequest(),
         lambda: planner_pb2.ListEnvironmentsResponse(environments=client.list_environments()))

    report.section("LoadProblem", "A problem on the environment loaded above, its robots named by the "
                   "loaded model's name. The problem YAML (the value of `problemYaml`):")
    report.block("", LOW_WALL_YAML.rstrip("\n"), "yaml")
    request = planner_pb2.LoadProblemRequest(problem=planner_pb2.InlineProblem(problem_yaml=LOW_WALL_YAML))
    call(report, request, lambda: client.load_problem(request.problem), {"problemYaml": 40})
    report.text("The same request again (the problem part of the response is left out here):")
    again = client.load_problem(request.problem)
    assert again.already_loaded
    again.ClearField("problem")
    report.response(again)
    report.text("Errors: a robot reference that resolves to nothing, and an unknown key.")
    ghost = planner_pb2.LoadProblemRequest(
        problem=planner_pb2.InlineProblem(problem_yaml=LOW_WALL_YAML.replace("robot: ur5_omni", "robot: ghost_bot")))
    call(report, ghost, lambda: client.load_problem(ghost.problem), {"problemYaml": 40}, expect="NOT_FOUND")
    unknown = planner_pb2.LoadProblemRequest(
        problem=planner_pb2.InlineProblem(problem_yaml=LOW_WALL_YAML.replace("bounds:", "speed: 2\nbounds:")))
    call(report, unknown, lambda: client.load_problem(unknown.problem), {"problemYaml": 40}, expect="INVALID_ARGUMENT")

    report.section("More load errors", "Each row is a real call with one thing wrong.")
    box = {"box": {"centerXM": 1.0, "centerYM": 1.0, "sizeXM": 0.5, "sizeYM": 0.5}, "heightM": 1.0}
    space = {"min": {"x": 0, "y": 0, "z": 0}, "max": {"x": 4, "y": 4, "z": 2}}

    def environment(source: dict[str, Any]) -> Callable[[], Any]:
        request = planner_pb2.LoadEnvironmentRequest(source=json_format.ParseDict(source, types_pb2.EnvironmentSource()))
        return lambda: stub.LoadEnvironment(request)

    def problem(yaml_text: str) -> Callable[[], Any]:
        return lambda: client.load_problem(planner_pb2.InlineProblem(problem_yaml=yaml_text))

    broken_upload = planner_pb2.InlineProblem(problem_yaml=LOW_WALL_YAML.replace("robot: ur5_omni", "robot: mine"))
    broken_upload.robots["mine"].CopyFrom(broken.source)

    error_table(report, [
        ("LoadRobotModel without `source`", lambda: stub.LoadRobotModel(planner_pb2.LoadRobotModelRequest())),
        ("LoadRobotModel without `urdfXml`", lambda: stub.LoadRobotModel(planner_pb2.LoadRobotModelRequest(
            source=types_pb2.RobotModelSource(description_yaml=request_robot.source.description_yaml)))),
        ("LoadRobotModel, malformed `descriptionYaml`", lambda: stub.LoadRobotModel(planner_pb2.LoadRobotModelRequest(
            source=types_pb2.RobotModelSource(description_yaml="name: [\n", urdf_xml=request_robot.source.urdf_xml)))),
        ("LoadEnvironment without `source`", lambda: stub.LoadEnvironment(planner_pb2.LoadEnvironmentRequest())),
        ("LoadEnvironment with neither octree nor primitives", environment({"name": "x", "workspace": space})),
        ("LoadEnvironment, primitives without `workspace`", environment({"primitives": {"resolutionM": 0.05}})),
        ("LoadEnvironment, `workspace` min above max",
         environment({"primitives": {"resolutionM": 0.05}, "workspace": {"min": {"x": 5}, "max": space["max"]}})),
        ("LoadEnvironment, an obstacle with no shape",
         environment({"primitives": {"resolutionM": 0.05, "obstacles": [{"heightM": 1.0}]}, "workspace": space})),
        ("LoadEnvironment, an obstacle of height 0",
         environment({"primitives": {"resolutionM": 0.05, "obstacles": [{**box, "heightM": 0.0}]}, "workspace": space})),
        ("LoadEnvironment, truncated octree bytes", environment(
            {"octree": "IyBPY3RvbWFwIE9jVHJlZSBiaW5hcnkgZmlsZQppZCBPY1RyZWUKc2l6ZSAxMDAKcmVzIDAuMDUKZGF0YQoB"})),
        ("LoadEnvironment, truncated octree bytes, `name` `\"hall\"`", environment(
            {"name": "hall", "octree": "IyBPY3RvbWFwIE9jVHJlZSBiaW5hcnkgZmlsZQppZCBPY1RyZWUKc2l6ZSAxMDAKcmVzIDAuMDUKZGF0YQoB"})),
        ("LoadProblem with an empty `problemYaml`", problem("")),
        ("LoadProblem, malformed YAML", problem("name: x\nteam: [[[")),
        ("LoadProblem, no `environment`", problem("name: q")),
        ("LoadProblem, a broken URDF in `robots[\"mine\"]`", lambda: client.load_problem(broken_upload)),
    ])


def planning(report: Report, client: PlannerClient, stub: planner_pb2_grpc.PlannerStub, address: str) -> None:
    report.section("PlanObjectPath: problem b")
    options = {"time_limit_s": 30.0, "seed": 1, "threads": 1, "request_id": "doc-plan-b"}
    call(report, plan_request("b", **options), lambda: client.plan("b", **options), PLAN_SPEC)

    report.section("PlanObjectPathStream: the decoupled framework on low_wall",
                   "The events as they arrive: QUEUED, progress every 200 ms, then the result.")
    options = {"framework": "decoupled", "time_limit_s": 1.5, "seed": 1, "threads": 1, "request_id": "doc-stream"}
    report.request(plan_request("low_wall", **options))
    events = list(client.plan_events("low_wall", **options))
    shown = [show(e, PLAN_SPEC) for e in events[:3]]
    shown.append(f"// … {len(events) - 4} more progress events")
    shown.append(show(events[-1], PLAN_SPEC))
    report.block(f"Events (`m3plan.v1.PlanObjectPathEvent`, {len(events)} in all):", "\n".join(shown))
    assert events[0].progress.phase == planner_pb2.PLAN_PHASE_QUEUED
    assert events[-1].HasField("result")

    report.text("A request whose overrides are wrong (a start configuration one value short) is refused after "
                "it was queued: the stream has the QUEUED event, then ends with the error.")
    b = next(p for p in client.list_problems() if p.name == "b")
    configurations = [list(m.start.values) for m in b.team]
    configurations[1] = configurations[1][:-1]
    options = {"start_object_pose": b.start, "start_configurations": configurations, "request_id": "doc-stream-bad"}
    report.request(plan_request("b", **options))
    events = []
    try:
        for event in client.plan_events("b", **options):
            events.append(event)
        raise AssertionError("a stream with a short start configuration ran")
    except grpc.RpcError as error:
        report.block(f"Events ({len(events)}):", "\n".join(show(e) for e in events))
        report.error(error, "Then the stream ends with")
        assert error.code().name == "INVALID_ARGUMENT"
    assert [e.progress.phase for e in events] == [planner_pb2.PLAN_PHASE_QUEUED]

    report.text("A stream with a deadline of 1 s and no `timeLimitS` (so the default 10 s): the QUEUED event "
                "already has the limit the deadline leaves (less the 20 ms the answer needs), as the events after "
                "it do. The first two events are shown; then the client cancels the call.")
    request = plan_request("low_wall", framework="decoupled", threads=1, request_id="doc-stream-deadline")
    report.request(request)
    stream = stub.PlanObjectPathStream(request, timeout=1.0)
    events = [next(stream), next(stream)]
    stream.cancel()
    report.block("Events (the first 2):", "\n".join(show(e) for e in events))
    assert events[0].progress.phase == planner_pb2.PLAN_PHASE_QUEUED
    assert 0.9 < events[0].progress.time_limit_s < 1.0, events[0].progress.time_limit_s
    assert events[1].progress.time_limit_s <= events[0].progress.time_limit_s

    report.section("Planning outcomes in an OK response")
    report.text("Threshold 1.0 on problem a: no configuration has f_RC above 1.")
    options = {"threshold": 1.0, "time_limit_s": 10.0, "threads": 1}
    call(report, plan_request("a", **options), lambda: client.plan("a", **options))
    report.text("A start 0.3 m off the one the configurations hold (problem b):")
    start = types_pb2.Pose()
    start.CopyFrom(b.start)
    start.position.x += 0.3
    options = {"start_object_pose": start, "start_configurations": [m.start for m in b.team], "threads": 1}
    call(report, plan_request("b", **options), lambda: client.plan("b", **options))
    report.text("Problem c with 0.05 s to plan:")
    options = {"time_limit_s": 0.05, "threads": 1}
    call(report, plan_request("c", **options), lambda: client.plan("c", **options))

    report.section("PlanObjectPath errors")
    report.text("Unknown problem:")
    call(report, plan_request("nowhere"), lambda: client.plan("nowhere"), expect="NOT_FOUND")
    report.text("A start configuration one value short, built from ListProblems's start of problem b:")
    configurations = [list(m.start.values) for m in b.team]
    configurations[1] = configurations[1][:-1]
    options = {"start_object_pose": b.start, "start_configurations": configurations}
    call(report, plan_request("b", **options), lambda: client.plan("b", **options), expect="INVALID_ARGUMENT")
    report.text("A NaN in a pose:")
    goal = types_pb2.Pose()
    goal.CopyFrom(b.goal)
    goal.position.x = math.nan
    call(report, plan_request("b", goal_object_pose=goal), lambda: client.plan("b", goal_object_pose=goal),
         expect="INVALID_ARGUMENT")
    report.text("A quaternion that is not a unit one:")
    goal.CopyFrom(b.goal)
    goal.orientation.w = 2.0
    call(report, plan_request("b", goal_object_pose=goal), lambda: client.plan("b", goal_object_pose=goal),
         expect="INVALID_ARGUMENT")
    report.text("A time limit above the server's maximum:")
    call(report, plan_request("b", time_limit_s=1000.0), lambda: client.plan("b", time_limit_s=1000.0),
         expect="RESOURCE_EXHAUSTED")
    report.text("More threads than the server allows:")
    call(report, plan_request("b", threads=64), lambda: client.plan("b", threads=64), expect="RESOURCE_EXHAUSTED")
    report.text("Unknown planner and framework:")
    call(report, plan_request("b", planner="RRTSharpest"), lambda: client.plan("b", planner="RRTSharpest"),
         expect="NOT_FOUND")
    call(report, plan_request("b", framework="telepathy"), lambda: client.plan("b", framework="telepathy"),
         expect="NOT_FOUND")
    report.text("The threshold set twice:")
    options = {"threshold": 0.5, "sampler": {"name": "semi_coupled", "config": "threshold: 0.3"}}
    call(report, plan_request("b", **options), lambda: client.plan("b", **options), expect="INVALID_ARGUMENT")
    report.text("A deadline too short to plan in (the client's deadline is 10 ms):")
    hurried = PlannerClient(address, timeout=0.01)
    options = {"framework": "decoupled", "time_limit_s": 5.0, "threads": 1}
    call(report, plan_request("low_wall", **options), lambda: hurried.plan("low_wall", **options),
         expect="DEADLINE_EXCEEDED")
    hurried.close()

    report.section("More PlanObjectPath errors", "Each row is a real call on problem b (unless it says "
                   "otherwise) with one thing wrong.")
    zero = types_pb2.Pose()
    zero.CopyFrom(b.goal)
    zero.orientation.Clear()  # present, all four values 0
    outside = types_pb2.Pose()
    outside.CopyFrom(b.start)
    outside.position.z = 2.0
    starts = [m.start for m in b.team]
    error_table(report, [
        ("`problemId` empty", lambda: client.plan("")),
        ("`inlineProblem` with an empty `problemYaml`",
         lambda: client.plan(scene=planner_pb2.InlineProblem())),
        ("`metric.name` unknown", lambda: client.plan("b", metric="happiness")),
        ("`timeLimitS` -1", lambda: client.plan("b", time_limit_s=-1.0)),
        ("`threads` -1", lambda: client.plan("b", threads=-1)),
        ("`threshold` 1.5", lambda: client.plan("b", threshold=1.5)),
        ("`sampler.config` with a bad value",
         lambda: client.plan("b", sampler={"name": "semi_coupled", "config": "max_samples: many"})),
        ("`sampler.config` with an unknown key",
         lambda: client.plan("b", sampler={"name": "semi_coupled", "config": "bogus: 1"})),
        ("`metric.config` with an unknown key",
         lambda: client.plan("b", metric={"name": "dexterity_formation_obstacle", "config": "bogus: 1"})),
        ("`tuning.range` -1", lambda: client.plan("b", tuning={"range": -1.0})),
        ("`tuning.guideBias` 2", lambda: client.plan("b", tuning={"guide_bias": 2.0})),
        ("`tuning.edgeResolutionM` 2", lambda: client.plan("b", tuning={"edge_resolution_m": 2.0})),
        ("`tuning.closedChainTolerance` 1", lambda: client.plan("b", tuning={"closed_chain_tolerance": 1.0})),
        ("`tuning.resolverMaxEvaluations` -1", lambda: client.plan("b", tuning={"resolver_max_evaluations": -1})),
        ("`bounds` with one value", lambda: client.plan("b", bounds={"lower": [0.0]})),
        ("`bounds` with yaw lower > upper",
         lambda: client.plan("b", bounds={"lower": [0, 0, 0, 0, 0, 0], "upper": [1, 1, 1, 1, 1, -1]})),
        ("`goalObjectPose.orientation` present but `{}`", lambda: client.plan("b", goal_object_pose=zero)),
        ("`startObjectPose` without `startConfigurations`", lambda: client.plan("b", start_object_pose=b.start)),
        ("`startConfigurations` for one robot of two",
         lambda: client.plan("b", start_object_pose=b.start, start_configurations=starts[:1])),
    ])

    def answer(label: str, response: planner_pb2.PlanObjectPathResponse, expect: str) -> None:
        status = planner_pb2.PlanStatus.Name(response.status)
        report.block(label, f"{status}: {response.message}", "text")
        if status != expect:
            raise AssertionError(f"expected {expect}, got {status}: {response.message}")

    report.text("A start outside the bounds (problem b with its own start, and `bounds` that end at z = 0.9 m "
                "below it) is not refused: the plan runs and returns `PLAN_STATUS_INVALID_START`:")
    low = {"lower": list(b.bounds.lower), "upper": list(b.bounds.upper)}
    low["upper"][2] = 0.9
    answer("Answer:", client.plan("b", start_object_pose=b.start, start_configurations=starts, bounds=low, threads=1),
           "PLAN_STATUS_INVALID_START")
    report.text("Nor is a goal outside the bounds (the goal raised to z = 2 m): `PLAN_STATUS_INVALID_GOAL`:")
    outside.CopyFrom(b.goal)
    outside.position.z = 2.0
    answer("Answer:", client.plan("b", goal_object_pose=outside, threads=1), "PLAN_STATUS_INVALID_GOAL")
    report.text("`sampler.name` `\"schf\"` is accepted: it is the `semi_coupled` sampler, as for `framework`:")
    response = client.plan("b", sampler="schf", threads=1)
    assert response.framework == "semi_coupled" and response.sampler.name == "semi_coupled"
    answer(f"Answer (`framework`: `{response.framework}`):", response, "PLAN_STATUS_SOLVED")


Quaternion = tuple[float, float, float, float]  # x, y, z, w


def _qmul(a: Quaternion, b: Quaternion) -> Quaternion:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def _rotate(q: Quaternion, v: tuple[float, float, float]) -> tuple[float, float, float]:
    x, y, z, _ = _qmul(_qmul(q, (*v, 0.0)), (-q[0], -q[1], -q[2], q[3]))
    return x, y, z


def compose(a: types_pb2.Pose, b: types_pb2.Pose) -> types_pb2.Pose:
    """a·b: the pose b (given in the frame of a) in the world."""
    qa = (a.orientation.x, a.orientation.y, a.orientation.z, a.orientation.w)
    qb = (b.orientation.x, b.orientation.y, b.orientation.z, b.orientation.w)
    offset = _rotate(qa, (b.position.x, b.position.y, b.position.z))
    out = types_pb2.Pose()
    out.position.x, out.position.y, out.position.z = (a.position.x + offset[0], a.position.y + offset[1],
                                                      a.position.z + offset[2])
    out.orientation.x, out.orientation.y, out.orientation.z, out.orientation.w = _qmul(qa, qb)
    return out


PILLAR_HALL = {
    "name": "pillar hall",
    "workspace": {"min": {"x": 0, "y": 0, "z": 0}, "max": {"x": 10, "y": 10, "z": 3}},
    "primitives": {"resolutionM": 0.1, "obstacles": [
        {"cylinder": {"centerXM": 8.0, "centerYM": 8.0, "radiusM": 0.3}, "heightM": 2.0}]},
}


LOOP_CALLS = 300  # calls per case of the standalone control loop


def standalone_loop(report: Report, stub: planner_pb2_grpc.PlannerStub, start: list[float],
                    tip: types_pb2.Pose) -> None:
    """The per-call time of a standalone resolve in a loop, with and without a nominal base."""
    report.section("ResolveRedundancy: a standalone control loop",
                   f"The standalone request above (one query) sent {LOOP_CALLS} times in a row in each case, one "
                   "unary call at a time; the client measures each call (gRPC over the loopback included). In "
                   "the moving cases the target moves 1 mm further along +x at every call and `current` is the "
                   "previous answer's configuration. `nominalBase`, where set, is (4, 5) with the base's yaw: "
                   "where the base stands at the start.")
    cases = [("the same request each time, `nominalBase` fixed", "fixed", False),
             ("the same request each time, no `nominalBase`", None, False),
             ("moving target, `nominalBase` fixed in the world", "fixed", True),
             ("moving target, `nominalBase` moved with the target", "held", True),
             ("moving target, no `nominalBase`", None, True)]
    lines = ["| case | median [ms] | mean [ms] | 95th percentile [ms] | `timeS`, median [ms] |",
             "|---|---|---|---|---|"]
    for label, nominal, moving in cases:
        current = list(start)
        times: list[float] = []
        server: list[float] = []
        for k in range(1, LOOP_CALLS + 1):
            target = types_pb2.Pose()
            target.CopyFrom(tip)
            dx = 0.001 * k if moving else 0.0
            target.position.x += dx
            query = resolve_query("", grasp_pose=target, current=current)
            if nominal is not None:
                query.nominal_base.CopyFrom(types_pb2.BasePose(
                    x_m=start[0] + (dx if nominal == "held" else 0.0), y_m=start[1], yaw_rad=start[2]))
            request = planner_pb2.ResolveRedundancyRequest(
                standalone=planner_pb2.StandaloneRobot(robot_id="ur5_omni", environment_id="pillar hall"),
                queries=[query])
            t0 = time.perf_counter()
            result = stub.ResolveRedundancy(request).results[0]
            times.append(time.perf_counter() - t0)
            if result.status != planner_pb2.RESOLVE_STATUS_OK:
                raise AssertionError(f"{label}, call {k}: {result.message}")
            server.append(result.time_s)
            if moving:
                current = list(result.configuration.values)
        times.sort()
        lines.append(f"| {label} | {1e3 * statistics.median(times):.2f} | {1e3 * statistics.fmean(times):.2f} | "
                     f"{1e3 * times[int(0.95 * len(times))]:.2f} | {1e3 * statistics.median(server):.3f} |")
    report.text("\n".join(lines))


def resolving(report: Report, client: PlannerClient, stub: planner_pb2_grpc.PlannerStub) -> None:
    b = next(p for p in client.list_problems() if p.name == "b")
    target = types_pb2.Pose()
    target.CopyFrom(b.start)
    target.position.x += 0.1

    report.section("ResolveRedundancy: both robots of b, object 0.1 m along x from its start")
    queries = [resolve_query(m.name, target, current=list(m.start.values)) for m in b.team]
    call(report, resolve_request("b", queries, (), {"request_id": "doc-resolve"}),
         lambda: client.resolve("b", queries, request_id="doc-resolve"))

    report.section("ResolveRedundancy with a dynamic obstacle",
                   "A pedestrian (radius 0.3 m) 0.9 m beside r1's base.")
    queries = [resolve_query("r1", target, current=list(b.team[0].start.values))]
    obstacles = [types_pb2.DynamicObstacle(id="pedestrian-1", position=types_pb2.Vector3(x=3.9, y=5.5, z=0.9),
                                           radius_m=0.3)]
    call(report, resolve_request("b", queries, obstacles, {"max_evaluations": 60}),
         lambda: client.resolve("b", queries, obstacles, max_evaluations=60))

    report.section("ResolveRedundancy: a target out of one step's reach", "r1 asked to hold the goal of b from its start.")
    queries = [resolve_query("r1", b.goal, current=list(b.team[0].start.values))]
    call(report, resolve_request("b", queries, (), {}), lambda: client.resolve("b", queries))

    report.section("ResolveRedundancy with a nominal base",
                   "r1 of b holding the object where b starts, from its start configuration, at most 60 "
                   "evaluations: first with the problem's formation, then with `nominalBase` 0.6 m to the side "
                   "(+y) of where its base stands.")
    q0 = list(b.team[0].start.values)
    query = resolve_query("r1", b.start, current=q0)
    first = call(report, resolve_request("b", [query], (), {"max_evaluations": 60}),
                 lambda: client.resolve("b", [query], max_evaluations=60))
    report.text("The same with `nominalBase`:")
    moved_query = resolve_query("r1", b.start, current=q0)
    moved_query.nominal_base.CopyFrom(types_pb2.BasePose(x_m=q0[0], y_m=q0[1] + 0.6, yaw_rad=q0[2]))
    moved = call(report, resolve_request("b", [moved_query], (), {"max_evaluations": 60}),
                 lambda: client.resolve("b", [moved_query], max_evaluations=60))
    assert first is not None and moved is not None
    r0, r = first.results[0], moved.results[0]
    assert r.status == planner_pb2.RESOLVE_STATUS_OK and r.position_residual_m <= 1e-4
    assert r.metric.formation < r0.metric.formation and r.configuration.values[1] > r0.configuration.values[1]

    report.section("ResolveRedundancy: a standalone robot",
                   "A primitives environment first: an empty 10 m × 10 m hall with one pillar.")
    request = planner_pb2.LoadEnvironmentRequest(source=json_format.ParseDict(PILLAR_HALL, types_pb2.EnvironmentSource()))
    call(report, request, lambda: stub.LoadEnvironment(request))
    report.text("Then `ur5_omni` on its own in it. Its `current` is r1's start configuration in problem b with the "
                "base moved to (4, 5); the target (`graspPose`) is where r1's tip is at b's start (b's start object "
                "pose composed with r1's grasp), moved by the same shift as the base and 5 cm further along x.")
    start = list(b.team[0].start.values)
    shift = (4.0 - start[0], 5.0 - start[1])
    start[0], start[1] = 4.0, 5.0
    tip = compose(b.start, b.team[0].grasp)
    tip.position.x += shift[0] + 0.05
    tip.position.y += shift[1]
    standalone = planner_pb2.ResolveRedundancyRequest(
        standalone=planner_pb2.StandaloneRobot(robot_id="ur5_omni", environment_id="pillar hall"),
        queries=[resolve_query("", grasp_pose=tip, current=start)], request_id="doc-standalone")
    response = call(report, standalone, lambda: stub.ResolveRedundancy(standalone))
    assert response is not None
    r = response.results[0]
    assert r.status == planner_pb2.RESOLVE_STATUS_OK and r.robot == "ur5_omni" and r.position_residual_m <= 1e-4
    assert r.metric.value > 0

    report.text("Two queries for it in one call, the second one's `current` 1 cm further along x, neither with "
                "`nominalBase`: both are answered. The robot's formation is the first query's (its base where that "
                "query's `current` has it), and F of the second result is measured against it.")
    two = planner_pb2.ResolveRedundancyRequest()
    two.CopyFrom(standalone)
    two.request_id = "doc-standalone-two"
    two.queries.add().CopyFrom(two.queries[0])
    two.queries[1].current.values[0] += 0.01
    response = call(report, two, lambda: stub.ResolveRedundancy(two))
    assert response is not None
    assert [r.status for r in response.results] == [planner_pb2.RESOLVE_STATUS_OK] * 2
    assert response.results[0].metric.formation == r.metric.formation  # the first query's formation, as alone

    standalone_loop(report, stub, start, tip)

    report.section("Standalone and nominal-base errors", "Each row is a real call with one thing wrong: the "
                   "standalone rows change the standalone request above, the others a query of r1 on problem b.")

    def changed(edit: Callable[[planner_pb2.ResolveRedundancyRequest], None]) -> Callable[[], Any]:
        request = planner_pb2.ResolveRedundancyRequest()
        request.CopyFrom(standalone)
        edit(request)
        return lambda: stub.ResolveRedundancy(request)

    def second_base(request: planner_pb2.ResolveRedundancyRequest) -> None:
        request.queries.add().CopyFrom(request.queries[0])
        q = request.queries[0].current.values
        request.queries[1].nominal_base.CopyFrom(types_pb2.BasePose(x_m=q[0] + 0.1, y_m=q[1], yaw_rad=q[2]))

    def nan_base(request: planner_pb2.ResolveRedundancyRequest) -> None:
        request.queries[0].nominal_base.x_m = math.nan

    def two_bases() -> Any:
        other = planner_pb2.ResolveQuery()
        other.CopyFrom(moved_query)
        other.nominal_base.y_m += 0.1
        return client.resolve("b", [moved_query, other])

    error_table(report, [
        ("neither `problemId` nor `standalone`",
         lambda: stub.ResolveRedundancy(planner_pb2.ResolveRedundancyRequest(queries=standalone.queries))),
        ("`standalone.robotId` unknown", changed(lambda r: setattr(r.standalone, "robot_id", "ghost_bot"))),
        ("`standalone.environmentId` unknown", changed(lambda r: setattr(r.standalone, "environment_id", "atlantis"))),
        ("`standalone.objectSize` with x = -1", changed(lambda r: setattr(r.standalone.object_size, "x", -1.0))),
        ("`nominalBase.xM` NaN", changed(nan_base)),
        ("standalone: a second query with `nominalBase` 0.1 m off the first one's `current` base", changed(second_base)),
        ("problem b: r1 twice, `nominalBase` 0.1 m apart", two_bases),
    ])

    report.section("ResolveRedundancy errors")
    for name, queries in (("unknown robot", [resolve_query("r9", target, current=list(b.team[0].start.values))]),
                          ("no current configuration", [resolve_query("r1", target)])):
        report.text(f"A query with an {name}:" if name[0] == "u" else f"A query with {name}:")
        call(report, resolve_request("b", queries, (), {}), lambda: client.resolve("b", queries),
             expect="NOT_FOUND" if name[0] == "u" else "INVALID_ARGUMENT")

    report.section("More ResolveRedundancy errors", "Each row is a real call on problem b with one thing wrong.")
    q0 = list(b.team[0].start.values)
    good = [resolve_query("r1", target, current=q0)]
    error_table(report, [
        ("no `queries`", lambda: client.resolve("b", [])),
        ("`problemId` unknown", lambda: client.resolve("nowhere", good)),
        ("a query without `objectPose` or `graspPose`",
         lambda: client.resolve("b", [planner_pb2.ResolveQuery(robot="r1", current=types_pb2.JointPositions(values=q0))])),
        ("`current` one value short", lambda: client.resolve("b", [resolve_query("r1", target, current=q0[:-1])])),
        ("`maxEvaluations` -1", lambda: client.resolve("b", good, max_evaluations=-1)),
        ("`timeBudgetS` 11", lambda: client.resolve("b", good, time_budget_s=11.0)),
        ("`dynamicSafeDistanceM` -1", lambda: client.resolve("b", good, dynamic_safe_distance_m=-1.0)),
        ("an obstacle at z = NaN", lambda: client.resolve("b", good, [{"position": (1.0, 2.0, math.nan), "radius_m": 0.3}])),
        ("an obstacle of radius -0.3", lambda: client.resolve("b", good, [{"position": (1.0, 2.0, 0.0), "radius_m": -0.3}])),
        ("`metric.name` unknown", lambda: client.resolve("b", good, metric="happiness")),
    ])

    report.section("ResolveRedundancyStream",
                   "Three messages for r1, the object moving 5 cm along x each time; `current` only in the "
                   "first. Then a message naming an unknown robot: the stream ends with the error.")
    with client.resolve_stream("b") as stream:
        for k in range(1, 4):
            pose = types_pb2.Pose()
            pose.CopyFrom(b.start)
            pose.position.x += 0.05 * k
            current = list(b.team[0].start.values) if k == 1 else None
            queries = [resolve_query("r1", pose, current=current)]
            options = {"request_id": f"doc-stream-{k}"}
            report.request(resolve_request("b", queries, (), options))
            report.response(stream.resolve(queries, **options))
        queries = [resolve_query("r9", pose)]
        report.request(resolve_request("b", queries, (), {}))
        try:
            stream.resolve(queries)
            raise AssertionError("the stream took an unknown robot")
        except grpc.RpcError as error:
            report.error(error, "The stream ends with")

    limit = client.server_info().limits.max_resolve_streams
    report.section("ResolveRedundancyStream past the limit",
                   f"`limits.max_resolve_streams` is {limit}: {limit} streams are open (each has had one "
                   "answer), and one more is opened. Its first message gets the error; once the others are "
                   "closed, a new stream is served again.")
    query = [resolve_query("r1", b.start, current=list(b.team[0].start.values))]
    streams = [client.resolve_stream("b") for _ in range(limit)]
    try:
        for open_stream in streams:
            open_stream.resolve(query)
        extra = client.resolve_stream("b")
        try:
            extra.resolve(query)
            raise AssertionError("a stream past limits.max_resolve_streams was served")
        except grpc.RpcError as error:
            report.error(error)
            if error.code().name != "RESOURCE_EXHAUSTED":
                raise AssertionError(f"expected RESOURCE_EXHAUSTED, got {error.code().name}") from None
    finally:
        for open_stream in streams:
            open_stream.close()
    with client.resolve_stream("b") as stream:  # once they are closed, a new stream is served
        assert stream.resolve(query).results[0].status == planner_pb2.RESOLVE_STATUS_OK


def admission(report: Report, client: PlannerClient, stub: planner_pb2_grpc.PlannerStub) -> None:
    options = {"framework": "decoupled", "time_limit_s": 2.0, "threads": 1}
    threads = [threading.Thread(target=client.plan, args=("low_wall",), kwargs=options) for _ in range(2)]
    for t in threads:
        t.start()
    until = time.monotonic() + 5
    while client.server_info().active_plans < 2 and time.monotonic() < until:
        time.sleep(0.01)
    report.section("GetServerInfo", "Called while two plans run (the admission example below).")
    call(report, planner_pb2.GetServerInfoRequest(), client.server_info)
    report.section("Admission: a third plan while two run",
                   "`limits.max_concurrent_plans` is 2; two plans of 2 s run in other threads.")
    call(report, plan_request("b"), lambda: client.plan("b"), expect="RESOURCE_EXHAUSTED")
    report.text("An unknown problem at the same time: a loaded problem is looked up before admission.")
    call(report, plan_request("nowhere"), lambda: client.plan("nowhere"), expect="NOT_FOUND")
    assert client.server_info().active_plans == 2, "the plans ended before the examples of a full server"
    for t in threads:
        t.join()

    report.section("Cancellation", "A stream read until its first event, then cancelled by the client.")
    request = plan_request("low_wall", framework="decoupled", time_limit_s=10.0, threads=1, request_id="doc-cancel")
    report.request(request)
    events = stub.PlanObjectPathStream(request, timeout=30)
    next(events)
    events.cancel()
    try:
        next(events)
        raise AssertionError("a cancelled stream went on")
    except grpc.RpcError as error:
        report.error(error, "The client sees")


def shared_names(report: Report, client: PlannerClient, stub: planner_pb2_grpc.PlannerStub) -> None:
    report.section("A name that several loaded models share",
                   "Two problems named `twin` are loaded (the low_wall YAML renamed; the second has another "
                   "description, so another ID). Then a plan of `twin`, and one by the first's ID.")
    twin = LOW_WALL_YAML.replace("name: low_wall", "name: twin")
    ids = [client.load_problem(planner_pb2.InlineProblem(problem_yaml=text)).problem_id
           for text in (twin, twin.replace("description: a low wall", "description: another low wall"))]
    assert len(set(ids)) == 2
    report.block("Their IDs (`LoadProblemResponse.problemId`):", "\n".join(ids), "text")
    call(report, plan_request("twin", threads=1), lambda: client.plan("twin", threads=1), expect="INVALID_ARGUMENT")
    options = {"framework": "decoupled", "time_limit_s": 0.5, "threads": 1}
    report.request(plan_request(ids[0], **options))
    response = client.plan(ids[0], **options)
    assert response.problem_id == ids[0]
    report.block("Answer:", f"{planner_pb2.PlanStatus.Name(response.status)}: {response.message}", "text")

    report.text("Then a second environment named `pillar hall` (its pillar 1 m further along −x, so another ID). "
                "Each row is a real call that names `pillar hall`: the standalone request of the "
                "[standalone example](#example-a-standalone-robot), and the low_wall problem YAML with "
                "`file: pillar hall` (LoadProblem, and PlanObjectPath with it as `inlineProblem`).")
    hall = json.loads(json.dumps(PILLAR_HALL))
    hall["primitives"]["obstacles"][0]["cylinder"]["centerXM"] -= 1.0
    request = planner_pb2.LoadEnvironmentRequest(source=json_format.ParseDict(hall, types_pb2.EnvironmentSource()))
    assert not stub.LoadEnvironment(request).already_loaded
    b = next(p for p in client.list_problems() if p.name == "b")
    start = list(b.team[0].start.values)
    start[0], start[1] = 4.0, 5.0
    tip = compose(b.start, b.team[0].grasp)
    tip.position.x += 1.05
    tip.position.y -= 0.5
    standalone = planner_pb2.ResolveRedundancyRequest(
        standalone=planner_pb2.StandaloneRobot(robot_id="ur5_omni", environment_id="pillar hall"),
        queries=[resolve_query("", grasp_pose=tip, current=start)])
    in_hall = planner_pb2.InlineProblem(problem_yaml=LOW_WALL_YAML.replace("file: low wall", "file: pillar hall"))
    error_table(report, [
        ("ResolveRedundancy, `standalone.environmentId` `\"pillar hall\"`", lambda: stub.ResolveRedundancy(standalone)),
        ("LoadProblem, `file: pillar hall`", lambda: client.load_problem(in_hall)),
        ("PlanObjectPath, `inlineProblem` with `file: pillar hall`", lambda: client.plan(scene=in_hall)),
    ])


def drain(report: Report, client: PlannerClient, server: subprocess.Popen, log: Path) -> None:
    report.section("Draining (SIGTERM)",
                   "A 15 s plan runs; the server gets SIGTERM. Health turns NOT_SERVING, a new plan is "
                   "refused, read-only calls are still answered, and after drain_grace_s (10 s) the running "
                   "plan is cancelled.")
    result: dict[str, Any] = {}
    options = {"framework": "decoupled", "time_limit_s": 15.0, "threads": 1, "request_id": "doc-drain"}

    def run() -> None:
        result["response"] = client.plan("low_wall", **options)

    until = time.monotonic() + 10
    while client.server_info().active_plans > 0 and time.monotonic() < until:  # the cancelled plan ends
        time.sleep(0.01)
    worker = threading.Thread(target=run)
    worker.start()
    until = time.monotonic() + 5
    while client.server_info().active_plans < 1 and time.monotonic() < until:
        time.sleep(0.01)
    server.send_signal(signal.SIGTERM)
    time.sleep(0.3)
    report.block("Health (empty service name, and `m3plan.v1.Planner`):",
                 f"{client.health()}\n{client.health('m3plan.v1.Planner')}", "text")
    report.text("A new plan:")
    call(report, plan_request("b"), lambda: client.plan("b"), expect="UNAVAILABLE")
    active = client.server_info().active_plans
    report.text(f"GetServerInfo still answers (activePlans: {active}). The running plan's request and response:")
    report.request(plan_request("low_wall", **options))
    worker.join()
    report.response(result["response"], PLAN_SPEC)
    assert result["response"].status == planner_pb2.PLAN_STATUS_CANCELLED
    assert result["response"].message == "cancelled: the server is shutting down", result["response"].message
    code = server.wait(timeout=30)
    report.block("Server exit code:", str(code), "text")
    assert code == 0
    lines = [line for line in log.read_text().splitlines()
             if "doc-cancel" in line or "doc-drain" in line or "draining" in line or "grace" in line]
    report.block("The server's log lines of the cancelled stream and the drain:", "\n".join(lines), "text")


def start_server(binary: Path, config: Path, log: Path) -> tuple[subprocess.Popen, str]:
    PORT_FILE.unlink(missing_ok=True)
    server = subprocess.Popen([str(binary), "--config", str(config), "--listen", "127.0.0.1:0",
                               "--port-file", str(PORT_FILE)], stdout=log.open("w"), stderr=subprocess.STDOUT)
    until = time.monotonic() + 60
    while not PORT_FILE.exists():
        if server.poll() is not None or time.monotonic() > until:
            server.kill()
            sys.exit(f"api_examples.py: the server did not start; log: {log}")
        time.sleep(0.05)
    return server, "127.0.0.1:" + PORT_FILE.read_text().strip()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--server", help="use this running server (HOST:PORT) instead of starting one")
    parser.add_argument("--binary", type=Path, default=REPO / "build/server/m3plan-server")
    parser.add_argument("--config", type=Path, default=REPO / "configs/server.yaml")
    parser.add_argument("--log", type=Path, default=Path("/tmp/apidoc-server.log"), help="the started server's log")
    parser.add_argument("--out", type=Path, help="write the Markdown here (default: stdout)")
    args = parser.parse_args()

    server = None
    if args.server:
        address = args.server
    else:
        server, address = start_server(args.binary, args.config, args.log)
    report = Report()
    try:
        client = PlannerClient(address, timeout=60)
        client.wait_until_ready()
        stub = planner_pb2_grpc.PlannerStub(grpc.insecure_channel(address))
        models_and_lists(report, client, stub)
        planning(report, client, stub, address)
        resolving(report, client, stub)
        admission(report, client, stub)
        shared_names(report, client, stub)
        if server is not None:
            drain(report, client, server, args.log)
    finally:
        if server is not None and server.poll() is None:
            server.send_signal(signal.SIGTERM)
            server.wait(timeout=30)
    text = report.markdown()
    if args.out:
        args.out.write_text(text, encoding="utf-8")
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
