"""report.md: the run census, every excluded run, the method, all tables and all figures."""

from pathlib import Path

from . import stats
from .campaign import Campaign
from .gecco2017 import Factors, experiment_name
from .render import table_markdown
from .tables import Table

# below this many end values in an experiment, the report warns that its p-values mislead
SMALL_SAMPLE = 10

METHOD = f"""\
Each comparison takes the end values (totalTokenRatio over END_WINDOW, from
`results.end_total_token_ratio` of run.json) of two experiments and follows Segura et al. (2016)
with α = {stats.ALPHA}: Shapiro–Wilk on each sample; if both are normal, Levene's test
(centred on the **mean**, Levene's original test — it is only reached for normal samples), then
one-way ANOVA when the variances are equal, Welch's t-test when not; otherwise Kruskal–Wallis.

- The direction (<, =, >) compares the medians, and is = when p ≥ α (when p < α and the medians
  are equal, it follows Vargha–Delaney A).
- Effect size: Vargha–Delaney A of the first sample against the second (ties count half);
  negligible / small / medium / large at |A − 0.5| < 0.06 / ≥ 0.06 / ≥ 0.14 / ≥ 0.21.
- Arrows: ↑ (first larger) or ↓, once, twice or three times for a small, medium or large effect;
  **↔ when the effect is negligible or the test is not significant (p ≥ α)**.
- A sample whose values are all equal has no Shapiro–Wilk statistic; it is treated as not
  normal (Kruskal–Wallis). If both samples hold one and the same value, no test is run: test
  "none", p = 1, direction =, A = 0.5.
- Samples of fewer than 3 values skip Shapiro–Wilk (treated as not normal); a comparison needs
  at least {stats.MIN_SAMPLE_SIZE} values per sample, otherwise the cell is n/a with the reason.
- Only runs whose run.json says "complete", and that have epochs.csv and seasons.csv, are used.
  A complete run whose end value is undefined (nothing collected in END_WINDOW) is used in
  the figures of p − n but has no end value for the tests.
- Tests: ANOVA, Welch, KW = Kruskal–Wallis, none = all values identical.
- p-values are the tests' usual ones (Kruskal–Wallis from its χ² approximation), meant for
  samples like the study's 30 runs. With small samples they come out too small: 3 runs against
  3 that do not overlap give p = 0.0495 (bold, ↑↑↑) where the exact rank test gives 0.1. Below
  {SMALL_SAMPLE} runs per experiment, read the marks as a check of the pipeline, not as results.
"""


FILES = """\
- `results.csv`: one row per run folder (used or not): its experiment, every factor, seed,
  status, the reason it is excluded (if it is), the end value and the other results of its
  run.json (no path, time or host: the same runs give the same file).
- `table1.csv`: Table 1 as data (each learning variant against Baseline per environment ×
  season cell: medians, test, p-value, Vargha–Delaney A, arrow), when the design has them.
- `epochs.csv` (unless `--no-epochs`): every epoch row of every used run, with the factor
  columns in front (a factor named like an epoch column is written `factor_<name>`).
- `comparisons.csv`: every comparison behind the tables (samples, sizes, medians, test,
  statistic, p-value, direction, A, magnitude, arrow), or why it could not be made.
- `tables/*.md`, `tables/*.tex` (booktabs), and `tables/tables.tex`, a document with all four.
- `figures/*.png` and `figures/*.pdf`.
"""


# the whole report as Markdown; paths are relative to OUT_DIR
def report_markdown(campaign: Campaign, tables: list[Table], figures: list[Path],
                    out_dir: Path) -> str:
    used = [run for run in campaign.runs if run.included]
    sections = [
        "# swarmsim campaign analysis", "",
        f"- campaign: `{campaign.path.name}`",
        f"- experiments: {len(campaign.experiments())}; run folders: {len(campaign.runs)}; "
        f"used (complete): {len(used)}; excluded: {len(campaign.runs) - len(used)}",
        *_small_samples(campaign),
        "", "## Design", "", _design(campaign), "",
        "## Runs per experiment", "", _census(campaign), "",
        "## Excluded runs", "", _excluded(campaign), "",
        "## Complete runs without an end value", "", _undefined(campaign), "",
        "## Missing run folders", "", _missing(campaign), ""]
    if campaign.notes:
        sections += ["## Notes", ""] + [f"- {note}" for note in campaign.notes] + [""]
    sections += ["## Method", "", METHOD.replace("END_WINDOW", campaign.end_window_text()),
                 "## Files", "", FILES]
    for table in tables:
        sections += [f"## Table {table.number}", "", table_markdown(table),
                     f"LaTeX: [`tables/{table.slug}.tex`](tables/{table.slug}.tex)", ""]
    sections += ["## Figures", ""]
    for png in [path for path in figures if path.suffix == ".png"]:
        relative = png.relative_to(out_dir).as_posix()
        pdf = png.with_suffix(".pdf").relative_to(out_dir).as_posix()
        sections += [f"![{png.stem}]({relative})", "", f"`{png.stem}` — [PDF]({pdf})", ""]
    return "\n".join(sections) + "\n"


