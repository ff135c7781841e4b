"""The control surfaces the built-in rule files list, and what they must show (paper, Sec. 3–5)."""

import numpy as np
from typer.testing import CliRunner

import fuzzyspec
from fuzzy_diag import rulebases
from fuzzy_diag.cli.main import app
from fuzzy_diag.cli.plots import surface_grid


def test_plot_surfaces_draws_every_listed_surface_of_every_builtin(tmp_path):
    expected = 0
    for path in rulebases.rule_files():
        doc = fuzzyspec.read_document(path)
        if "rulebases" in doc.data:
            continue  # the hierarchy file
        surfaces = fuzzyspec.compile_document(doc).spec.surfaces
        assert surfaces, f"{path.name} lists no surfaces"
        expected += len(surfaces)
    result = CliRunner().invoke(app, ["plot", "surfaces", "-o", str(tmp_path)])
    assert result.exit_code == 0, result.output
    names = [p.name for p in tmp_path.glob("*.png")]
    assert len(names) == expected
    assert max(len(n) for n in names) <= 48, sorted(names, key=len)[-1]  # short file names (issue 12)


def test_navigation_steering_grows_with_the_fault_angle_and_is_damped_when_delta_theta_is_large():
    fis = fuzzyspec.load(rulebases.resolve("builtin:navigation"))
    gx, gy, z = surface_grid(fis, "theta_fault", "delta_theta", "steering",
                             {"d_boundary": 1.0, "theta_boundary": 180.0, "steering_prev": 0.0, "give_way": 0.0}, n=73)
    theta, delta = gx[0], gy[:, 0]
    front = (theta >= -90) & (theta <= 90)
    small, large = int(np.argmin(abs(delta - 10))), int(np.argmin(abs(delta - 150)))
    for row in (small, large):
        assert np.all(np.diff(z[row, front]) >= -1e-9)  # more fault angle, more steering (+ = left)
    at_60 = int(np.argmin(abs(theta - 60)))
    assert 0 < z[large, at_60] < z[small, at_60]  # suppressed when the fault is not on the nearest equipment


def test_necessity_crosses_the_threshold_only_for_a_blocking_approaching_breach():
    fis = fuzzyspec.load(rulebases.resolve("builtin:necessity"))
    approach = {"trend": 180.0}
    assert fis.evaluate({"breached": 0.1, "block": 0.0, **approach})["necessity"] > 0.5
    assert fis.evaluate({"breached": 0.1, "block": 150.0, "trend": 0.0})["necessity"] < 0.5
    assert fis.evaluate({"breached": 1.45, "block": 0.0, **approach})["necessity"] < 0.5  # Safe


def _surface_vertices(fig):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    ax3d = fig.axes[0]
    (surface,) = [c for c in ax3d.collections if isinstance(c, Poly3DCollection)]
    # matplotlib keeps the 3-D vertices privately: `_faces` (3.9 on), `_vec` (before)
    faces = getattr(surface, "_faces", None)
    vertices = np.asarray(faces).reshape(-1, 3) if faces is not None else np.asarray(surface._vec)[:3].T
    return ax3d, vertices  # (x, y, z) of every vertex


def test_3d_surfaces_stay_within_the_input_ranges_and_draw_no_wall_at_the_seam():
    import matplotlib.pyplot as plt

    from fuzzy_diag.cli.plots import surface_figure

    for path in rulebases.rule_files():
        doc = fuzzyspec.read_document(path)
        if "rulebases" in doc.data:
            continue
        fis = fuzzyspec.compile_document(doc)
        for s in fis.spec.surfaces:
            fig = surface_figure(fis, s.x, s.y, s.output, s.fixed)
            ax3d, vertices = _surface_vertices(fig)
            for axis, name, limits in ((0, s.x, ax3d.get_xlim()), (1, s.y, ax3d.get_ylim())):
                spec = fis.input_spec(name)
                assert limits == (spec.range.min, spec.range.max), (path.name, s.name, name)  # not ±200 for ±180
                drawn = vertices[:, axis]
                assert spec.range.min <= drawn.min() and drawn.max() <= spec.range.max
                if spec.circular is not None:  # no sample on the seam, where one side's value meets the other's
                    assert spec.range.min < drawn.min() and drawn.max() < spec.range.max, (path.name, s.name, name)
            plt.close(fig)
