"""The four tables of MODEL.md §11.4, as format-neutral models (render.py writes them out).

Table 1: median end totalTokenRatio of IL, EVO and EVO+IL per environment × season length,
         each with its arrow against Baseline.
Table 2: pairwise environments per variant and season length.
Table 3: pairwise season lengths per variant and environment.
Table 4: pairwise variants per environment and season length.
A pairwise cell compares its row level (sample a) against its column level (sample b): '>'
and '↑' mean the row level ends with the higher totalTokenRatio.
"""

from dataclasses import dataclass, field

import numpy as np

from . import stats
from .campaign import Campaign
from .gecco2017 import Factors, experiment_name, season_label, variant_label


@dataclass
class Cell:
    """One table cell: a label, a median, a comparison, or n/a with the reason.

    A table-1 cell can hold a median and still be n/a for its comparison (reason in
    ``unavailable``).
    """

    label: str | None = None
    median: float | None = None  # table 1: the variant's median
    size: int | None = None  # table 1: how many end values the median is over
    comparison: stats.Comparison | None = None
    unavailable: str | None = None  # why the cell is n/a
    blank: bool = False  # the unused half of a pairwise matrix


@dataclass
class Table:
    """Header and rows of cells, with a caption; notes are numbered by the renderer."""

    number: int
    slug: str
    title: str
    caption: str
    header: list[str]
    rows: list[list[Cell]]
    group_columns: int  # leading label columns
    comparisons: list[dict] = field(default_factory=list)  # one record per tested pair


# the comparison of two experiments, or the reason there is none
def compare_experiments(campaign: Campaign, a: Factors, b: Factors):
    samples = []
    for factors in (a, b):
        values = campaign.end_values(factors)
        name = experiment_name(factors)
        if values is None:
            return None, f"no runs of {name}"
        if not values:
            return None, f"no complete run of {name} with a defined end value"
        if len(values) < stats.MIN_SAMPLE_SIZE:
            return None, (f"{name} has {len(values)} end value; a test needs "
                          f"{stats.MIN_SAMPLE_SIZE} per sample")
        samples.append(values)
    return stats.compare(samples[0], samples[1]), None


# a cell for the comparison of A against B, and its record for comparisons.csv
def _comparison_cell(campaign, table: Table, group: str, a: Factors, b: Factors) -> Cell:
    comparison, reason = compare_experiments(campaign, a, b)
    record = {"table": table.number, "group": group, "a": experiment_name(a),
              "b": experiment_name(b)}
    if comparison is None:
        record["note"] = reason
        table.comparisons.append(record)
        return Cell(unavailable=reason)
    record.update(comparison_fields(comparison))
    table.comparisons.append(record)
    return Cell(comparison=comparison)


def comparison_fields(comparison: stats.Comparison) -> dict:
    """a comparison as the columns of comparisons.csv"""
    return dict(n_a=comparison.size_a, n_b=comparison.size_b, median_a=comparison.median_a,
                median_b=comparison.median_b, test=comparison.test,
                statistic=comparison.statistic, p_value=comparison.p_value,
                direction=comparison.direction, vargha_delaney_a=comparison.a_measure,
                magnitude=comparison.magnitude, arrow=comparison.arrow)


# table 1: medians of the three learning variants with their arrow against Baseline
def median_table(campaign: Campaign) -> Table:
    variants = [v for v in campaign.levels("variant") if v != "baseline"]
    table = Table(
        number=1, slug="table1_medians_vs_baseline",
        title="Median end totalTokenRatio against Baseline",
        caption=("Median end totalTokenRatio per environment and season length. Each "
                 "learning variant carries its arrow against Baseline (↑ higher, ↓ lower, "
                 "repeated 1–3 times for a small, medium or large Vargha–Delaney effect; ↔ "
                 "negligible or not significant), the p-value (bold below 0.05), the test and "
                 "the direction."),
        header=["Environment", "Season", "Baseline"] + [variant_label(v) for v in variants],
        rows=[], group_columns=2)
    for environment in campaign.levels("environment"):
        for season_length in campaign.levels("season_length"):
            baseline = Factors(environment, season_length, "baseline")
            row = [Cell(label=environment), Cell(label=season_label(season_length)),
                   _median_cell(campaign, baseline)]
            for variant in variants:
                factors = Factors(environment, season_length, variant)
                cell = _median_cell(campaign, factors)
                if cell.unavailable is None:
                    compared = _comparison_cell(campaign, table,
                                                f"{environment} {season_label(season_length)}",
                                                factors, baseline)
                    cell.comparison = compared.comparison
                    cell.unavailable = compared.unavailable
                row.append(cell)
            table.rows.append(row)
    return table


