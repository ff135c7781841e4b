"""The worlds a tune trains and validates on: generated families and seeds, and scenario files."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from fuzzyspec.errors import Problem, SpecError
from fuzzyspec.source import Document

from .. import catalog
from ..generate import GenerationError, generate_world
from ..world import World, load_world
from .backend import with_controller
from .tune_file import SuiteSpec


@dataclass(frozen=True)
class SuiteWorld:
    world: World
    group: str          # the family of a generated world; "scenarios" for a file


def load_suite(spec: SuiteSpec, key: str, doc: Document, base: Path, hierarchy: Path) -> list[SuiteWorld]:
    """Every world of one suite (``key``: train or validation), run by ``hierarchy``.

    Generated worlds are drawn exactly as ``fuzzy-diag worlds generate`` draws them (world
    i of a family and seed is the same file); a scenario file is relative to the tune file
    or ``builtin:NAME``. Problems are reported against the tune file's line.
    """
    worlds: list[SuiteWorld] = []
    problems: list[Problem] = []
    for g, generated in enumerate(spec.generated):
        for index in range(generated.first, generated.first + generated.n):
            try:
                made = generate_world(generated.family, generated.seed, index)
            except GenerationError as exc:
                problems.append(doc.problem((key, "generated", g), str(exc)))
                continue
            worlds.append(SuiteWorld(with_controller(made.world, hierarchy), generated.family))
    for s, reference in enumerate(spec.scenarios):
        try:
            path = catalog.resolve(reference)
        except LookupError as exc:
            problems.append(doc.problem((key, "scenarios", s), str(exc)))
            continue
        path = path if path.is_absolute() or reference.startswith(catalog.BUILTIN_PREFIX) else base / path
        if not path.is_file():
            problems.append(doc.problem((key, "scenarios", s), f"no such scenario file: {path}"))
            continue
        try:
            world = load_world(path)
        except SpecError as exc:
            problems.extend(exc.problems)
            continue
        if world.spec is not None and world.spec.controller.kind != "fuzzy":
            problems.append(doc.problem((key, "scenarios", s), f"{path} runs controller.kind "
                                                               f"{world.spec.controller.kind}; a tune runs the fuzzy hierarchy"))
            continue
        worlds.append(SuiteWorld(with_controller(world, hierarchy), "scenarios"))
    if problems:
        raise SpecError(problems)
    return worlds


def overlap(train: list[SuiteWorld], validation: list[SuiteWorld]) -> list[str]:
    """Worlds in both suites (a held-out suite that repeats training worlds proves nothing)."""
    seen = {(w.world.name, w.world.source_sha256) for w in train}
    return [w.world.name for w in validation if (w.world.name, w.world.source_sha256) in seen]
