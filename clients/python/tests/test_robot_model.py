"""read_robot_model: the files of a robot model found on disk, without a server.

Environment: PYTHONPATH with the generated stubs and m3plan_client (set by CTest,
clients/python/CMakeLists.txt); M3PLAN_CONFIGS, the configs directory (default: the repository's).
"""

from __future__ import annotations

import os
import tempfile
import unittest
from pathlib import Path
from unittest import mock

from m3plan_client import read_robot_model

CONFIGS = Path(os.environ.get("M3PLAN_CONFIGS") or Path(__file__).resolve().parents[3] / "configs")
MESH_PACKAGE = CONFIGS / "robots" / "ur5_omni_mesh"
# No package found through the environment unless a test sets it.
NO_PACKAGE_PATHS = {"M3PLAN_PACKAGE_PATH": "", "ROS_PACKAGE_PATH": ""}


def _urdf(collision_meshes: dict[str, str], visual_meshes: dict[str, str] | None = None) -> str:
    """A URDF of one link per entry {link: mesh filename}, with visual meshes on some links."""
    links = []
    for link, filename in collision_meshes.items():
        visual = (visual_meshes or {}).get(link)
        visual_xml = f'<visual><geometry><mesh filename="{visual}"/></geometry></visual>' if visual else ""
        links.append(
            f'<link name="{link}">{visual_xml}'
            f'<collision><geometry><mesh filename="{filename}" scale="1 1 1"/></geometry></collision></link>'
        )
    return f'<?xml version="1.0"?>\n<robot name="r">{"".join(links)}<link name="bare"/></robot>\n'


