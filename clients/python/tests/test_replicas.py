"""The Python client behind two m3plan-server replicas, as the C++ CLI (tests/integration/replicas_test.cpp).

Each test starts two servers, A and B, with a config that preloads only the primitive robots
(robots/ur5_omni.yaml, robots/iiwa14_omni.yaml): configs/scenes/c-mesh.yaml's ur5_omni_mesh is
on a replica only once uploaded there. Fresh replicas for every test, since a plan that carries
its models may leave them loaded.
"""

from __future__ import annotations

import os
import tempfile
import unittest
from pathlib import Path

import grpc
import yaml

from m3plan_client import PlannerClient, lacks_uploaded_model, planner_pb2
from server_process import ServerProcess, required_environment

PLAN_TIME_LIMIT_S = 60.0
CALL_TIMEOUT_S = PLAN_TIME_LIMIT_S + 60.0
PLAN_OPTIONS = {"time_limit_s": PLAN_TIME_LIMIT_S, "threads": 1}
MESH_ROBOT = "../robots/ur5_omni_mesh.yaml"  # as c-mesh.yaml's team refers to it
ROUND_ROBIN_PLANS = 4


class UploadingTo(PlannerClient):
    """A client of one replica whose upload_scene goes to another client's: the uploads of a
    scene file land on one replica and its plan on another, as a load balancer may spread them."""

    def __init__(self, address: str, uploader: PlannerClient, timeout: float | None = None) -> None:
        super().__init__(address, timeout)
        self.uploader = uploader

    def upload_scene(self, path: str | os.PathLike[str]) -> planner_pb2.InlineProblem:
        return self.uploader.upload_scene(path)


