"""builtin:diagnostic_robot_tuned (issue 14): the shipped result of `fuzzy-diag tune
builtin:diagnostic_robot`, an alternative to the hand-tuned hierarchy.

Its tuned rule files are copies (rulebases/tuned/); these tests keep them honest: they may
differ from the hand-tuned files only in the constants the tune moved, each from the value
the hand-tuned file still has to the value its note states. Editing a hand-tuned file
without its tuned copy (or the other way round) fails here.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from fuzzy_diag.scenarios.hierarchy import load_hierarchy

RULEBASES = Path(__file__).resolve().parent.parent / "rulebases"
TUNED = re.compile(r"(?:(\w+) )?tuned from (\S+) to (\S+) \(tune diagnostic_robot\)")


@pytest.mark.parametrize("name", ["navigation", "static_avoidance"])
def test_a_tuned_rule_file_differs_from_the_hand_tuned_one_only_in_its_tuned_constants(name):
    hand = yaml.safe_load((RULEBASES / f"{name}.yaml").read_text())
    tuned = yaml.safe_load((RULEBASES / "tuned" / f"{name}.yaml").read_text())
    moved = 0
    for key, constant in tuned["constants"].items():
        found = TUNED.search(str(constant.get("note", "")))
        if not found:
            continue
        start, end = float(found.group(2)), float(found.group(3))
        assert hand["constants"][key]["value"] == pytest.approx(start), f"{name}.{key}: the hand-tuned value moved"
        assert constant["value"] == pytest.approx(end), f"{name}.{key}: value and note disagree"
        assert start != end
        tuned["constants"][key] = hand["constants"][key]   # what is left must be the hand-tuned file
        moved += 1
    assert moved >= 1
    assert tuned == hand


def _leaves(data, path=()):
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _leaves(value, path + (key,))
    else:
        yield path, data


def test_the_tuned_hierarchy_differs_only_in_its_tuned_values_and_its_two_tuned_files():
    hand_text = (RULEBASES / "diagnostic_robot.yaml").read_text()
    tuned_text = (RULEBASES / "diagnostic_robot_tuned.yaml").read_text()
    stated = {m.group(1): (float(m.group(2)), float(m.group(3))) for m in TUNED.finditer(tuned_text)}
    assert set(stated) == {"avoid_threshold", "release_threshold", "sensor_error_m", "dodge_clearance_m"}
    hand, tuned = dict(_leaves(yaml.safe_load(hand_text))), dict(_leaves(yaml.safe_load(tuned_text)))
    assert set(hand) == set(tuned)
    differing = {path for path in hand if hand[path] != tuned[path]}
    expected = {("name",), ("description",), ("rulebases", "navigation"), ("rulebases", "static_avoidance")}
    assert {p for p in differing if p[-1] not in stated} == expected
    for path in differing - expected:
        assert (hand[path], tuned[path]) == pytest.approx(stated[path[-1]])
    assert tuned[("rulebases", "navigation")] == "tuned/navigation.yaml"
    assert tuned[("rulebases", "static_avoidance")] == "tuned/static_avoidance.yaml"


def test_the_tuned_hierarchy_loads_and_shares_the_untuned_rule_files():
    hand, tuned = load_hierarchy("builtin:diagnostic_robot"), load_hierarchy("builtin:diagnostic_robot_tuned")
    assert set(hand.files) == set(tuned.files)
    for role in set(hand.files) - {"hierarchy"}:
        same = Path(hand.files[role].path).resolve() == Path(tuned.files[role].path).resolve()
        assert same == (role not in ("navigation", "static_avoidance")), role
    assert tuned.switching.avoid_threshold != hand.switching.avoid_threshold
    assert tuned.systems["navigation"].constants["L5"] != hand.systems["navigation"].constants["L5"]