def _median_cell(campaign: Campaign, factors: Factors) -> Cell:
    values = campaign.end_values(factors)
    name = experiment_name(factors)
    if values is None:
        return Cell(unavailable=f"no runs of {name}")
    if not values:
        return Cell(unavailable=f"no complete run of {name} with a defined end value")
    return Cell(median=float(np.median(values)), size=len(values))


# the three pairwise tables share one shape: a matrix of the compared factor per group
PAIRWISE_KINDS = {
    2: ("table2_environments", "environment", ("variant", "season_length"),
        "Pairwise comparison of environments per variant and season length"),
    3: ("table3_season_lengths", "season_length", ("variant", "environment"),
        "Pairwise comparison of season lengths per variant and environment"),
    4: ("table4_variants", "variant", ("environment", "season_length"),
        "Pairwise comparison of variants per environment and season length"),
}
FACTOR_TITLES = {"environment": "Environment", "season_length": "Season",
                 "variant": "Variant"}


def level_label(factor: str, level) -> str:
    if factor == "variant":
        return variant_label(level)
    if factor == "season_length":
        return season_label(level)
    return str(level)


# tables 2 to 4: the row level against each later column level, per group
def pairwise_table(campaign: Campaign, number: int) -> Table:
    slug, compared, (outer, inner), title = PAIRWISE_KINDS[number]
    levels = campaign.levels(compared)
    table = Table(
        number=number, slug=slug, title=title,
        caption=(f"Each cell compares the row {compared.replace('_', ' ')} (first median) "
                 "with the column one (second median): p-value (bold below 0.05), test, "
                 "direction of the medians and Vargha–Delaney arrow of the row against the "
                 "column."),
        header=[FACTOR_TITLES[outer], FACTOR_TITLES[inner], FACTOR_TITLES[compared]]
        + [level_label(compared, level) for level in levels[1:]],
        rows=[], group_columns=3)
    for outer_level in campaign.levels(outer):
        for inner_level in campaign.levels(inner):
            group = f"{level_label(outer, outer_level)} {level_label(inner, inner_level)}"
            for i, row_level in enumerate(levels[:-1]):
                row = [Cell(label=level_label(outer, outer_level)),
                       Cell(label=level_label(inner, inner_level)),
                       Cell(label=level_label(compared, row_level))]
                for j, column_level in enumerate(levels[1:], start=1):
                    if j <= i:
                        row.append(Cell(blank=True))
                        continue
                    a = _factors_with({outer: outer_level, inner: inner_level,
                                       compared: row_level})
                    b = _factors_with({outer: outer_level, inner: inner_level,
                                       compared: column_level})
                    row.append(_comparison_cell(campaign, table, group, a, b))
                table.rows.append(row)
    return table


def _factors_with(levels: dict) -> Factors:
    return Factors(levels["environment"], levels["season_length"], levels["variant"])


# the GECCO tables of one campaign (or slice of one), their slugs and titles marked with the
# slice's levels of the extra factors
def gecco_tables(campaign: Campaign) -> list[Table]:
    tables = [median_table(campaign)] + [pairwise_table(campaign, n) for n in (2, 3, 4)]
    if campaign.slice_levels:
        suffix = "".join(f".{name}={level}" for name, level in campaign.slice_levels.items())
        where = ", ".join(f"{name} = {level}" for name, level in campaign.slice_levels.items())
        for table in tables:
            table.slug += suffix
            table.title += f" ({where})"
            for record in table.comparisons:
                record["group"] = f"{where}: {record['group']}"
    return tables


# every table: the GECCO tables 1-4 per combination of the extra factors' levels (when the
# design has the study's three factors), then each extra factor's levels against its control
def all_tables(campaign: Campaign) -> list[Table]:
    from .control_tables import control_tables, extra_level_combinations

    tables = []
    if campaign.design.gecco_roles() is not None:
        for levels in extra_level_combinations(campaign.design):
            tables += gecco_tables(campaign.sliced(levels) if levels else campaign)
    return tables + control_tables(campaign, first_number=5)
