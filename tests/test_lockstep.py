"""The lockstep runner gives, world for world, what the one-robot runner gives: the same
outcome, steps and metrics, final positions within 1e-9 m (in fact the same bits), and
the same trajectory.csv; on every Section 6 scenario, on 200 worlds of the world
generator and on Section 6 worlds perturbed at random (starts, faults, obstacles,
microphone noise)."""

import filecmp
import math

import numpy as np
import pytest

from fuzzy_diag.scenarios import batch, hierarchy, lockstep, runner, world
from fuzzy_diag.scenarios.reproduce import paper_scenarios

PAPER = paper_scenarios()


@pytest.fixture(scope="module")
def controller():
    return hierarchy.load_hierarchy(world.load_world(PAPER[0]).hierarchy_path)


def assert_same_run(one, many):
    assert many.outcome == one.outcome, one.world.name
    assert many.steps == one.steps, one.world.name
    a, b = one.metrics["final_pose"], many.metrics["final_pose"]
    assert math.hypot(a["x"] - b["x"], a["y"] - b["y"]) <= 1e-9, one.world.name
    assert many.metrics == one.metrics, one.world.name


@pytest.fixture(scope="module")
def paper_runs(controller):
    worlds = [world.load_world(p) for p in PAPER]
    return [runner.run(w, hierarchy=controller) for w in worlds], lockstep.run_lockstep(worlds, controller)


def test_every_section_6_scenario_runs_the_same_in_lockstep(paper_runs):
    for one, many in zip(*paper_runs):
        assert_same_run(one, many)
    assert "arrived" in {r.outcome for r in paper_runs[0]}


def test_every_section_6_scenario_arrives(paper_runs):
    # the controller's claim (what reproduce reports), not the lockstep runner's: kept
    # apart so that a controller change that costs a scenario does not read as a port bug
    missed = {r.world.name: r.outcome for r in paper_runs[0] if r.outcome != "arrived"}
    assert not missed


def test_lockstep_samples_and_trajectory_files_are_the_one_robot_runners(paper_runs, tmp_path):
    for one, many in list(zip(*paper_runs))[8:12]:  # static-3 … moving-3: every mode is visited
        assert list(many.samples) == one.samples
        assert many.obstacle_paths == one.obstacle_paths
        runner.write_trajectory(one, tmp_path / "one.csv")
        runner.write_trajectory(many, tmp_path / "many.csv")
        assert filecmp.cmp(tmp_path / "one.csv", tmp_path / "many.csv", shallow=False)
    modes = {s.decision.mode for one, _ in zip(*paper_runs) for s in one.samples}
    assert modes == {"navigation", "avoid_static", "avoid_dynamic"}


def generated_worlds(n, seed):
    """Section 6 scenarios with the start, heading, fault (along its wall), obstacles'
    positions and speeds, the cell's width, the microphone noise and the seed drawn at
    random; shortened to 12 s. Worlds the file checks refuse are drawn again."""
    from fuzzyspec import SpecError

    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        path = PAPER[rng.integers(len(PAPER))]
        base = world.load_world(path)
        sets = [f"sim.time_limit_s=12", f"seed={int(rng.integers(1_000_000))}",
                f"robot.start.x={base.start[0] + rng.uniform(-0.5, 0.5):.4f}",
                f"robot.start.y={max(0.0, base.start[1] + rng.uniform(0.0, 0.6)):.4f}",
                f"robot.start.heading_deg={math.degrees(base.start[2]) + rng.uniform(-40, 40):.3f}",
                f"sensing.microphone_noise_rel={rng.choice([0.0, 0.0, 0.05, 0.2])}"]
        fx, fy = base.fault
        if fy == base.height:
            sets.append(f"fault.position.x={min(max(fx + rng.uniform(-0.8, 0.8), 0.1), base.width - 0.1):.4f}")
        for name, spec in (base.spec.obstacles or {}).items():
            if spec.position is not None:
                sets += [f"obstacles.{name}.position.x={spec.position.x + rng.uniform(-0.3, 0.3):.4f}",
                         f"obstacles.{name}.position.y={spec.position.y + rng.uniform(-0.3, 0.3):.4f}"]
            if spec.motion is not None and spec.motion.velocity_mps is not None:
                scale = rng.uniform(0.5, 2.5)
                sets += [f"obstacles.{name}.motion.velocity_mps.x={spec.motion.velocity_mps.x * scale:.4f}",
                         f"obstacles.{name}.motion.velocity_mps.y={spec.motion.velocity_mps.y * scale:.4f}"]
        try:
            w = world.load_world(path, sets)
        except SpecError:
            continue
        out.append(w)
    return out


