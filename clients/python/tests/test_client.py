"""The Python client against a real m3plan-server, started on a free port for these tests.

Environment (set by CTest, clients/python/CMakeLists.txt): M3PLAN_SERVER_BIN, the server program;
M3PLAN_CONFIGS, the configs directory (server.yaml, robots/, scenes/); PYTHONPATH with the
generated stubs and m3plan_client.
"""

from __future__ import annotations

import math
import tempfile
import unittest
from pathlib import Path

import grpc
import yaml

from m3plan_client import (
    PlannerClient,
    make_pose,
    planner_pb2,
    pose_to_xyzrpy,
    quaternion_from_rpy,
    resolve_query,
)
from m3plan_client.pedestrian import run_pedestrian_experiment
from server_process import ServerProcess, required_environment

PLAN_TIME_LIMIT_S = 30.0
MAX_POSITION_RESIDUAL_M = 1e-4  # the closed chain holds: IK's tolerance


class PoseHelperTest(unittest.TestCase):
    """(x, y, z, roll, pitch, yaw) ↔ Pose, with R = Rz(yaw) · Ry(pitch) · Rx(roll)."""

    def test_yaw_quarter_turn(self) -> None:
        pose = make_pose(3.0, 7.5, 1.0, yaw=math.pi / 2)
        self.assertAlmostEqual(pose.orientation.z, math.sqrt(0.5))
        self.assertAlmostEqual(pose.orientation.w, math.sqrt(0.5))
        self.assertEqual((pose.position.x, pose.position.y, pose.position.z), (3.0, 7.5, 1.0))

    def test_rotation_order_is_z_y_x(self) -> None:
        # Rz(yaw)·Ry(pitch)·Rx(roll) as a Hamilton product qz ⊗ qy ⊗ qx.
        roll, pitch, yaw = 0.3, -0.4, 2.0
        qx = (math.sin(roll / 2), 0.0, 0.0, math.cos(roll / 2))
        qy = (0.0, math.sin(pitch / 2), 0.0, math.cos(pitch / 2))
        qz = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
        expected = _hamilton(_hamilton(qz, qy), qx)
        for got, want in zip(quaternion_from_rpy(roll, pitch, yaw), expected):
            self.assertAlmostEqual(got, want)

    def test_round_trip(self) -> None:
        values = (1.0, -2.0, 0.5, 0.2, -0.7, -2.9)
        for got, want in zip(pose_to_xyzrpy(make_pose(*values)), values):
            self.assertAlmostEqual(got, want)


def _hamilton(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float, float]:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


