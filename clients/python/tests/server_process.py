"""An m3plan-server started from the build tree for the tests (not a test module itself).

Environment (set by CTest, clients/python/CMakeLists.txt): M3PLAN_SERVER_BIN, the server program;
M3PLAN_CONFIGS, the configs directory (server.yaml, robots/, scenes/).
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

SERVER_START_TIMEOUT_S = 60.0
SERVER_STOP_TIMEOUT_S = 30.0


def required_environment(name: str) -> str:
    value = os.environ.get(name)
    if not value:
        raise RuntimeError(f"{name} is not set: run these tests with ctest (clients/python/CMakeLists.txt)")
    return value


class ServerProcess:
    """M3PLAN_SERVER_BIN with `config` on a free loopback port (its output in `scratch`/NAME.log),
    serving once the constructor returns. stop() ends it with SIGTERM."""

    def __init__(self, config: Path, scratch: Path, name: str = "server") -> None:
        binary = required_environment("M3PLAN_SERVER_BIN")
        port_file = scratch / f"{name}.port"
        self._log_path = scratch / f"{name}.log"
        self._log = self._log_path.open("wb")
        command = [binary, "--config", str(config), "--listen", "127.0.0.1:0", "--port-file", str(port_file)]
        self.process = subprocess.Popen(command, stdout=self._log, stderr=subprocess.STDOUT)
        try:
            self.port = self._wait_for_port(port_file)
        except BaseException:
            self.process.kill()
            self.process.wait()
            self._log.close()
            raise

    @property
    def address(self) -> str:
        return f"127.0.0.1:{self.port}"

    def _wait_for_port(self, port_file: Path) -> int:
        deadline = time.monotonic() + SERVER_START_TIMEOUT_S
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"m3plan-server exited with {self.process.returncode} at start:\n{self.log()}")
            try:
                return int(port_file.read_text().strip())
            except (FileNotFoundError, ValueError):  # not yet written, or half written
                time.sleep(0.05)
        raise RuntimeError(f"m3plan-server wrote no port in {SERVER_START_TIMEOUT_S} s:\n{self.log()}")

    def log(self) -> str:
        """The last 4000 characters of the server's output."""
        if not self._log.closed:
            self._log.flush()
        return self._log_path.read_text(errors="replace")[-4000:]

    def stop(self) -> int | None:
        """SIGTERM, then the exit code (0: a clean stop); None if it had to be killed."""
        self.process.send_signal(signal.SIGTERM)
        try:
            code: int | None = self.process.wait(timeout=SERVER_STOP_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
            code = None
        self._log.close()
        return code
