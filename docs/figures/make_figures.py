"""Regenerate the README's figures: two Section 6 panels and the boundary sweep.

    python docs/figures/make_figures.py [REPRODUCE_OUT]

Runs moving-1 and multi-2 again (a few seconds) and draws their trajectory panels at
100 dpi into docs/figures/; copies REPRODUCE_OUT/sweep/sweep.png (written by
`fuzzy-diag reproduce`, already 100 dpi) when a folder is given.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from fuzzy_diag.scenarios import plots, reproduce  # noqa: E402
from fuzzy_diag.scenarios.runner import run  # noqa: E402
from fuzzy_diag.scenarios.world import load_world  # noqa: E402

HERE = Path(__file__).resolve().parent
PANELS = {"moving-1": plots.draw_trajectory, "multi-2": plots.draw_trajectory}


def draw(name: str, panel) -> Path:
    result = run(load_world(reproduce.paper_directory() / f"{name}.yaml"))
    fig, ax = plt.subplots(figsize=(7.0, 5.0), layout="constrained")
    panel(ax, result)
    target = HERE / f"{name}_{panel.__name__.removeprefix('draw_')}.png"
    fig.savefig(target, dpi=100)
    plt.close(fig)
    return target


def main(argv: list[str]) -> None:
    for name, panel in PANELS.items():
        print(f"wrote {draw(name, panel)}")
    if argv:
        source = Path(argv[0]) / "sweep" / "sweep.png"
        shutil.copyfile(source, HERE / "boundary_sweep.png")
        print(f"copied {source} to {HERE / 'boundary_sweep.png'}")


if __name__ == "__main__":
    main(sys.argv[1:])
