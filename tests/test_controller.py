"""Switching logic of the hierarchical controller (paper Secs. 2, 5) on hand-made scenes."""

import math
from pathlib import Path

import pytest

from fuzzy_diag.scenarios import sensing
from fuzzy_diag.scenarios.controller import AVOID_DYNAMIC, AVOID_STATIC, NAVIGATION, HierarchicalController
from fuzzy_diag.scenarios.geometry import Rectangle
from fuzzy_diag.scenarios.hierarchy import load_hierarchy
from fuzzy_diag.scenarios.world import Motion, Obstacle, cell_walls

HIERARCHY = Path(__file__).resolve().parents[1] / "rulebases" / "diagnostic_robot.yaml"
WALLS = cell_walls(5.0, 5.0)
EQUIPMENT = (WALLS["left"], WALLS["top"], WALLS["right"])
UP = math.pi / 2
ROBOT_AT = (2.5, 1.5)
FAULT_AHEAD = (2.5, 5.0)


@pytest.fixture(scope="module")
def controller():
    if not HIERARCHY.exists():
        pytest.skip("rulebases/diagnostic_robot.yaml not written yet")
    return HierarchicalController(load_hierarchy(HIERARCHY))


def scene(obstacles=(), *, speed=0.1, fault=FAULT_AHEAD, at=ROBOT_AT, heading=UP):
    """A perception: robot at ``at`` facing ``heading``; obstacles as (name, centre, velocity, radius)."""
    body = Rectangle(at[0], at[1], heading, 0.429, 0.19)
    views = []
    for name, centre, velocity, radius in obstacles:
        # the obstacle passes ``centre`` at t = 1 s moving at ``velocity``
        before = (centre[0] - velocity[0], centre[1] - velocity[1])
        after = (centre[0] + velocity[0], centre[1] + velocity[1])
        views.append(sensing.observe_obstacle(Obstacle(name, radius, Motion((0.0, 2.0), (before, after))), 1.0, body))
    raw = sensing.sound_intensities(at, heading, fault, 1.0)
    return sensing.Perception(
        t=1.0, centre=at, footprint=(0.429, 0.19), heading=heading, speed=speed, velocity=(speed * math.cos(heading), speed * math.sin(heading)),
        intensities=sensing.normalised(raw),
        equipment=sensing.nearest_equipment(at, heading, EQUIPMENT, 0.3),
        obstacles=tuple(views),
    )


def at_bearing(bearing_deg, centre_distance, heading=UP, at=ROBOT_AT):
    a = heading + math.radians(bearing_deg)
    return at[0] + centre_distance * math.cos(a), at[1] + centre_distance * math.sin(a)


def test_no_obstacle_means_navigation(controller):
    command, decision = controller.decide(scene())
    assert decision.mode == NAVIGATION and decision.priority is None and decision.necessity == 0.0
    assert abs(decision.theta_fault) < 1.0  # the fault is straight ahead
    assert command.acceleration > 0


@pytest.mark.parametrize("bearing", [120, 150, 180, -150, -120])
@pytest.mark.parametrize("distance", [0.35, 0.5, 0.8, 1.5])
@pytest.mark.parametrize("velocity", [(0.0, 0.0), (0.0, -0.2), (0.1, -0.3)], ids=["still", "receding", "receding-aslant"])
def test_an_obstacle_behind_and_receding_never_triggers_avoidance(controller, bearing, distance, velocity):
    obstacle = ("o", at_bearing(bearing, distance), velocity, 0.1)
    _, decision = controller.decide(scene([obstacle]))
    assert decision.mode == NAVIGATION, decision
    assert decision.necessity < 0.5


