"""Figures of the study: normalised p − n per season over time, and box plots of end values.

Each figure is written as PNG and PDF. Only used (complete) runs enter a figure.
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .campaign import Campaign  # noqa: E402
from .gecco2017 import Factors, season_label, variant_label  # noqa: E402

# line style per positive token type; the solid line is every full cycle of colourings
TYPE_STYLES = ("--", ":", "-.", (0, (5, 1, 1, 1)))
TYPE_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red")
MARKER_BELOW_POINTS = 30


def save_figure(figure, out_dir: Path, stem: str) -> list[Path]:
    paths = [out_dir / f"{stem}.png", out_dir / f"{stem}.pdf"]
    # no date or software version in the files: the same runs give the same bytes
    figure.savefig(paths[0], dpi=130, metadata={"Software": None})
    figure.savefig(paths[1], metadata={"CreationDate": None, "Producer": None,
                                       "Creator": None})
    plt.close(figure)
    return paths


# per-season and per-cycle normalised p − n of one run
def run_season_series(seasons: pd.DataFrame, type_count: int):
    seasons = seasons.sort_values("season")
    per_season = pd.DataFrame({
        "season": seasons["season"].astype(int),
        "iteration": (seasons["start_iteration"] + seasons["end_iteration"]) / 2,
        "positive_type": seasons["positive_type"],
        "value": seasons["normalised_p_minus_n"]})
    # a cycle: type_count consecutive full-length seasons, one of each colouring, pooled (a
    # season the run's end cut short would weigh its colouring less; every season but the
    # last is as long as the longest)
    cycle = seasons["season"].astype(int) // type_count
    length = seasons["end_iteration"] - seasons["start_iteration"]
    full = (length == length.max()).astype(int)
    pooled = seasons.assign(cycle=cycle, full=full).groupby("cycle").agg(
        seasons=("season", "count"), full=("full", "sum"), start=("start_iteration", "min"),
        end=("end_iteration", "max"), positive=("positive_tokens", "sum"),
        negative=("negative_tokens", "sum"))
    pooled = pooled[(pooled["seasons"] == type_count) & (pooled["full"] == type_count)]
    total = pooled["positive"] + pooled["negative"]
    per_cycle = pd.DataFrame({
        "cycle": pooled.index.to_numpy(),
        "iteration": (pooled["start"] + pooled["end"]) / 2,
        "value": ((pooled["positive"] - pooled["negative"]) / total.where(total > 0)).to_numpy()})
    per_cycle = per_cycle.reset_index(drop=True)
    return per_season, per_cycle


# the seed means of one experiment: per season (with its positive type) and per cycle
def experiment_season_means(runs, type_count: int):
    seasons, cycles = [], []
    for run in runs:
        per_season, per_cycle = run_season_series(run.seasons, type_count)
        seasons.append(per_season.assign(seed=run.seed))
        cycles.append(per_cycle.assign(seed=run.seed))
    seasons = pd.concat(seasons)
    cycles = pd.concat(cycles)
    season_means = seasons.groupby("season").agg(
        iteration=("iteration", "mean"), value=("value", "mean"),
        positive_type=("positive_type", lambda t: t.mode().iloc[0] if t.notna().any() else np.nan))
    cycle_means = cycles.groupby("cycle").agg(iteration=("iteration", "mean"),
                                              value=("value", "mean"))
    return season_means, cycle_means


def _type_count(runs) -> int:
    counts = {int(run.properties["gTokenTypes"]) for run in runs
              if run.properties.get("gTokenTypes", "").isdigit()}
    if len(counts) == 1:
        return counts.pop()
    types = set()
    for run in runs:
        types |= set(run.seasons["positive_type"].dropna().astype(int))
    return max(2, len(types))


# one figure per dynamic season length: environments (rows) × variants (columns)
def season_figures(campaign: Campaign, out_dir: Path, suffix: str = "") -> list[Path]:
    written = []
    environments = campaign.levels("environment")
    variants = campaign.levels("variant")
    for season_length in [s for s in campaign.levels("season_length") if s > 0]:
        figure, axes = plt.subplots(len(environments), len(variants), sharex=True, sharey=True,
                                    figsize=(3.4 * len(variants), 2.6 * len(environments)),
                                    squeeze=False, constrained_layout=True)
        handles = {}
        for r, environment in enumerate(environments):
            for c, variant in enumerate(variants):
                axis = axes[r][c]
                factors = Factors(environment, season_length, variant)
                runs = [run for run in campaign.runs if run.factors == factors and run.included]
                _season_axis(axis, runs, handles)
                axis.set_title(f"{environment} · {variant_label(variant)} ({len(runs)} runs)",
                               fontsize=9)
                axis.set_ylim(-1.05, 1.05)
                axis.axhline(0, color="grey", linewidth=0.5)
                if c == 0:
                    axis.set_ylabel("normalised p − n")
                if r == len(environments) - 1:
                    axis.set_xlabel("iteration")
        figure.suptitle(f"Normalised p − n per season, season length {season_length} "
                        "(mean over seeds)")
        if handles:
            # in a strip kept free below the panels
            strip = 0.45 / figure.get_figheight()
            figure.get_layout_engine().set(rect=(0, strip, 1, 1 - strip))
            figure.legend(list(handles.values()), list(handles.keys()), loc="lower center",
                          ncol=len(handles), fontsize=8, frameon=False)
        written += save_figure(figure, out_dir, f"p_minus_n_s{season_length}{suffix}")
    return written


def _season_axis(axis, runs, handles: dict):
    if not runs:
        axis.text(0.5, 0.5, "no complete runs", transform=axis.transAxes, ha="center",
                  va="center", color="grey")
        return
    type_count = _type_count(runs)
    season_means, cycle_means = experiment_season_means(runs, type_count)
    label = "both seasons (consecutive pairs pooled)" if type_count == 2 else \
        f"every cycle of {type_count} seasons"
    (line,) = axis.plot(cycle_means["iteration"], cycle_means["value"], "-", color="black",
                        linewidth=1.2, marker=_marker(cycle_means), markersize=4)
    handles.setdefault(label, line)
    for positive_type in range(type_count):
        chosen = season_means[season_means["positive_type"] == positive_type]
        style = TYPE_STYLES[positive_type % len(TYPE_STYLES)]
        (line,) = axis.plot(chosen["iteration"], chosen["value"], linestyle=style,
                            color=TYPE_COLOURS[positive_type % len(TYPE_COLOURS)], linewidth=1,
                            marker=_marker(chosen), markersize=4)
        handles.setdefault(f"seasons where type {positive_type} is positive", line)


# short series get markers, so that a single season still shows
def _marker(series) -> str | None:
    return "o" if len(series) < MARKER_BELOW_POINTS else None


# box plots of end values: environments (rows) × season lengths (columns), a box per variant
def end_value_boxplots(campaign: Campaign, out_dir: Path, suffix: str = "") -> list[Path]:
    environments = campaign.levels("environment")
    season_lengths = campaign.levels("season_length")
    variants = campaign.levels("variant")
    figure, axes = plt.subplots(len(environments), len(season_lengths), sharey=True,
                                figsize=(3.6 * len(season_lengths), 2.8 * len(environments)),
                                squeeze=False, constrained_layout=True)
    for r, environment in enumerate(environments):
        for c, season_length in enumerate(season_lengths):
            samples = [campaign.end_values(Factors(environment, season_length, v)) or []
                       for v in variants]
            labels = [f"{variant_label(v)}\n(n={len(s)})" for v, s in zip(variants, samples)]
            _box_axis(axes[r][c], samples, labels)
            axes[r][c].set_title(f"{environment} · {season_label(season_length)}", fontsize=9)
            if c == 0:
                axes[r][c].set_ylabel("end totalTokenRatio")
    figure.suptitle(f"End totalTokenRatio per experiment\n({campaign.end_window_text()})")
    return save_figure(figure, out_dir, f"end_values_boxplots{suffix}")


# experiments outside the GECCO factorial design (all of them, when the design has no GECCO
# roles) get a box plot of their own
def other_boxplots(campaign: Campaign, out_dir: Path) -> list[Path]:
    written = []
    others = [name for name in campaign.experiments()
              if campaign.runs_of(name)[0].factors is None]
    if others:
        figure, axis = plt.subplots(figsize=(max(4.0, 1.2 * len(others)), 3.2),
                                    constrained_layout=True)
        samples = [[run.end_value for run in campaign.runs_of(name) if run.has_end_value]
                   for name in others]
        _box_axis(axis, samples, [f"{name}\n(n={len(s)})" for name, s in zip(others, samples)])
        axis.set_ylabel("end totalTokenRatio")
        axis.set_title("End totalTokenRatio, experiments outside the design")
        written += save_figure(figure, out_dir, "end_values_other_experiments")
    return written


def _box_axis(axis, samples, labels):
    positions = np.arange(1, len(samples) + 1)
    filled = [(p, s) for p, s in zip(positions, samples) if s]
    if filled:
        axis.boxplot([s for _, s in filled], positions=[p for p, _ in filled], widths=0.6,
                     medianprops={"color": "black"})
        # the runs themselves, spread sideways a little
        spread = np.random.default_rng(0)
        for position, sample in filled:
            axis.plot(position + spread.uniform(-0.12, 0.12, len(sample)), sample, ".",
                      color="tab:blue", alpha=0.5, markersize=4)
    else:
        axis.text(0.5, 0.5, "no complete runs", transform=axis.transAxes, ha="center",
                  va="center", color="grey")
    axis.set_xticks(positions, labels, fontsize=7)
    axis.set_xlim(0.4, len(samples) + 0.6)
    axis.set_ylim(-0.05, 1.05)


# the GECCO figures per combination of the extra factors' levels, then the others
def all_figures(campaign: Campaign, out_dir: Path) -> list[Path]:
    from .control_tables import extra_level_combinations

    written = []
    if campaign.design.gecco_roles() is not None:
        for levels in extra_level_combinations(campaign.design):
            part = campaign.sliced(levels) if levels else campaign
            suffix = "".join(f".{name}={level}" for name, level in levels.items())
            written += season_figures(part, out_dir, suffix) + \
                end_value_boxplots(part, out_dir, suffix)
    return written + other_boxplots(campaign, out_dir)