@mock.patch.dict(os.environ, NO_PACKAGE_PATHS)
class ReadRobotModelTest(unittest.TestCase):
    def setUp(self) -> None:
        scratch = tempfile.TemporaryDirectory(prefix="m3plan-python-model-")
        self.addCleanup(scratch.cleanup)
        self.scratch = Path(scratch.name)

    def write(self, relative: str, content: str | bytes) -> Path:
        path = self.scratch / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")
        return path

    def package(self, directory: str, name: str, meshes: dict[str, bytes]) -> Path:
        """A package `name` at scratch/directory with package.xml and meshes/<file>."""
        root = self.write(f"{directory}/package.xml", f"<package><name>{name}</name></package>").parent
        for file, content in meshes.items():
            self.write(f"{directory}/meshes/{file}", content)
        return root

    def test_mesh_robot_sends_its_collision_meshes_and_srdf(self) -> None:
        source = read_robot_model(CONFIGS / "robots" / "ur5_omni_mesh.yaml")
        meshes = sorted(f.name for f in (MESH_PACKAGE / "meshes").iterdir())
        self.assertEqual(len(meshes), 13)
        expected = {f"package://ur5_omni_mesh/meshes/{m}" for m in meshes}
        expected.add("package://ur5_omni_mesh/config/ur5_omni_mesh.srdf")
        self.assertEqual(set(source.files), expected)
        for mesh in meshes:  # keyed as written in the URDF, the content in binary
            reference = f"package://ur5_omni_mesh/meshes/{mesh}"
            self.assertIn(f'filename="{reference}"', source.urdf_xml)
            self.assertEqual(source.files[reference], (MESH_PACKAGE / "meshes" / mesh).read_bytes())
        srdf = (MESH_PACKAGE / "config" / "ur5_omni_mesh.srdf").read_bytes()
        self.assertEqual(source.files["package://ur5_omni_mesh/config/ur5_omni_mesh.srdf"], srdf)
        self.assertEqual(source.urdf_xml, (MESH_PACKAGE / "urdf" / "ur5_omni_mesh.urdf").read_text(encoding="utf-8"))

    def test_primitive_robot_sends_no_files(self) -> None:
        source = read_robot_model(CONFIGS / "robots" / "ur5_omni.yaml")
        self.assertEqual(dict(source.files), {})

    def test_unknown_package_names_the_link_reference_and_places_searched(self) -> None:
        self.write("robot.urdf", _urdf({"base_link": "package://no_such_pkg/meshes/base.stl"}))
        description = self.write("robot.yaml", "urdf: robot.urdf\npackages: {other: other}\n")
        with mock.patch.dict(os.environ, {"M3PLAN_PACKAGE_PATH": str(self.scratch / "nowhere")}):
            with self.assertRaises(ValueError) as caught:
                read_robot_model(description)
        message = str(caught.exception)
        for part in ("link 'base_link'", "'package://no_such_pkg/meshes/base.stl'", "no package 'no_such_pkg'",
                     "other → ", f"M3PLAN_PACKAGE_PATH ({self.scratch / 'nowhere'})", "ROS_PACKAGE_PATH (unset)"):
            self.assertIn(part, message)

    def test_missing_file_of_a_found_package_is_named(self) -> None:
        root = self.package("pkgs/robot_pkg", "robot_pkg", {})
        self.write("robot.urdf", _urdf({"arm": "package://robot_pkg/meshes/arm.stl"}))
        description = self.write("robot.yaml", "urdf: robot.urdf\npackages: {robot_pkg: pkgs/robot_pkg}\n")
        with self.assertRaises(ValueError) as caught:
            read_robot_model(description)
        self.assertIn("link 'arm'", str(caught.exception))
        self.assertIn(f"has no file {root / 'meshes' / 'arm.stl'}", str(caught.exception))

    def test_package_found_through_m3plan_package_path(self) -> None:
        # Two search directories: one holding the package, the other being it (its basename is the name).
        self.package("search/robot_pkg", "robot_pkg", {"arm.stl": b"solid arm\x00\xff"})
        self.package("tools_pkg", "tools_pkg", {"gripper.obj": b"v 0 0 0\n"})
        urdf = _urdf(
            {"arm": "package://robot_pkg/meshes/arm.stl", "gripper": "package://tools_pkg/meshes/gripper.obj"},
            visual_meshes={"arm": "package://robot_pkg/meshes/visual_only.dae"},  # not there, not needed
        )
        self.write("robot/robot.urdf", urdf)
        description = self.write("robot/robot.yaml", "urdf: robot.urdf\n")
        search = f"{self.scratch / 'empty'}:{self.scratch / 'search'}:{self.scratch / 'tools_pkg'}"
        with mock.patch.dict(os.environ, {"M3PLAN_PACKAGE_PATH": search}):
            source = read_robot_model(description)
        self.assertEqual(
            dict(source.files),
            {"package://robot_pkg/meshes/arm.stl": b"solid arm\x00\xff",
             "package://tools_pkg/meshes/gripper.obj": b"v 0 0 0\n"},
        )

    def test_description_packages_come_before_the_search_paths(self) -> None:
        self.package("mine/robot_pkg", "robot_pkg", {"arm.stl": b"mine"})
        self.package("ros/robot_pkg", "robot_pkg", {"arm.stl": b"ros"})
        self.write("robot.urdf", _urdf({"arm": "package://robot_pkg/meshes/arm.stl"}))
        description = self.write("robot.yaml", "urdf: robot.urdf\npackages: {robot_pkg: mine/robot_pkg}\n")
        with mock.patch.dict(os.environ, {"ROS_PACKAGE_PATH": str(self.scratch / "ros")}):
            self.assertEqual(read_robot_model(description).files["package://robot_pkg/meshes/arm.stl"], b"mine")
        self.write("robot.yaml", "urdf: robot.urdf\n")
        with mock.patch.dict(os.environ, {"ROS_PACKAGE_PATH": str(self.scratch / "ros")}):
            self.assertEqual(read_robot_model(description).files["package://robot_pkg/meshes/arm.stl"], b"ros")

    def test_file_references_and_plain_paths(self) -> None:
        absolute = self.write("elsewhere/abs.stl", b"abs")
        self.write("robot/meshes/rel.stl", b"rel")
        self.write("robot/meshes/plain.stl", b"plain")
        self.write("robot/robot.srdf", "<robot name='r'/>")
        self.write("robot/robot.urdf", _urdf({
            "a": f"file://{absolute}", "b": "file://meshes/rel.stl", "c": "meshes/plain.stl", "d": "meshes/plain.stl",
        }))
        description = self.write("robot/robot.yaml", "urdf: robot.urdf\nsrdf: robot.srdf\n")
        self.assertEqual(
            dict(read_robot_model(description).files),
            {f"file://{absolute}": b"abs", "file://meshes/rel.stl": b"rel", "meshes/plain.stl": b"plain",
             "robot.srdf": b"<robot name='r'/>"},
        )

    def test_missing_srdf_is_named(self) -> None:
        self.write("robot.urdf", _urdf({}))
        description = self.write("robot.yaml", "urdf: robot.urdf\nsrdf: package://robot_pkg/robot.srdf\n")
        with self.assertRaises(ValueError) as caught:
            read_robot_model(description)
        self.assertIn("srdf 'package://robot_pkg/robot.srdf': no package 'robot_pkg'", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
