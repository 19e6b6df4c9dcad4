#!/usr/bin/python3
"""A fleet manager's control loop: upload a scene, plan it, then follow the plan on a
ResolveRedundancyStream at 20 Hz of simulated time while a pedestrian walks across one robot's
base path; the robot makes room and its f_RC drops while the person passes.

    PYTHONPATH=build/clients/python/generated:clients/python \\
        /usr/bin/python3 clients/python/examples/fleet_manager.py \\
        --server 127.0.0.1:50051 --scene configs/scenes/b.yaml --robot r1 --out pedestrian.png

Prints the robot's record (μ, F, B, f_RC with and without the person, its clearance to the person)
and, when matplotlib (Debian's python3-matplotlib) is importable, plots it to --out.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from m3plan_client import PlannerClient, planner_pb2
from m3plan_client.pedestrian import PedestrianRun, RobotStep, run_pedestrian_experiment


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--server", default=os.environ.get("M3PLAN_SERVER", "127.0.0.1:50051"),
                        help="planning server (default $M3PLAN_SERVER or 127.0.0.1:50051)")
    parser.add_argument("--scene", required=True, help="problem file; its robots and octree are uploaded")
    parser.add_argument("--robot", default="r1", help="the team member whose base path the person crosses")
    parser.add_argument("--out", default="fleet_manager.png", help="PNG of the record (needs matplotlib)")
    parser.add_argument("--time", type=float, default=30.0, help="planning time limit [s]")
    parser.add_argument("--rate", type=float, default=20.0, help="control rate [Hz] of simulated time")
    parser.add_argument("--every", type=int, default=5, help="print every n-th step")
    args = parser.parse_args(argv)

    with PlannerClient(args.server, timeout=args.time + 30.0) as client:
        print(f"{args.server}: {client.health()}")
        scene = client.upload_scene(args.scene)
        plan = client.plan(scene=scene, time_limit_s=args.time)
        status = planner_pb2.PlanStatus.Name(plan.status)
        if plan.status != planner_pb2.PLAN_STATUS_SOLVED:
            print(f"{args.scene}: {status}: {plan.message}")
            return 3
        print(f"{args.scene} ({plan.problem_id}): {status}, {len(plan.object_path)} waypoints, "
              f"{plan.path_length_m:.2f} m in {plan.object_path[-1].time_from_start_s:.1f} s")
        run = run_pedestrian_experiment(client, plan.problem_id, plan, args.robot, rate_hz=args.rate)
    print_run(run, args.every)
    if plot_run(run, args.out):
        print(f"plot: {args.out}")
    else:
        print("plot: skipped, matplotlib is not importable (Debian: python3-matplotlib)")
    return 0


def print_run(run: PedestrianRun, every: int) -> None:
    """The crossing and the robot's record, one row every `every` steps."""
    c = run.crossing
    print(f"pedestrian: r = {c.pedestrian.radius_m} m, {_norm(c.pedestrian.velocity):.2f} m/s, crosses {c.robot}'s "
          f"base path at ({c.point[0]:.2f}, {c.point[1]:.2f}) at {c.pedestrian_time_s:.2f} s, "
          f"{c.pedestrian_time_s - c.robot_time_s:.2f} s after the robot; planned miss {c.planned_miss_m:.2f} m")
    print(f"{'t [s]':>7} {'status':>8} {'μ':>6} {'F':>6} {'B':>6} {'f_RC':>6} {'f_RC*':>6} {'clear [m]':>9} "
          f"{'resid [m]':>9}   (f_RC*: without the pedestrian)")
    for step in run.steps()[::max(1, every)]:
        print(_row(step))
    steps = run.steps()
    encounter = run.encounter()
    clearances = [s.dynamic_clearance_m for s in steps if s.dynamic_clearance_m is not None]
    print(f"closed chain: worst residual {max(s.position_residual_m for s in steps):.2e} m; "
          + (f"closest clearance to the pedestrian {min(clearances):.3f} m" if clearances
             else "the server reported no clearance to the pedestrian"))
    if encounter:
        first, passed = encounter
        worst = min((s for s in steps if first <= s.time_s <= passed), key=lambda s: s.f_rc)
        print(f"within {run.safe_distance_m} m from {first:.2f} to {passed:.2f} s; lowest f_RC {worst.f_rc:.3f} at "
              f"{worst.time_s:.2f} s ({worst.baseline_f_rc:.3f} without the pedestrian)")


def _row(step: RobotStep) -> str:
    clearance = f"{step.dynamic_clearance_m:9.3f}" if step.dynamic_clearance_m is not None else f"{'-':>9}"
    return (f"{step.time_s:7.2f} {step.status.removeprefix('RESOLVE_STATUS_'):>8} {step.dexterity:6.3f} "
            f"{step.formation:6.3f} {step.clearance:6.3f} {step.f_rc:6.3f} {step.baseline_f_rc:6.3f} {clearance} "
            f"{step.position_residual_m:9.1e}")


def plot_run(run: PedestrianRun, path: str) -> bool:
    """μ, F, B and f_RC (with and without the person) and the clearance to the person against time,
    to a PNG; False when matplotlib is not importable."""
    try:
        import matplotlib

        matplotlib.use("Agg")  # files only, no display
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    steps = run.steps()
    t = [s.time_s for s in steps]
    figure, (metric_axes, clearance_axes) = plt.subplots(2, 1, sharex=True, figsize=(10, 7))
    metric_axes.plot(t, [s.dexterity for s in steps], label="μ (dexterity)")
    metric_axes.plot(t, [s.formation for s in steps], label="F (formation)")
    metric_axes.plot(t, [s.clearance for s in steps], label="B (clearance)")
    metric_axes.plot(t, [s.f_rc for s in steps], label="f_RC", linewidth=2)
    metric_axes.plot(t, [s.baseline_f_rc for s in steps], "k--", label="f_RC without the pedestrian", linewidth=1)
    metric_axes.set_ylabel("metric")
    metric_axes.set_ylim(0.0, 1.05)
    metric_axes.legend(loc="lower left")
    metric_axes.set_title(f"{run.crossing.robot}: a pedestrian crosses its base path")
    known = [(s.time_s, s.dynamic_clearance_m) for s in steps if s.dynamic_clearance_m is not None]
    clearance_axes.plot([k[0] for k in known], [k[1] for k in known], label="base clearance to the pedestrian")
    clearance_axes.axhline(0.2, color="r", linestyle=":", label="0.2 m")
    clearance_axes.axhline(run.safe_distance_m, color="g", linestyle=":", label="safe distance")
    clearance_axes.set_ylim(0.0, 3.0)
    clearance_axes.set_ylabel("clearance [m]")
    clearance_axes.set_xlabel("time [s]")
    clearance_axes.legend(loc="upper right")
    encounter = run.encounter()
    for axes in (metric_axes, clearance_axes):
        axes.grid(True, alpha=0.3)
        if encounter:
            axes.axvspan(encounter[0], encounter[1], color="0.85")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return True


def _norm(v: Sequence[float]) -> float:
    return (v[0] ** 2 + v[1] ** 2) ** 0.5


if __name__ == "__main__":
    sys.exit(main())
