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
        runner.write_trajectory(one, tmp_path / "one.csv", force=True)
        runner.write_trajectory(many, tmp_path / "many.csv", force=True)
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


def a_world_that_ends_in_contact():
    """A generated world with its obstacle sent straight at the robot at 0.3 m/s from 0.9 m
    ahead (no controller can avoid it): the contact path must be compared too, and the
    issue-10 controller no longer collides in the first 20 s of any of the 200 worlds."""
    import dataclasses
    import math

    import yaml

    from fuzzy_diag.scenarios import generate

    g = generate.generate_world("moving", 13, 0)
    data = yaml.safe_load(g.text)
    start = data["robot"]["start"]
    heading = math.radians(start["heading_deg"])
    (name, obstacle), = data["obstacles"].items()
    obstacle["position"] = {"x": start["x"] + 0.9 * math.cos(heading), "y": start["y"] + 0.9 * math.sin(heading)}
    obstacle["motion"] = {"velocity_mps": {"x": -0.3 * math.cos(heading), "y": -0.3 * math.sin(heading)},
                          "start_s": 0.0, "stop_s": 3.0}
    w = world.world_from_text(yaml.safe_dump(data), "contact.yaml")
    return dataclasses.replace(w, time_limit=min(w.time_limit, 20.0))


def test_two_hundred_generated_worlds_run_the_same_in_lockstep():
    worlds = random_worlds(200, seed=13) + [a_world_that_ends_in_contact()]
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


class RandomPerceptions:
    """Open-loop senses for N robots, a random walk over steps: walls (a corner, a third
    wall for some), 0–3 obstacles each (still, creeping below the moving threshold,
    moving, changing now and then, or keeping pace with the robot), robots leaving as the
    lockstep runner drops them.
    Each step gives the one-robot Perceptions and the same numbers as a Sensed."""

    NAMES = ("pillar", "cart", "box")  # slot order is not name order: the priority ties

    def __init__(self, n: int, seed: int):
        rng = self.rng = np.random.default_rng(seed)
        self.n = n
        self.rows = np.arange(n)
        self.centre = rng.uniform(0.5, 3.0, (n, 2))
        self.heading = rng.uniform(-math.pi, math.pi, n)
        self.speed = rng.uniform(0.0, 0.1, n)
        self.raw = rng.uniform(0.1, 1.0, (n, 16))
        self.walls = rng.uniform(0.0, 1.2, (n, 3))
        self.wall_bearing = rng.uniform(-math.pi, math.pi, (n, 3))
        self.walls_present = np.ones((n, 3), dtype=bool)
        self.walls_present[::3, 2] = False
        self.present = np.arange(3)[None, :] < (np.arange(n) % 4)[:, None]
        self.offset = rng.uniform(-1.0, 1.0, (n, 3, 2))
        self.velocity = np.zeros((n, 3, 2))
        self.radius = rng.uniform(0.1, 0.25, (n, 3))
        for k in range(n):
            for m in range(3):
                self._new_velocity(k, m)

    def _new_velocity(self, k: int, m: int) -> None:
        speed = self.rng.choice([0.0, 0.005, self.rng.uniform(0.03, 0.2)])
        angle = self.rng.uniform(-math.pi, math.pi)
        self.velocity[k, m] = speed * math.cos(angle), speed * math.sin(angle)

    def advance(self, dt: float) -> None:
        rng, n = self.rng, self.n
        self.heading = (self.heading + rng.normal(0.0, 0.05, n) + math.pi) % (2 * math.pi) - math.pi
        self.speed = np.clip(self.speed + rng.normal(0.0, 0.01, n), 0.0, 0.1)
        self.centre += dt * self.speed[:, None] * np.stack([np.cos(self.heading), np.sin(self.heading)], axis=1)
        self.raw *= np.exp(rng.normal(0.0, 0.1, self.raw.shape))
        self.walls = np.abs(self.walls + rng.normal(0.0, 0.02, self.walls.shape))
        self.wall_bearing = (self.wall_bearing + rng.normal(0.0, 0.05, self.wall_bearing.shape) + math.pi) % (2 * math.pi) - math.pi
        self.offset += dt * self.velocity + rng.normal(0.0, 0.01, self.offset.shape)
        for k, m in zip(*np.nonzero(rng.random((n, 3)) < 0.01)):
            self._new_velocity(k, m)
        # every fifth robot's first obstacle keeps pace with it (at v_max along its heading): no relative path
        pace = np.arange(n) % 5 == 0
        self.velocity[pace, 0] = 0.1 * np.stack([np.cos(self.heading[pace]), np.sin(self.heading[pace])], axis=1)

    def drop(self, keep: np.ndarray) -> None:
        self.rows = self.rows[keep]

    def now(self, t: float):
        from fuzzy_diag.scenarios import array_controller, sensing

        r = self.rows
        heading = self.heading[r]
        vx, vy = self.speed[r] * np.cos(heading), self.speed[r] * np.sin(heading)
        intensities = self.raw[r] / self.raw[r].max(axis=1, keepdims=True)
        walls = np.where(self.walls_present[r], self.walls[r], np.inf)
        boundary = np.maximum(0.0, walls.min(axis=1) - 0.3)
        ox, oy = self.centre[r, None, 0] + self.offset[r, :, 0], self.centre[r, None, 1] + self.offset[r, :, 1]
        dx, dy = ox - self.centre[r, None, 0], oy - self.centre[r, None, 1]
        centre_distance = np.sqrt(dx * dx + dy * dy)
        clearance = centre_distance - 0.2 - self.radius[r]
        bearing = (np.arctan2(dy, dx) - heading[:, None] + np.pi) % (2.0 * np.pi) - np.pi
        rank = np.array([sorted(self.NAMES).index(name) for name in self.NAMES])
        sensed = array_controller.Sensed(
            t, r, self.centre[r, 0], self.centre[r, 1], np.full(len(r), 0.429), np.full(len(r), 0.19), heading, vx, vy,
            intensities, boundary, walls, self.wall_bearing[r], self.present[r], np.tile(rank, (len(r), 1)), ox, oy,
            self.velocity[r, :, 0], self.velocity[r, :, 1], self.radius[r], centre_distance, clearance, bearing)
        perceptions = []
        for j, k in enumerate(r.tolist()):
            views = sorted((sensing.WallView(f"w{w}", float(walls[j, w]), float(self.wall_bearing[k, w]))
                            for w in range(3) if self.walls_present[k, w]), key=lambda v: v.distance)
            equipment = sensing.EquipmentView(views[0].wall, views[0].distance, float(boundary[j]), views[0].bearing,
                                              tuple(views))
            obstacles = tuple(sensing.ObstacleView(
                self.NAMES[m], float(self.radius[k, m]), (float(ox[j, m]), float(oy[j, m])),
                (float(self.velocity[k, m, 0]), float(self.velocity[k, m, 1])), float(centre_distance[j, m]),
                float(clearance[j, m]), float(bearing[j, m])) for m in range(3) if self.present[k, m])
            perceptions.append(sensing.Perception(
                t, (float(self.centre[k, 0]), float(self.centre[k, 1])), (0.429, 0.19), float(heading[j]),
                float(self.speed[k]), (float(vx[j]), float(vy[j])),
                dict(zip(sensing.MICROPHONES, intensities[j].tolist())), equipment, obstacles))
        return perceptions, sensed