# the factors, their levels and control levels, and where they were read
def _design(campaign: Campaign) -> str:
    design = campaign.design
    lines = [f"From {design.source}. The GECCO tables 1–4 use environment, season and variant"
             + (" (one set per combination of the other factors' levels)"
                if design.gecco_roles() and design.extra_factors() else "")
             + "; every other factor is compared level by level against its control."
             if design.gecco_roles() else f"From {design.source}. Each factor is compared "
             "level by level against its control.", "",
             "| factor | kind | levels | control |", "|:--|:--|:--|:--|"]
    kinds = {"file": "picks the properties file", "key": "model key (--set)",
             "name": "from the experiment names"}
    for factor in design.factors:
        lines.append(f"| {factor.name} | {kinds.get(factor.kind, factor.kind)} | "
                     f"{', '.join(map(str, factor.levels))} | {factor.control} |")
    return "\n".join(lines)


# a line warning of small samples, when an experiment with end values has fewer than
# SMALL_SAMPLE of them
def _small_samples(campaign: Campaign) -> list[str]:
    sizes = [sum(run.has_end_value for run in campaign.runs_of(name))
             for name in campaign.experiments()]
    small = [n for n in sizes if 0 < n < SMALL_SAMPLE]
    if not small:
        return []
    return [f"- **small samples**: {len(small)} experiment(s) have fewer than {SMALL_SAMPLE} "
            f"runs with an end value (the fewest: {min(small)}); their p-values and marks are "
            "not reliable (see Method)"]


def _census(campaign: Campaign) -> str:
    lines = ["| experiment | run folders | complete (used) | with end value | excluded | "
             "seeds used |", "|:--|--:|--:|--:|--:|:--|"]
    for name in campaign.experiments():
        runs = campaign.runs_of(name)
        used = [run for run in runs if run.included]
        valued = [run for run in used if run.has_end_value]
        lines.append(f"| {name} | {len(runs)} | {len(used)} | {len(valued)} | "
                     f"{len(runs) - len(used)} | {_seed_ranges([run.seed for run in used])} |")
    return "\n".join(lines)


def _excluded(campaign: Campaign) -> str:
    excluded = [run for run in campaign.runs if not run.included]
    if not excluded:
        return "None: every run folder holds a complete run."
    return "\n".join(f"- `{run.experiment}/seed-{run.seed}` ({run.status}): {run.exclusion}"
                     for run in excluded)


def _undefined(campaign: Campaign) -> str:
    undefined = [run for run in campaign.runs if run.included and run.end_value is None]
    if not undefined:
        return "None."
    return "\n".join(f"- `{run.experiment}/seed-{run.seed}`: results.end_total_token_ratio is "
                     f"null (no token collected in {campaign.end_window_text()}); left out of "
                     "the tests" for run in undefined)


# experiments of the design (the campaign's own, from its campaign.json, else the study's)
# without any folder, and seeds other factorial experiments have
def _missing(campaign: Campaign) -> str:
    present = set(campaign.experiments())
    design = campaign.planned if campaign.planned is not None else [
        experiment_name(Factors(e, s, v)) for e in campaign.levels("environment")
        for s in campaign.levels("season_length") for v in campaign.levels("variant")]
    absent = [name for name in design if name not in present]
    factorial = [name for name in campaign.experiments()
                 if campaign.runs_of(name)[0].factors is not None]
    seeds = set(campaign.planned_seeds) if campaign.planned_seeds is not None else {
        run.seed for run in campaign.factorial_runs()}
    lines = []
    if absent:
        lines.append(f"- {len(absent)} experiment(s) of the design have no folder: "
                     + ", ".join(f"`{name}`" for name in absent))
    for name in factorial:
        lacking = sorted(seeds - {run.seed for run in campaign.runs_of(name)})
        if lacking:
            lines.append(f"- `{name}` has no folder for seed(s) {_seed_ranges(lacking)}, "
                         + ("which the campaign has" if campaign.planned_seeds is not None
                            else "which other experiments have"))
    if lines:
        return "\n".join(lines)
    return "None: every experiment of the design has a folder for every seed " + (
        "of the campaign." if campaign.planned_seeds is not None else "found.")


# "1-5, 8" for [1, 2, 3, 4, 5, 8]
def _seed_ranges(seeds: list[int]) -> str:
    if not seeds:
        return "—"
    seeds = sorted(set(seeds))
    ranges, start = [], seeds[0]
    for previous, current in zip(seeds, seeds[1:] + [None]):
        if current is not None and current == previous + 1:
            continue
        ranges.append(str(start) if start == previous else f"{start}-{previous}")
        start = current
    return ", ".join(ranges)
