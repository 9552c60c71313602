"""The calibration heat map: mean δE over token count × token value, its δE = 0 contour and
the three study environments."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
from matplotlib import colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .gecco2017 import ENVIRONMENT_TOKENS  # noqa: E402
from .figures import save_figure  # noqa: E402

# cells are labelled with their value while the grid stays readable
MAX_LABELLED_CELLS = 120


# the grid as arrays: counts (columns), values (rows), δE (NaN where unmeasured)
def grid_arrays(points: list[dict]):
    counts = sorted({p["token_count"] for p in points})
    values = sorted({p["token_value"] for p in points})
    delta_e = np.full((len(values), len(counts)), np.nan)
    for point in points:
        if point["mean_delta_e"] is not None:
            delta_e[values.index(point["token_value"]), counts.index(point["token_count"])] = \
                point["mean_delta_e"]
    return np.array(counts, dtype=float), np.array(values, dtype=float), delta_e


# whether a δE = 0 line can be drawn, and why not
def contour_problem(counts, values, delta_e) -> str | None:
    if len(counts) < 2 or len(values) < 2:
        return "the grid needs at least 2 counts and 2 values for a δE = 0 contour"
    finite = delta_e[np.isfinite(delta_e)]
    if finite.size == 0:
        return "no grid point measured"
    if finite.min() > 0 or finite.max() < 0:
        return "δE does not change sign on this grid: no δE = 0 line"
    return None


# ROOTS (calibration_roots.RootPoint): the δE = 0 values found by --roots, with their intervals
def draw_heat_map(points: list[dict], out_dir: Path, roots=None) -> list[Path]:
    counts, values, delta_e = grid_arrays(points)
    figure, axis = plt.subplots(figsize=(7.5, 5.8), constrained_layout=True)
    finite = delta_e[np.isfinite(delta_e)]
    norm = None  # no colours when nothing was measured
    if finite.size:
        # diverging colours centred on δE = 0 when both signs occur
        low, high = float(finite.min()), float(finite.max())
        if low < 0 < high:
            norm = colors.TwoSlopeNorm(vmin=low, vcenter=0.0, vmax=high)
        else:
            norm = colors.Normalize(vmin=low, vmax=high if high > low else low + 1)
        mesh = axis.pcolormesh(counts, values, np.ma.masked_invalid(delta_e), cmap="RdBu",
                               norm=norm, shading="nearest")
        bar = figure.colorbar(mesh, ax=axis, label="mean δE over robot lives")
        if low < 0 < high:
            # ticks on both sides of 0, however lopsided the range
            bar.set_ticks(np.concatenate([np.linspace(low, 0, 4), np.linspace(0, high, 5)[1:]]))
    problem = contour_problem(counts, values, delta_e)
    if problem is None:
        lines = axis.contour(counts, values, np.ma.masked_invalid(delta_e), levels=[0.0],
                             colors="black", linewidths=2)
        axis.clabel(lines, fmt={0.0: "δE = 0"}, fontsize=8)
    # the study environments; one on a grid point carries that point's value
    on_grid = {}
    for name, (count, value) in ENVIRONMENT_TOKENS.items():
        label = f"{name} ({count}/{value})"
        if count in counts and value in values:
            cell = (int(np.flatnonzero(values == value)[0]), int(np.flatnonzero(counts == count)[0]))
            on_grid[cell] = name
            if np.isfinite(delta_e[cell]):
                label += f": δE {delta_e[cell]:.0f}"
        axis.plot(count, value, marker="*", markersize=14, color="gold", markeredgecolor="black")
        axis.annotate(label, (count, value), xytext=(7, 7), textcoords="offset points",
                      fontsize=8, weight="bold")
    # the value of every other cell, small, while the grid stays readable
    if delta_e.size <= MAX_LABELLED_CELLS:
        for (r, c), measured in np.ndenumerate(delta_e):
            if (r, c) in on_grid:
                continue
            # white on the dark ends of the colour map, black in its pale middle
            dark = np.isfinite(measured) and abs(float(norm(measured)) - 0.5) > 0.3
            axis.text(counts[c], values[r], "–" if np.isnan(measured) else f"{measured:.0f}",
                      ha="center", va="center", fontsize=6, color="white" if dark else "black")
    found = [root for root in roots or [] if root.value is not None]
    if found:
        # the roots, with their 95% intervals (none drawn when unbounded)
        lows = [root.value - (root.low if root.low is not None else root.value) for root in found]
        highs = [(root.high if root.high is not None else root.value) - root.value
                 for root in found]
        axis.errorbar([root.token_count for root in found], [root.value for root in found],
                      yerr=[lows, highs], fmt="o", color="black", markerfacecolor="white",
                      capsize=4, label="δE = 0 (--roots, 95% interval)")
        axis.legend(loc="upper right", fontsize=8)
    axis.set_xlabel("tokens per type (gTokenCount)")
    axis.set_ylabel("positive token value (gTokenValue)")
    title = "Mean δE over robot lives, Baseline controller, static seasons"
    axis.set_title(title if problem is None else f"{title}\n({problem})", fontsize=10)
    _pad_limits(axis, np.concatenate([counts, [r.token_count for r in found]]),
                np.concatenate([values, [r.value for r in found]]))
    return save_figure(figure, out_dir, "calibration_heat_map")


# every grid cell and every study environment in view
def _pad_limits(axis, counts, values):
    xs = np.concatenate([counts, [c for c, _ in ENVIRONMENT_TOKENS.values()]])
    ys = np.concatenate([values, [v for _, v in ENVIRONMENT_TOKENS.values()]])
    x_pad = max(50.0, 0.06 * (xs.max() - xs.min()))
    y_pad = max(50.0, 0.06 * (ys.max() - ys.min()))
    axis.set_xlim(xs.min() - x_pad, xs.max() + x_pad)
    axis.set_ylim(ys.min() - y_pad, ys.max() + y_pad)