class PlannerServerTest(unittest.TestCase):
    """One m3plan-server for the class, stopped with SIGTERM at the end (it must exit 0)."""

    server: ServerProcess
    client: PlannerClient
    configs: Path

    @classmethod
    def setUpClass(cls) -> None:
        cls.configs = Path(required_environment("M3PLAN_CONFIGS"))
        cls._scratch = tempfile.TemporaryDirectory(prefix="m3plan-python-test-")
        try:
            cls.server = ServerProcess(cls.configs / "server.yaml", Path(cls._scratch.name))
        except BaseException:
            cls._scratch.cleanup()
            raise
        cls.client = PlannerClient(cls.server.address, timeout=PLAN_TIME_LIMIT_S + 30.0)
        cls.client.wait_until_ready(timeout=10.0)
        cls._plan_b: planner_pb2.PlanObjectPathResponse | None = None

    @classmethod
    def tearDownClass(cls) -> None:
        cls.client.close()
        code = cls.server.stop()
        log = cls.server.log()
        cls._scratch.cleanup()
        if code != 0:
            raise AssertionError(f"m3plan-server did not stop cleanly on SIGTERM (exit {code}):\n{log}")

    @classmethod
    def plan_b(cls) -> planner_pb2.PlanObjectPathResponse:
        """Problem b planned once for the tests that follow its path."""
        if cls._plan_b is None:
            cls._plan_b = cls.client.plan("b", time_limit_s=PLAN_TIME_LIMIT_S)
        return cls._plan_b

    def problem(self, name: str) -> planner_pb2.ProblemInfo:
        return next(p for p in self.client.list_problems() if p.name == name)

    # -- service state ---------------------------------------------------------------------------

    def test_health_is_serving(self) -> None:
        self.assertEqual(self.client.health(), "SERVING")

    def test_server_info(self) -> None:
        info = self.client.server_info()
        self.assertEqual(info.server.name, "m3plan-server")
        self.assertTrue(info.server.version)
        self.assertEqual(info.limits.max_planning_time_s, 120.0)  # configs/server.yaml
        self.assertEqual(info.limits.max_robots, 8)
        self.assertGreater(info.uptime_s, 0.0)

    def test_list_problems_has_the_preloaded_scenes(self) -> None:
        problems = {p.name: p for p in self.client.list_problems()}
        self.assertLessEqual(set("abcdef"), set(problems))
        self.assertEqual([m.name for m in problems["b"].team], ["r1", "r2"])
        self.assertTrue(all(p.id.startswith("problem-") for p in problems.values()))

    # -- planning --------------------------------------------------------------------------------

    def test_plan_b_is_solved_and_valid(self) -> None:
        plan = self.client.plan("b", time_limit_s=PLAN_TIME_LIMIT_S, request_id="python-plan-b")
        self.assertEqual(plan.status, planner_pb2.PLAN_STATUS_SOLVED, plan.message)
        self.assertTrue(plan.validation.valid, plan.validation.first_failure)
        self.assertEqual(plan.request_id, "python-plan-b")
        self.assertEqual(plan.problem_id, self.problem("b").id)
        team = [m.name for m in self.problem("b").team]
        self.assertEqual([t.robot for t in plan.trajectories], team)
        self.assertEqual([m.robot for m in plan.metrics], team)
        for trajectory in plan.trajectories:
            self.assertEqual(len(trajectory.points), len(plan.object_path), trajectory.robot)
            self.assertEqual(len(trajectory.joint_names), 9, trajectory.robot)  # x, y, yaw + 6 UR5 joints
            for point in trajectory.points:
                self.assertEqual(len(point.positions), 9)
        times = [w.time_from_start_s for w in plan.object_path]
        self.assertEqual(times, sorted(times))
        self.assertGreater(plan.path_length_m, 0.0)

    def test_plan_with_progress_reports_then_returns(self) -> None:
        progress: list[planner_pb2.PlanProgress] = []
        plan = self.client.plan_with_progress(
            "c", time_limit_s=PLAN_TIME_LIMIT_S, on_progress=progress.append, request_id="python-progress"
        )
        self.assertEqual(plan.status, planner_pb2.PLAN_STATUS_SOLVED, plan.message)
        self.assertGreaterEqual(len(progress), 1)
        self.assertTrue(all(p.request_id == "python-progress" for p in progress))
        self.assertTrue(all(p.time_limit_s == PLAN_TIME_LIMIT_S for p in progress))
        elapsed = [p.elapsed_s for p in progress]
        self.assertEqual(elapsed, sorted(elapsed))
        # On the raw stream: the result is the last event.
        kinds = [e.WhichOneof("event") for e in self.client.plan_events("b", time_limit_s=PLAN_TIME_LIMIT_S)]
        self.assertGreaterEqual(kinds.count("progress"), 1)
        self.assertEqual(kinds[-1], "result")
        self.assertEqual(kinds.count("result"), 1)

    def test_plan_an_uploaded_scene(self) -> None:
        scene = self.configs / "scenes" / "b.yaml"
        inline = self.client.upload_scene(scene)
        robots = {r.name: r.id for r in self.client.list_robots()}
        # Content-addressed: the upload is the preloaded model.
        self.assertEqual(dict(inline.references), {"../robots/ur5_omni.yaml": robots["ur5_omni"]})
        plan = self.client.plan(scene=inline, time_limit_s=PLAN_TIME_LIMIT_S)
        self.assertEqual(plan.status, planner_pb2.PLAN_STATUS_SOLVED, plan.message)
        self.assertTrue(plan.validation.valid)

    def test_upload_a_mesh_robot(self) -> None:
        # The server builds it from the uploaded meshes and SRDF alone (configs/robots/ur5_omni_mesh/).
        description = self.configs / "robots" / "ur5_omni_mesh.yaml"
        loaded = self.client.load_robot(description)
        self.assertEqual(loaded.robot.name, "ur5_omni_mesh")
        self.assertEqual(loaded.robot.dof, 9)
        self.assertIn(loaded.robot_id, {r.id for r in self.client.list_robots()})
        self.assertTrue(self.client.load_robot(description).already_loaded)

    def test_load_an_uploaded_mesh_scene(self) -> None:
        inline = self.client.upload_scene(self.configs / "scenes" / "c-mesh.yaml")
        robots = {r.name: r.id for r in self.client.list_robots()}
        expected = {f"../robots/{name}.yaml": robots[name] for name in ("ur5_omni_mesh", "iiwa14_omni")}
        self.assertEqual(dict(inline.references), expected)
        problem = self.client.load_problem(inline).problem
        self.assertEqual(problem.name, "c-mesh")
        self.assertEqual([m.name for m in problem.team], ["r1", "r2", "r3"])

    def test_unknown_problem_is_not_found(self) -> None:
        with self.assertRaises(grpc.RpcError) as caught:
            self.client.plan("no-such-problem", time_limit_s=1.0)
        self.assertEqual(caught.exception.code(), grpc.StatusCode.NOT_FOUND)
        self.assertIn("no-such-problem", caught.exception.details())

    def test_unknown_option_is_refused_before_sending(self) -> None:
        with self.assertRaises(TypeError) as caught:
            self.client.plan("b", time_limt_s=1.0)
        self.assertIn("time_limt_s", str(caught.exception))

    # -- redundancy resolution -------------------------------------------------------------------

    def test_bad_configuration_length_is_invalid_argument(self) -> None:
        plan = self.plan_b()
        start = list(plan.trajectories[0].points[0].positions)
        with self.assertRaises(grpc.RpcError) as caught:
            self.client.resolve(plan.problem_id, [resolve_query("r1", plan.object_path[1].pose, current=start[:-1])])
        self.assertEqual(caught.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("current", caught.exception.details())

    def test_resolve_one_robot_along_the_plan(self) -> None:
        plan = self.plan_b()
        planned = plan.trajectories[0]
        self.assertEqual(planned.robot, "r1")
        current = list(planned.points[0].positions)
        for k in range(1, 11):
            response = self.client.resolve(
                plan.problem_id, [resolve_query("r1", plan.object_path[k].pose, current=current)], request_id=f"wp-{k}"
            )
            self.assertEqual(response.request_id, f"wp-{k}")
            (result,) = response.results
            self.assertEqual(result.status, planner_pb2.RESOLVE_STATUS_OK, result.message)
            self.assertLessEqual(result.position_residual_m, MAX_POSITION_RESIDUAL_M)
            self.assertTrue(result.metric.ok)
            self.assertFalse(result.HasField("dynamic_clearance_m"))  # the request named no obstacle
            self.assertGreater(result.metric.value, 0.0)
            q = list(result.configuration.values)
            self.assertEqual(len(q), 9)
            # A tracking step: the base moves by at most its step limit (0.1 m) from the last one,
            # and stays near the plan's base at this waypoint.
            self.assertLessEqual(math.hypot(q[0] - current[0], q[1] - current[1]), 0.1 + 1e-9)
            expected = planned.points[k].positions
            self.assertLess(math.hypot(q[0] - expected[0], q[1] - expected[1]), 0.1)
            current = q

    def test_resolve_needs_current_outside_a_stream(self) -> None:
        plan = self.plan_b()
        with self.assertRaises(grpc.RpcError) as caught:
            self.client.resolve(plan.problem_id, [resolve_query("r1", plan.object_path[1].pose)])
        self.assertEqual(caught.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("current", caught.exception.details())

    def test_resolve_stream_keeps_warm_starts(self) -> None:
        plan = self.plan_b()
        starts = {t.robot: list(t.points[0].positions) for t in plan.trajectories}
        with self.client.resolve_stream(plan.problem_id) as stream:
            previous = dict(starts)
            for k in range(1, 8):
                pose = plan.object_path[k].pose
                queries = [resolve_query(r, pose, current=starts[r] if k == 1 else None) for r in starts]
                response = stream.resolve(queries)
                self.assertEqual([r.robot for r in response.results], list(starts))
                for result in response.results:
                    self.assertEqual(result.status, planner_pb2.RESOLVE_STATUS_OK, result.message)
                    # The stream's warm start is its last answer: a one-off resolve given that
                    # answer as `current` gives the same configuration (the resolver is deterministic).
                    alone = self.client.resolve(
                        plan.problem_id, [resolve_query(result.robot, pose, current=previous[result.robot])]
                    ).results[0]
                    difference = max(
                        abs(a - b) for a, b in zip(result.configuration.values, alone.configuration.values, strict=True)
                    )
                    self.assertLess(difference, 1e-9, f"step {k}, {result.robot}")
                    previous[result.robot] = list(result.configuration.values)
        # A new stream has no warm start yet.
        with self.assertRaises(grpc.RpcError) as caught:
            with self.client.resolve_stream(plan.problem_id) as stream:
                stream.resolve([resolve_query("r1", plan.object_path[1].pose)])
        self.assertEqual(caught.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("current", caught.exception.details())

    # -- the pedestrian --------------------------------------------------------------------------

    def test_pedestrian_crossing_scene_b(self) -> None:
        """Along b's plan at 20 Hz a pedestrian (sphere, r = 0.3 m) crosses r1's base path at 1 m/s:
        the chain stays closed, every base stays 0.2 m clear of the person, and r1's f_RC (or μ)
        drops while the person passes and is back within 2 s after."""
        plan = self.plan_b()
        self.assertEqual(plan.status, planner_pb2.PLAN_STATUS_SOLVED)
        run = run_pedestrian_experiment(
            self.client, plan.problem_id, plan, "r1", rate_hz=20.0, speed_mps=1.0, radius_m=0.3
        )
        self.assertAlmostEqual(math.hypot(*run.crossing.pedestrian.velocity), 1.0)
        self.assertGreater(len(run.samples), 20 * plan.object_path[-1].time_from_start_s)

        for sample in run.samples:
            for robot, result in sample.results.items():
                where = f"t = {sample.time_s:.2f} s, {robot}"
                self.assertEqual(result.status, planner_pb2.RESOLVE_STATUS_OK, f"{where}: {result.message}")
                self.assertLessEqual(result.position_residual_m, MAX_POSITION_RESIDUAL_M, where)

        unset = [s.time_s for s in run.samples for r in s.results.values() if not r.HasField("dynamic_clearance_m")]
        self.assertFalse(
            unset,
            f"ResolveResult.dynamic_clearance_m is unset at {len(unset)} of {len(run.samples)} steps "
            "although every request named the pedestrian: the server does not honour obstacles",
        )
        half_diagonal = self.footprint_half_diagonal("b", "r1")
        for sample in run.samples:
            for robot, result in sample.results.items():
                where = f"t = {sample.time_s:.2f} s, {robot}"
                self.assertGreaterEqual(result.dynamic_clearance_m, 0.2, where)
        for step in run.steps():
            # The server's clearance is the footprint's: between the base centre's distance to the
            # person and that less the footprint's half diagonal (both less the person's radius).
            beyond_centre = step.centre_distance_m - run.crossing.pedestrian.radius_m
            where = f"t = {step.time_s:.2f} s"
            self.assertLessEqual(step.dynamic_clearance_m, beyond_centre + 1e-3, where)
            self.assertGreaterEqual(step.dynamic_clearance_m, beyond_centre - half_diagonal - 1e-3, where)

        encounter = run.encounter()
        self.assertIsNotNone(encounter, f"the pedestrian never came within {run.safe_distance_m} m of r1")
        first, passed = encounter
        steps = run.steps()
        during = [s for s in steps if first <= s.time_s <= passed]
        worst_f = min(s.f_rc / s.baseline_f_rc for s in during)
        worst_mu = min(s.dexterity / s.baseline_dexterity for s in during)
        self.assertLessEqual(
            min(worst_f, worst_mu), 0.9,
            f"neither f_RC nor μ of r1 dropped by 10% while the pedestrian passed ({first:.2f}–{passed:.2f} s): "
            f"lowest f_RC ratio {worst_f:.3f}, μ ratio {worst_mu:.3f}",
        )
        after = [s for s in steps if passed + 2.0 <= s.time_s <= passed + 4.0]
        self.assertTrue(after, "the path ends less than 2 s after the pedestrian has passed")
        for s in after:
            self.assertGreaterEqual(
                s.f_rc, 0.95 * s.baseline_f_rc,
                f"t = {s.time_s:.2f} s, {s.time_s - passed:.2f} s after the pedestrian passed: f_RC {s.f_rc:.3f} "
                f"against {s.baseline_f_rc:.3f} without it",
            )

    def footprint_half_diagonal(self, scene: str, robot: str) -> float:
        """Half the diagonal of a team member's base footprint, from its robot description."""
        problem_file = self.configs / "scenes" / f"{scene}.yaml"
        problem = yaml.safe_load(problem_file.read_text())
        member = next(m for m in problem["team"] if m["name"] == robot)
        description = yaml.safe_load((problem_file.parent / member["robot"]).read_text())
        footprint = description["base"]["footprint"]
        return math.hypot(footprint["length"], footprint["width"]) / 2


if __name__ == "__main__":
    unittest.main()
