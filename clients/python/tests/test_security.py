"""The Python client's TLS, mutual TLS and bearer tokens against a real m3plan-server, as the C++
CLI's (tests/integration/security_test.cpp).

Certificates are made at test time by tests/integration/make_test_certs.sh, with openssl: ca.crt
signs server.crt (for 127.0.0.1) and client.crt; stranger.crt is a CA nobody trusts. Environment
as test_client.py (M3PLAN_SERVER_BIN, M3PLAN_CONFIGS; set by CTest).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path
from typing import Any
from unittest import mock

import grpc
import yaml

from m3plan_client import PlannerClient, planner_pb2, resolve_query
from server_process import ServerProcess, required_environment

MAKE_CERTS = Path(__file__).resolve().parents[3] / "tests" / "integration" / "make_test_certs.sh"
TOKEN = "python-token-1"
PLAN_OPTIONS = {"time_limit_s": 30.0, "threads": 1}
CALL_TIMEOUT_S = 60.0
REFUSED_TIMEOUT_S = 5.0  # a handshake that fails fails fast; this only bounds a wrong outcome


class SecureServer:
    """Certificates in a fresh directory and one m3plan-server with TLS (`tls` added to its
    certificate and key) and the tokens file TOKEN is in; stop() ends it and removes the directory."""

    def __init__(self, name: str, tls: dict[str, str] | None = None) -> None:
        openssl = shutil.which("openssl")
        if openssl is None:
            raise RuntimeError("openssl is not on PATH: the TLS tests need it to make their certificates")
        self._scratch = tempfile.TemporaryDirectory(prefix=f"m3plan-python-{name}-")
        self.dir = Path(self._scratch.name)
        try:
            made = subprocess.run([str(MAKE_CERTS), str(self.dir)], capture_output=True, text=True, check=False)
            if made.returncode != 0:
                raise RuntimeError(f"{MAKE_CERTS} failed ({made.returncode}):\n{made.stdout}{made.stderr}")
            tokens = self.dir / "tokens.txt"
            tokens.write_text(f"# the Python client's tests\n{TOKEN}\n")
            configs = Path(required_environment("M3PLAN_CONFIGS")).resolve()
            config = {
                "listen": "127.0.0.1:0",
                "preload": {"problems": [str(configs / "scenes" / "b.yaml")]},
                "tls": {"certificate": self.file("server.crt"), "private_key": self.file("server.key"), **(tls or {})},
                "auth": {"tokens_file": str(tokens)},
            }
            config_path = self.dir / f"{name}.yaml"
            config_path.write_text(yaml.safe_dump(config, sort_keys=False))
            self.process = ServerProcess(config_path, self.dir, name)
        except BaseException:
            self._scratch.cleanup()
            raise

    def file(self, name: str) -> str:
        return str(self.dir / name)

    @property
    def address(self) -> str:
        return self.process.address

    def stop(self) -> None:
        """SIGTERM; raises AssertionError, with the server's log, unless it exits 0."""
        code = self.process.stop()
        log = self.process.log()
        self._scratch.cleanup()
        if code != 0:
            raise AssertionError(f"m3plan-server did not stop cleanly on SIGTERM (exit {code}):\n{log}")


class SecureServerTest(unittest.TestCase):
    """A server for the class; clients made by client() are closed after each test."""

    server: SecureServer
    name = "server"
    tls: dict[str, str] | None = None

    @classmethod
    def setUpClass(cls) -> None:
        cls.server = SecureServer(cls.name, cls.tls)

    @classmethod
    def tearDownClass(cls) -> None:
        cls.server.stop()

    def setUp(self) -> None:
        # A token in the environment of the test run must not reach the clients that should have none.
        environment = mock.patch.dict(os.environ)
        environment.start()
        self.addCleanup(environment.stop)
        os.environ.pop("M3PLAN_TOKEN", None)

    def client(self, timeout: float = CALL_TIMEOUT_S, **security: Any) -> PlannerClient:
        client = PlannerClient(self.server.address, timeout=timeout, **security)
        self.addCleanup(client.close)
        return client

    def assertRefused(self, client: PlannerClient, code: grpc.StatusCode, details: str = "") -> None:
        with self.assertRaises(grpc.RpcError) as caught:
            client.list_problems()
        self.assertEqual(caught.exception.code(), code, caught.exception.details())
        self.assertIn(details, caught.exception.details() or "")