class ReplicasTest(unittest.TestCase):
    """Two replicas; each stops with SIGTERM after the test (it must exit 0)."""

    configs: Path
    scene: Path

    @classmethod
    def setUpClass(cls) -> None:
        cls.configs = Path(required_environment("M3PLAN_CONFIGS")).resolve()
        cls.scene = cls.configs / "scenes" / "c-mesh.yaml"

    def setUp(self) -> None:
        scratch = tempfile.TemporaryDirectory(prefix="m3plan-python-replicas-")
        self.addCleanup(scratch.cleanup)
        self.scratch = Path(scratch.name)
        config = self.scratch / "replica.yaml"
        config.write_text(yaml.safe_dump(self.replica_config(), sort_keys=False))
        self.servers: dict[str, ServerProcess] = {}
        self.addCleanup(self.stop_servers)  # runs before scratch.cleanup, even if a start fails
        for name in ("a", "b"):
            self.servers[name] = ServerProcess(config, self.scratch, name)
        self.a = self.client(self.servers["a"].address)
        self.b = self.client(self.servers["b"].address)

    def replica_config(self) -> dict[str, object]:
        """configs/server.yaml's format, without the mesh robot and the scenes; paths absolute."""
        robots = [str(self.configs / "robots" / f"{name}.yaml") for name in ("ur5_omni", "iiwa14_omni")]
        return {
            "listen": "127.0.0.1:0",
            "preload": {"robots": robots, "problems": []},
            "workers": {"grpc_threads": 16, "plan_threads": 1},
            "drain_grace_s": 5,
            "limits": {"max_planning_time_s": 120, "max_concurrent_plans": 2, "max_robots": 8},
        }

    def client(self, target: str) -> PlannerClient:
        client = PlannerClient(target, timeout=CALL_TIMEOUT_S)
        self.addCleanup(client.close)  # cleanups run last in, first out: before the servers stop
        return client

    def stop_servers(self) -> None:
        failures = []
        for name, server in self.servers.items():
            code = server.stop()
            if code != 0:
                failures.append(f"replica {name} did not stop cleanly on SIGTERM (exit {code}):\n{server.log()}")
        if failures:
            raise AssertionError("\n".join(failures))

    def robot_ids(self, client: PlannerClient) -> set[str]:
        return {r.id for r in client.list_robots()}

    # -- a replica that lacks an upload ----------------------------------------------------------

    def test_a_replica_lacking_an_uploaded_robot_names_it(self) -> None:
        inline = self.a.upload_scene(self.scene)  # ur5_omni_mesh now on A only
        mesh_id = inline.references[MESH_ROBOT]
        self.assertIn(mesh_id, self.robot_ids(self.a))
        self.assertNotIn(mesh_id, self.robot_ids(self.b))
        # A caller's InlineProblem is sent as it is: no fallback, the error reaches the caller.
        with self.assertRaises(grpc.RpcError) as caught:
            self.b.plan(scene=inline, **PLAN_OPTIONS)
        self.assertEqual(caught.exception.code(), grpc.StatusCode.NOT_FOUND)
        self.assertIn(f"unknown robot '{mesh_id}'", caught.exception.details())
        self.assertTrue(lacks_uploaded_model(caught.exception, inline))
        with self.assertRaises(grpc.RpcError) as streamed:
            self.b.plan_with_progress(scene=inline, **PLAN_OPTIONS)
        self.assertEqual(streamed.exception.code(), grpc.StatusCode.NOT_FOUND)
        self.assertIn(f"'{mesh_id}'", streamed.exception.details())
        self.assertNotIn(mesh_id, self.robot_ids(self.b))
        # Another NOT_FOUND (a problem nobody loaded) is not taken for a missing upload.
        with self.assertRaises(grpc.RpcError) as unknown:
            self.b.plan("nowhere", **PLAN_OPTIONS)
        self.assertEqual(unknown.exception.code(), grpc.StatusCode.NOT_FOUND)
        self.assertFalse(lacks_uploaded_model(unknown.exception, inline))

    def test_a_scene_file_is_sent_whole_to_a_replica_lacking_its_uploads(self) -> None:
        planner = UploadingTo(self.servers["b"].address, uploader=self.a, timeout=CALL_TIMEOUT_S)
        self.addCleanup(planner.close)
        mesh_id = self.a.upload_scene(self.scene).references[MESH_ROBOT]
        self.assertNotIn(mesh_id, self.robot_ids(self.b))
        # Uploaded to A, planned on B: NOT_FOUND naming mesh_id, then the retry with the models.
        plan = planner.plan(scene=self.scene, **PLAN_OPTIONS)
        self.assertEqual(plan.status, planner_pb2.PLAN_STATUS_SOLVED, plan.message)
        self.assertTrue(plan.validation.valid, plan.validation.first_failure)
        self.assertEqual(len(plan.trajectories), 3)

    def test_a_streamed_scene_file_is_sent_whole_to_a_replica_lacking_its_uploads(self) -> None:
        planner = UploadingTo(self.servers["b"].address, uploader=self.a, timeout=CALL_TIMEOUT_S)
        self.addCleanup(planner.close)
        mesh_id = self.a.upload_scene(self.scene).references[MESH_ROBOT]
        self.assertNotIn(mesh_id, self.robot_ids(self.b))
        progress: list[planner_pb2.PlanProgress] = []
        plan = planner.plan_with_progress(scene=self.scene, on_progress=progress.append, **PLAN_OPTIONS)
        self.assertEqual(plan.status, planner_pb2.PLAN_STATUS_SOLVED, plan.message)
        self.assertGreaterEqual(len(progress), 1)

    # -- round robin -----------------------------------------------------------------------------

    def test_scene_files_planned_round_robin_over_two_replicas(self) -> None:
        both = self.client(f"ipv4:{self.servers['a'].address},{self.servers['b'].address}")
        for k in range(ROUND_ROBIN_PLANS):
            plan = both.plan(scene=self.scene, seed=k + 1, **PLAN_OPTIONS)
            self.assertEqual(plan.status, planner_pb2.PLAN_STATUS_SOLVED, f"plan {k + 1}: {plan.message}")
        served = {name: client.server_info().plans_served for name, client in (("a", self.a), ("b", self.b))}
        self.assertGreaterEqual(sum(served.values()), ROUND_ROBIN_PLANS)
        # Three calls a plan (two robot uploads, the plan) over two replicas: the plans alternate.
        self.assertTrue(all(n >= 1 for n in served.values()), f"plans served: {served}")


if __name__ == "__main__":
    unittest.main()
