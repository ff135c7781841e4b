"""Pictures of rule files: membership functions (like MATLAB's plotmf) and control
surfaces (like gensurf). Pure drawing: every number comes from the fuzzyspec API."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Mapping

import matplotlib

matplotlib.use("Agg")  # no display needed; the CLI only writes files

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fuzzyspec import FuzzySystem  # noqa: E402
from fuzzyspec.output_files import save_figure  # noqa: E402

IMAGE_SUFFIXES = (".png", ".svg", ".pdf", ".jpg", ".jpeg")
_SAMPLES = 721


def _axis_label(name: str, unit: str | None) -> str:
    return f"{name} [{unit}]" if unit else name


def membership_figure(fis: FuzzySystem) -> plt.Figure:
    """One panel per input (and per Mamdani output), every term drawn over its range."""
    panels = [(n, fis.input_spec(n)) for n in fis.input_names]
    panels += [(n, s) for n, s in fis.spec.outputs.items() if s.terms]
    columns = 2 if len(panels) > 1 else 1
    rows = math.ceil(len(panels) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(6.4 * columns, 2.6 * rows), squeeze=False)
    for ax, (name, spec) in zip(axes.flat, panels):
        lo, hi = spec.range.min, spec.range.max
        last_change = _last_change(fis, name, lo, hi)
        shown_hi = hi if last_change is None or lo + 1.25 * (last_change - lo) > lo + 0.6 * (hi - lo) else lo + 1.25 * (last_change - lo)
        x = np.linspace(lo, shown_hi, _SAMPLES)
        curves = fis.memberships(name, x)
        for label, mu in curves.items():
            (line,) = ax.plot(x, mu, linewidth=1.6)
            ax.annotate(label, (_label_position(x, mu), min(float(mu.max()), 1.0)), textcoords="offset points",
                        xytext=(0, 3), ha="center", fontsize=8, color=line.get_color())
        kind = "output" if name in fis.output_names else "input"
        flat = f", flat beyond {last_change:.3g}" if shown_hi < hi else ""
        ax.set_title(f"{kind} {name}" + (" (circular)" if getattr(spec, "circular", None) else "") + flat, fontsize=10)
        ax.set_xlabel(_axis_label(name, spec.unit))
        ax.set_ylabel("μ")
        ax.set_xlim(lo, shown_hi)
        ax.set_ylim(-0.02, 1.12)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    fig.suptitle(f"{fis.name}: membership functions", fontsize=11)
    fig.tight_layout()
    return fig


def _label_position(x: np.ndarray, mu: np.ndarray) -> float:
    """Middle of the widest stretch where the term is at its maximum."""
    at_max = np.flatnonzero(mu >= mu.max() - 1e-9)
    runs = np.split(at_max, np.flatnonzero(np.diff(at_max) > 1) + 1)
    widest = max(runs, key=len)
    return float(x[widest].mean())


def _last_change(fis: FuzzySystem, name: str, lo: float, hi: float) -> float | None:
    """Where the last term stops changing (None if none changes): a 0–5 m input whose
    terms all sit below 0.4 m is drawn up to a little beyond that, not as slivers."""
    x = np.linspace(lo, hi, 20001)
    changing = np.zeros(x.size - 1, dtype=bool)
    for mu in fis.memberships(name, x).values():
        changing |= np.abs(np.diff(mu)) > 1e-12
    return float(x[np.flatnonzero(changing)[-1] + 1]) if changing.any() else None


def surface_grid(
    fis: FuzzySystem, x: str, y: str, output: str, fixed: Mapping[str, float], n: int = 61, *,
    off_seam: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The output over an n × n grid of ``x`` × ``y`` with every other variable fixed.

    ``off_seam``: a circular axis is sampled at the centres of n equal cells, so that no
    sample falls on its seam (±180, where a value owned by one side jumps to the other).
    """
    xs, ys = _span(fis, x, n, off_seam), _span(fis, y, n, off_seam)
    gx, gy = np.meshgrid(xs, ys)
    values = {**fixed, x: gx, y: gy}
    return gx, gy, np.asarray(fis.evaluate(values)[output])


def _span(fis: FuzzySystem, name: str, n: int, off_seam: bool = False) -> np.ndarray:
    spec = fis.spec.inputs.get(name)
    if spec is None:
        raise ValueError(f"'{name}' is a signal with no range: give it a fixed value instead of an axis")
    lo, hi = spec.range.min, spec.range.max
    if off_seam and spec.circular is not None:
        return lo + (np.arange(n) + 0.5) * (hi - lo) / n
    return np.linspace(lo, hi, n)


def surface_figure(
    fis: FuzzySystem, x: str, y: str, output: str, fixed: Mapping[str, float], title: str | None = None
) -> plt.Figure:
    """The surface in 3-D (like gensurf) beside a filled contour map that is easier to read.

    The 3-D view spans exactly the input ranges and samples circular axes off their seam:
    the jump at ±180 would otherwise be drawn as a wall, which matplotlib's painter
    renders as a sawtooth. The contour map keeps the seam (a thin band shows who owns it).
    """
    gx, gy, z = surface_grid(fis, x, y, output, fixed)
    fig = plt.figure(figsize=(12.5, 5.2))
    ax3d = fig.add_subplot(1, 2, 1, projection="3d")
    ax3d.plot_surface(*surface_grid(fis, x, y, output, fixed, off_seam=True), cmap="viridis", linewidth=0,
                      antialiased=True, vmin=float(z.min()), vmax=float(z.max()))
    for name, set_limits in ((x, ax3d.set_xlim), (y, ax3d.set_ylim)):
        set_limits(fis.input_spec(name).range.min, fis.input_spec(name).range.max)
    ax3d.set_xlabel(_axis_label(x, fis.input_spec(x).unit))
    ax3d.set_ylabel(_axis_label(y, fis.input_spec(y).unit))
    ax3d.set_zlabel(_axis_label(output, fis.output_spec(output).unit))
    ax3d.view_init(elev=28, azim=-130)
    ax2d = fig.add_subplot(1, 2, 2)
    filled = ax2d.contourf(gx, gy, z, levels=21, cmap="viridis")
    ax2d.contour(gx, gy, z, levels=11, colors="k", linewidths=0.4, alpha=0.6)
    fig.colorbar(filled, ax=ax2d, label=_axis_label(output, fis.output_spec(output).unit))
    ax2d.set_xlabel(_axis_label(x, fis.input_spec(x).unit))
    ax2d.set_ylabel(_axis_label(y, fis.input_spec(y).unit))
    held = ", ".join(f"{k}={v:g}" for k, v in fixed.items())
    fig.suptitle((title or f"{fis.name}: {output}") + (f"\n({held})" if held else ""), fontsize=10)
    fig.tight_layout()
    return fig


def save(fig: plt.Figure, path: Path, *, force: bool = False) -> Path:
    """Under the output-file rule (fuzzyspec/output_files.py); the folder must exist."""
    try:
        return save_figure(fig, path, force=force, dpi=120)
    finally:
        plt.close(fig)