@pytest.mark.parametrize("overrides", [(), ("hierarchy.moving_obstacles.dodge_tie_m=0.5",)])
def test_the_array_controller_decides_as_the_one_robot_controller_step_by_step(overrides):
    # Open loop, so that every robot meets many switches, dwells, ties and committed sides;
    # the same bits: decisions (every assessment, the dodge too) and commands.
    from fuzzy_diag.scenarios import array_controller, controller as one_robot

    h = batch.hierarchy_of(world.load_world(PAPER[0]), overrides)
    senses = RandomPerceptions(40, seed=4)
    many = array_controller.ArrayController(h, 40, 3)
    ones = [one_robot.HierarchicalController(h) for _ in range(40)]
    modes, dodges = set(), 0
    for k in range(240):
        t = 0.0 if k == 0 else k * 0.05
        if k in (80, 160):
            senses.drop(np.arange(len(senses.rows)) % 3 != 1)
        perceptions, sensed = senses.now(t)
        acceleration, steering, decisions = many.decide(sensed)
        for j, (n, p) in enumerate(zip(senses.rows.tolist(), perceptions)):
            command, decision = ones[n].decide(p)
            names = senses.NAMES[:int(senses.present[n].sum())]
            assert decisions.decision(j, names) == decision, (k, n)
            assert (acceleration[j], steering[j]) == (command.acceleration, command.steering), (k, n)
            modes.add(decision.mode)
            dodges += any(a.dodge != 0.0 for a in decision.assessments)
        senses.advance(0.05)
    assert modes == {"navigation", "avoid_static", "avoid_dynamic"} and dodges > 100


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