@pytest.mark.parametrize("bearing", [-5, 0, 5])
@pytest.mark.parametrize("clearance", [0.02, 0.05, 0.1])
def test_a_still_obstacle_dead_ahead_and_close_always_triggers_static_avoidance(controller, bearing, clearance):
    radius = 0.2
    centre_distance = 0.2145 + clearance + radius  # front of the footprint to the obstacle's surface
    _, decision = controller.decide(scene([("pillar", at_bearing(bearing, centre_distance), (0.0, 0.0), radius)]))
    assert decision.mode == AVOID_STATIC, decision
    assert decision.priority == "pillar"


@pytest.mark.parametrize("clearance", [0.05, 0.2, 0.4])
def test_an_obstacle_coming_head_on_triggers_dynamic_avoidance(controller, clearance):
    radius = 0.15
    centre = at_bearing(0, 0.2145 + clearance + radius)
    _, decision = controller.decide(scene([("walker", centre, (0.0, -0.1), radius)]))
    assert decision.mode == AVOID_DYNAMIC, decision


@pytest.mark.parametrize("centre", [(3.5, 2.5), (3.5, 2.9)], ids=["collision-course", "passes-at-3.5cm"])
def test_a_moving_obstacle_the_carry_on_prediction_meets_is_avoided_below_t_avoid(centre):
    """A walker 1.4-1.7 m off, front-right, crossing: the necessity is under T_avoid, but carrying
    straight on at v_max would pass it within course_margin_m (10 cm), so the robot avoids it
    now; with the margin 0 (off) it navigates on."""
    h = load_hierarchy(HIERARCHY)
    walker = [("walker", centre, (-0.1, 0.0), 0.15)]
    _, decision = HierarchicalController(h).decide(scene(walker))
    assert decision.necessity < h.switching.avoid_threshold
    assert decision.assessments[0].carry_on < h.switching.course_margin_m
    assert decision.mode == AVOID_DYNAMIC
    off = HierarchicalController(load_hierarchy(HIERARCHY, overrides=["hierarchy.switching.course_margin_m=0"]))
    assert off.decide(scene(walker))[1].mode == NAVIGATION


@pytest.mark.parametrize("speed, avoids", [(0.02, True), (0.1, False)])
def test_a_walker_catching_up_a_slow_robot_is_judged_at_the_robot_s_own_speed(controller, speed, avoids):
    """A walker 0.9 m behind at 0.08 m/s: at v_max (0.1 m/s) the robot would draw away from it,
    but a robot creeping at 0.02 m/s (near a wall, in a turn) is caught up; the carry-on
    prediction at its current velocity meets the walker and the robot avoids it."""
    walker = [("walker", at_bearing(180, 0.9), (0.0, 0.08), 0.15)]
    _, decision = HierarchicalController(controller.h).decide(scene(walker, speed=speed))
    assert decision.necessity < controller.h.switching.avoid_threshold
    assert (decision.mode == AVOID_DYNAMIC) is avoids
    assert (decision.assessments[0].carry_on < 0.0) is avoids          # a collision course at 0.02 m/s


@pytest.mark.parametrize("centre, gives_way", [
    ((3.3, 2.0), True),     # carrying on meets it (-14.5 cm), standing keeps 13.5 cm: let it by
    ((3.0, 1.9), False),    # standing would be passed at 3.5 cm: standing is no way to let it by
    ((3.7, 2.05), False),   # carry-on 9 cm, "standing 20 cm" only because 10 s end before it comes by
], ids=["let-it-by", "standing-too-close", "beyond-the-horizon"])
def test_give_way_marks_a_walker_that_standing_still_lets_by(controller, centre, gives_way):
    """ObstacleAssessment.give_way, static avoidance's give_way input: a walker crossing from the
    right at 0.1 m/s."""
    _, decision = HierarchicalController(controller.h).decide(scene([("walker", centre, (-0.1, 0.0), 0.15)]))
    assert decision.assessments[0].give_way is gives_way
    assert decision.assessments[0].carry_on < controller.h.switching.course_margin_m   # in each, carrying on fails