def random_worlds(n: int, seed: int, seconds: float = 20.0):
    """``n`` worlds of the world generator (scenarios/generate.py), the four families in
    turn, cut to ``seconds`` of simulated time so that running them one at a time stays short."""
    import dataclasses

    from fuzzy_diag.scenarios import generate

    worlds = []
    for k in range(n):
        g = generate.generate_world(generate.FAMILIES[k % len(generate.FAMILIES)], seed, k // len(generate.FAMILIES))
        w = world.world_from_text(g.text, f"{g.name}.yaml")
        worlds.append(dataclasses.replace(w, time_limit=min(w.time_limit, seconds)))
    return worlds


def test_two_hundred_generated_worlds_run_the_same_in_lockstep():
    worlds = random_worlds(200, seed=13)
    one = [runner.run(w, hierarchy=batch.hierarchy_of(w)) for w in worlds]
    many = batch.run_batch(worlds, keep_samples=False)
    for a, b in zip(one, many):
        assert_same_run(a, b)
    assert all(isinstance(r, lockstep.LockstepResult) for r in many)
    outcomes = {r.outcome for r in one}
    assert {"arrived", "collision"} <= outcomes and outcomes & {"timeout", "stalled", "waiting"}


@pytest.mark.parametrize("overrides", [
    ("hierarchy.moving_obstacles.relative_to=current_motion", "hierarchy.moving_obstacles.block=fault_direction",
     "hierarchy.equipment.bearing_blend_m=0"),   # the paper's definitions
    ("hierarchy.switching.min_dwell_s=0", "hierarchy.switching.release_threshold=0.5",
     "hierarchy.moving_obstacles.dodge_tie_m=0.4", "hierarchy.safety_boundary.distance=centre"),
])
def test_the_hierarchys_other_choices_run_the_same_in_lockstep(overrides):
    worlds = [w for w in random_worlds(48, seed=21) if w.obstacles][:24]
    controller = batch.hierarchy_of(worlds[0], overrides)
    one = [runner.run(w, hierarchy=controller) for w in worlds]
    many = lockstep.run_lockstep(worlds, controller, keep_samples=False)
    for a, b in zip(one, many):
        assert_same_run(a, b)
    modes = {m for r in one for m in r.modes()}
    assert modes == {"navigation", "avoid_static", "avoid_dynamic"}


def test_perturbed_section_6_worlds_with_microphone_noise_run_the_same_in_lockstep(controller):
    worlds = generated_worlds(60, seed=13)
    one = [runner.run(w, hierarchy=controller) for w in worlds]
    many = batch.run_batch(worlds, controller, keep_samples=False)
    for a, b in zip(one, many):
        assert_same_run(a, b)
    assert any(w.microphone_noise_rel > 0 for w in worlds)


def test_a_world_runs_the_same_alone_and_in_any_batch(controller):
    worlds = generated_worlds(12, seed=5)
    together = lockstep.run_lockstep(worlds, controller, keep_samples=False)
    in_parts = lockstep.run_lockstep(worlds[7:], controller, keep_samples=False) + \
        lockstep.run_lockstep(worlds[:7][::-1], controller, keep_samples=False)[::-1]
    alone = [lockstep.run_lockstep([w], controller, keep_samples=False)[0] for w in worlds[:3]]
    for a, b in zip(together, in_parts[5:] + in_parts[:5]):
        assert a.metrics == b.metrics
    for a, b in zip(together, alone):
        assert a.metrics == b.metrics


def test_a_rule_file_that_holds_its_output_runs_one_world_at_a_time():
    # 'hold' keeps the last output per compiled system, state the batch path does not keep
    # per robot: such worlds run through the one-robot runner, whatever the batch size
    worlds = generated_worlds(8, seed=3)
    holding = batch.hierarchy_of(worlds[0], ("rules.urgency.on_no_rule_fired.action=hold",))
    assert not batch.lockstep_ready(worlds[0], holding)
    together = batch.run_batch(worlds, holding, keep_samples=False)
    for w, r in zip(worlds, together):
        assert r.metrics == runner.run(w, hierarchy=holding).metrics
        assert not isinstance(r, lockstep.LockstepResult)
