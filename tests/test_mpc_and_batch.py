"""The MPC baseline's interface and limits, and batched runs in worker processes."""

import dataclasses
import math

import pytest

from fuzzy_diag.scenarios import batch, catalog, runner, world


def short_world(name="builtin:paper/moving-2", seconds=1.0):
    return dataclasses.replace(world.load_world(catalog.resolve(name)), time_limit=seconds)


def test_mpc_decides_like_the_fuzzy_controller_within_the_robot_limits():
    mpc = pytest.importorskip("fuzzy_diag.scenarios.mpc")
    pytest.importorskip("scipy")
    sim = runner.Simulation(short_world())
    controller = mpc.MPCController.for_simulation(sim)
    profile = sim.world.profile
    for k in range(5):
        command, decision = controller.decide(sim.perceive())
        assert -profile.max_braking_mps2 - 1e-9 <= command.acceleration <= profile.max_acceleration_mps2 + 1e-9
        assert abs(command.steering) <= profile.max_steering_rad + 1e-9
        assert decision.mode == mpc.MPC and math.isfinite(decision.theta_fault)
        sim.robot.step(command, sim.world.step)
        sim.t = (k + 1) * sim.world.step
    assert sim.robot.state.speed > 0.0  # it sets off toward the fault


def test_mpc_goal_is_off_the_faults_wall_inside_the_cell():
    mpc = pytest.importorskip("fuzzy_diag.scenarios.mpc")
    w = short_world()
    gx, gy = mpc.goal_point(w)
    assert w.fault[1] == w.height  # moving-2's fault is on the top wall
    assert (gx, gy) == pytest.approx((w.fault[0], w.fault[1] - mpc.GOAL_OFFSET_M))


def test_batched_runs_give_the_same_outcomes_in_one_or_two_processes():
    base = short_world(seconds=0.5)
    variants = batch.parameter_sweep(base, 3)
    fx = base.fault[0]
    assert [v.fault[0] for v in variants] == pytest.approx([min(max(fx + d, 0.2), base.width - 0.2) for d in (-0.5, 0, 0.5)])
    serial = batch.run_many(variants, workers=1)
    parallel = batch.run_many(variants, workers=2)
    assert serial == parallel
    assert all(o.steps == 10 for o in serial)


def test_a_scenario_file_can_ask_for_the_mpc_baseline():
    pytest.importorskip("scipy")
    w = dataclasses.replace(world.load_world(catalog.resolve("builtin:paper/moving-2"), ["controller.kind=mpc"]),
                            time_limit=0.5)
    result = runner.run(w)
    assert {s.decision.mode for s in result.samples} == {"mpc"}
    assert result.metrics["avoidance_triggered"] is False  # "mpc" is not a fuzzy avoidance mode
    assert [a.name for a in result.samples[0].decision.assessments] == [o.name for o in w.obstacles]
    default = world.load_world(catalog.resolve("builtin:paper/moving-2"))
    assert default.spec.controller.kind == "fuzzy"