class TlsTokensTest(SecureServerTest):
    """TLS with bearer tokens: health open, Planner calls only with the token."""

    name = "tls-tokens"

    def trusting(self, **security: Any) -> PlannerClient:
        return self.client(tls_ca=self.server.file("ca.crt"), **security)

    def test_health_over_tls_needs_no_token(self) -> None:
        client = self.trusting()
        client.wait_until_ready(timeout=10.0)
        self.assertEqual(client.health(), "SERVING")

    def test_calls_without_a_valid_token_are_unauthenticated(self) -> None:
        self.assertRefused(self.trusting(), grpc.StatusCode.UNAUTHENTICATED, "needs a bearer token")
        self.assertRefused(self.trusting(token="python-token-2"), grpc.StatusCode.UNAUTHENTICATED, "not valid")
        # Streams are refused too: the plan stream and the resolve stream.
        anonymous = self.trusting()
        with self.assertRaises(grpc.RpcError) as streamed:
            list(anonymous.plan_events("b", **PLAN_OPTIONS))
        self.assertEqual(streamed.exception.code(), grpc.StatusCode.UNAUTHENTICATED)
        with self.assertRaises(grpc.RpcError) as resolving:
            with anonymous.resolve_stream("b") as stream:
                stream.resolve([resolve_query("r1", (3.0, 7.5, 1.0, 0.0, 0.0, 1.5708))])
        self.assertEqual(resolving.exception.code(), grpc.StatusCode.UNAUTHENTICATED)

    def test_the_token_opens_every_kind_of_call(self) -> None:
        client = self.trusting(token=TOKEN)
        self.assertIn("b", {p.name for p in client.list_problems()})
        plan = client.plan("b", **PLAN_OPTIONS)  # unary
        self.assertEqual(plan.status, planner_pb2.PLAN_STATUS_SOLVED, plan.message)
        self.assertTrue(plan.validation.valid, plan.validation.first_failure)
        kinds = [e.WhichOneof("event") for e in client.plan_events("b", **PLAN_OPTIONS)]  # server stream
        self.assertEqual(kinds[-1], "result")
        starts = {t.robot: list(t.points[0].positions) for t in plan.trajectories}
        pose = plan.object_path[1].pose
        with client.resolve_stream(plan.problem_id) as stream:  # both ways
            response = stream.resolve([resolve_query(r, pose, current=q) for r, q in starts.items()])
        self.assertEqual([r.status for r in response.results], [planner_pb2.RESOLVE_STATUS_OK] * len(starts))
        # The health check works with a token as well.
        self.assertEqual(client.health(), "SERVING")

    def test_the_token_from_m3plan_token(self) -> None:
        os.environ["M3PLAN_TOKEN"] = f"{TOKEN}\n"  # as `export M3PLAN_TOKEN=$(cat file)` may leave it
        self.assertIn("b", {p.name for p in self.trusting().list_problems()})
        # An explicit token wins over the environment's.
        self.assertRefused(self.trusting(token="python-token-2"), grpc.StatusCode.UNAUTHENTICATED, "not valid")

    def test_a_client_that_does_not_trust_the_server_is_refused(self) -> None:
        self.assertRefused(self.client(REFUSED_TIMEOUT_S, token=TOKEN), grpc.StatusCode.UNAVAILABLE)  # plaintext
        distrustful = self.client(REFUSED_TIMEOUT_S, tls_ca=self.server.file("stranger.crt"), token=TOKEN)
        self.assertRefused(distrustful, grpc.StatusCode.UNAVAILABLE)


class MutualTlsTest(SecureServerTest):
    """Mutual TLS: the server requires a client certificate ca.crt signed."""

    name = "mutual-tls"
    tls = {"client_ca": "ca.crt"}  # relative to the config file, in the certificates' directory

    def test_a_client_without_a_certificate_is_refused(self) -> None:
        client = self.client(REFUSED_TIMEOUT_S, tls_ca=self.server.file("ca.crt"), token=TOKEN)
        self.assertRefused(client, grpc.StatusCode.UNAVAILABLE)

    def test_a_certificate_the_ca_did_not_sign_is_refused(self) -> None:
        stranger = self.client(
            REFUSED_TIMEOUT_S,
            tls_ca=self.server.file("ca.crt"),
            tls_cert=self.server.file("stranger.crt"),
            tls_key=self.server.file("stranger.key"),
            token=TOKEN,
        )
        self.assertRefused(stranger, grpc.StatusCode.UNAVAILABLE)

    def test_the_client_certificate_is_accepted(self) -> None:
        client = self.client(
            tls_ca=self.server.file("ca.crt"),
            tls_cert=self.server.file("client.crt"),
            tls_key=self.server.file("client.key"),
            token=TOKEN,
        )
        self.assertEqual(client.health(), "SERVING")
        self.assertIn("b", {p.name for p in client.list_problems()})


class SecurityArgumentsTest(unittest.TestCase):
    """Bad TLS arguments are refused when the client is made, naming the argument (no server)."""

    def setUp(self) -> None:
        scratch = tempfile.TemporaryDirectory(prefix="m3plan-python-tls-args-")
        self.addCleanup(scratch.cleanup)
        self.dir = Path(scratch.name)
        self.pem = self.dir / "some.crt"
        self.pem.write_text("-----BEGIN CERTIFICATE-----\nnot checked here\n-----END CERTIFICATE-----\n")

    def test_a_missing_pem_file_is_named(self) -> None:
        missing = self.dir / "missing.crt"
        with self.assertRaises(FileNotFoundError) as caught:
            PlannerClient("127.0.0.1:1", tls_ca=missing)
        self.assertIn("tls_ca", str(caught.exception))
        self.assertIn(str(missing), str(caught.exception))
        with self.assertRaises(FileNotFoundError) as key:
            PlannerClient("127.0.0.1:1", tls_ca=self.pem, tls_cert=self.pem, tls_key=missing)
        self.assertIn("tls_key", str(key.exception))

    def test_a_file_that_is_not_pem_is_named(self) -> None:
        text = self.dir / "token.txt"
        text.write_text("not a certificate\n")
        with self.assertRaises(ValueError) as caught:
            PlannerClient("127.0.0.1:1", tls_ca=self.pem, tls_cert=text, tls_key=self.pem)
        self.assertIn(f"tls_cert {text}", str(caught.exception))
        with self.assertRaises(ValueError) as directory:
            PlannerClient("127.0.0.1:1", tls_ca=self.dir)
        self.assertIn(f"tls_ca {self.dir}", str(directory.exception))

    def test_a_client_certificate_needs_its_key_and_the_ca(self) -> None:
        with self.assertRaises(ValueError):
            PlannerClient("127.0.0.1:1", tls_ca=self.pem, tls_cert=self.pem)
        with self.assertRaises(ValueError):
            PlannerClient("127.0.0.1:1", tls_ca=self.pem, tls_key=self.pem)
        with self.assertRaises(ValueError):
            PlannerClient("127.0.0.1:1", tls_cert=self.pem, tls_key=self.pem)


if __name__ == "__main__":
    unittest.main()
