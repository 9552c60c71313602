"""Tables of the factors the GECCO tables do not use: each level of such a factor against the
factor's control level (declared in the spec, design.py), within every cell of the others.

A row is one combination of the other factors' levels; its cells are the control level's
median, then each other level's median with its arrow, p-value and test against the
control (the statistics of stats.py: Shapiro–Wilk → Levene → ANOVA/Welch, else
Kruskal–Wallis; Vargha–Delaney A). Arrows point the way of the level against the control.
"""

import itertools

import numpy as np

from . import stats
from .campaign import Campaign
from .design import Design
from .tables import Cell, Table, comparison_fields, level_label


# every combination of the extra factors' levels ([{}] when there is none)
def extra_level_combinations(design: Design) -> list[dict]:
    extras = design.extra_factors() if design.gecco_roles() is not None else []
    return [dict(zip([f.name for f in extras], combination))
            for combination in itertools.product(*(f.levels for f in extras))]


# one table per factor outside the GECCO tables (every factor when the design has no
# GECCO roles), numbered from FIRST_NUMBER
def control_tables(campaign: Campaign, first_number: int) -> list[Table]:
    design = campaign.design
    factors = design.extra_factors() if design.gecco_roles() is not None else design.factors
    return [control_table(campaign, factor.name, first_number + k)
            for k, factor in enumerate(f for f in factors if len(f.levels) > 1)]


def control_table(campaign: Campaign, factor_name: str, number: int) -> Table:
    design = campaign.design
    factor = design.factor(factor_name)
    others = [f for f in design.factors if f.name != factor_name]
    compared = [level for level in factor.levels if level != factor.control]
    table = Table(
        number=number, slug=f"table{number}_{factor_name}_vs_control",
        title=f"{factor_name}: each level against its control {factor.control}",
        caption=(f"Median end totalTokenRatio per cell of the other factors, for "
                 f"{factor_name} = {factor.control} (the control) and each other level with "
                 "its arrow against the control (↑ higher, ↓ lower, repeated 1–3 times for a "
                 "small, medium or large Vargha–Delaney effect; ↔ negligible or not "
                 "significant), the p-value (bold below 0.05), the test and the direction."),
        header=[f.name for f in others] + [f"{factor_name} = {level}"
                                           for level in [factor.control] + compared],
        rows=[], group_columns=len(others))
    roles = {name: role for role, name in (design.gecco_roles() or {}).items()}
    for combination in itertools.product(*(f.levels for f in others)):
        cell_levels = dict(zip([f.name for f in others], combination))
        group = ", ".join(f"{name} = {level}" for name, level in cell_levels.items())
        row = [Cell(label=level_label(roles.get(name, name), level))
               for name, level in cell_levels.items()]
        control_values = campaign.end_values_where({**cell_levels, factor_name: factor.control})
        row.append(_median_cell(control_values))
        for level in compared:
            values = campaign.end_values_where({**cell_levels, factor_name: level})
            cell = _median_cell(values)
            if cell.unavailable is None:
                _compare_into(cell, table, group, values, control_values,
                              f"{factor_name} = {level}", f"{factor_name} = {factor.control}")
            row.append(cell)
        table.rows.append(row)
    return table


def _median_cell(values) -> Cell:
    if values is None:
        return Cell(unavailable="no runs in this cell")
    if not values:
        return Cell(unavailable="no complete run with a defined end value")
    return Cell(median=float(np.median(values)), size=len(values))


# the comparison of A against B into CELL, with its record for comparisons.csv
def _compare_into(cell: Cell, table: Table, group: str, a, b, a_name: str, b_name: str):
    record = {"table": table.number, "group": group, "a": a_name, "b": b_name}
    if not b:
        cell.unavailable = "no control run with a defined end value in this cell"
    elif min(len(a), len(b)) < stats.MIN_SAMPLE_SIZE:
        cell.unavailable = f"a test needs {stats.MIN_SAMPLE_SIZE} end values per sample"
    if cell.unavailable is not None:
        record["note"] = cell.unavailable
        table.comparisons.append(record)
        return
    comparison = stats.compare(a, b)
    cell.comparison = comparison
    record.update(comparison_fields(comparison))
    table.comparisons.append(record)