def test_a_moving_obstacle_that_carrying_on_clears_does_not_trigger_avoidance(controller):
    """Crossing 1 m ahead of the robot's path (its relative path misses the centre by 0.7 m)."""
    _, decision = HierarchicalController(controller.h).decide(scene([("walker", (3.5, 3.5), (-0.1, 0.0), 0.15)]))
    assert decision.assessments[0].carry_on > 0.10
    assert decision.mode == NAVIGATION


def test_a_stopped_obstacle_is_treated_as_static(controller):
    centre = at_bearing(0, 0.2145 + 0.05 + 0.15)
    _, decision = controller.decide(scene([("walker", centre, (0.0, -0.001), 0.15)]))
    assert decision.mode == AVOID_STATIC
    assert not decision.assessments[0].moving


def test_the_most_urgent_obstacle_gets_priority(controller):
    near_ahead = ("near", at_bearing(0, 0.2145 + 0.05 + 0.15), (0.0, 0.0), 0.15)
    far_behind = ("behind", at_bearing(180, 1.0), (0.0, -0.1), 0.15)
    _, decision = controller.decide(scene([far_behind, near_ahead]))
    assert decision.priority == "near"
    assert decision.urgencies["near"] > decision.urgencies["behind"]


def test_an_obstacle_off_the_fault_direction_blocks_less(controller):
    """The same obstacle, once on the way to the fault and once 90° from it (paper static-3)."""
    centre = at_bearing(60, 0.2145 + 0.15 + 0.15)
    obstacle = [("o", centre, (0.0, 0.0), 0.15)]
    fault_behind_it = at_bearing(60, 3.0)
    blocking = controller.decide(scene(obstacle, fault=(0.0, fault_behind_it[1])))[1]
    clear = controller.decide(scene(obstacle, fault=(5.0, 3.0)))[1]
    assert abs(blocking.assessments[0].block) < abs(clear.assessments[0].block)
    assert blocking.necessity > clear.necessity


def test_inputs_follow_the_contract(controller):
    centre = at_bearing(30, 0.8)
    _, decision = controller.decide(scene([("o", centre, (-0.1, 0.0), 0.1)]))
    a = decision.assessments[0]
    assert a.theta_obs == pytest.approx(30)
    assert a.theta_obs_v == pytest.approx(90)  # moving −x while the robot faces +y: toward its left
    # block of a MOVING obstacle (hierarchy moving_obstacles.block: collision_course): how far
    # its motion relative to the robot's intended motion points off the robot
    assert a.block == pytest.approx(((a.trend + 180.0) + 180.0) % 360.0 - 180.0, abs=1e-9)
    assert a.moving and a.safety_radius > controller.r_safe_static
    assert a.breached == pytest.approx(a.distance / a.safety_radius)


def test_the_paper_s_block_angle_for_moving_obstacles_is_one_setting_away():
    paper = HierarchicalController(load_hierarchy(HIERARCHY, overrides=["hierarchy.moving_obstacles.block=fault_direction"]))
    centre = at_bearing(30, 0.8)
    _, decision = paper.decide(scene([("o", centre, (-0.1, 0.0), 0.1)]))
    assert decision.assessments[0].block == pytest.approx(decision.theta_fault - 30, abs=1e-9)


def test_centre_distance_option_measures_centre_to_centre(controller):
    from fuzzy_diag.scenarios.hierarchy import Hierarchy

    h = controller.h
    safety = h.spec.safety_boundary.model_copy(update={"distance": "centre"})
    centred = HierarchicalController(Hierarchy(h.spec.model_copy(update={"safety_boundary": safety}), h.source, h.systems))
    centre = at_bearing(0, 0.8)
    perception = scene([("o", centre, (0.0, 0.0), 0.2)])
    by_centre = centred.decide(perception)[1].assessments[0]
    by_clearance = controller.decide(perception)[1].assessments[0]
    assert by_centre.distance == pytest.approx(0.8)
    assert by_clearance.distance == pytest.approx(0.8 - 0.2145 - 0.2)
    assert by_centre.breached > by_clearance.breached
