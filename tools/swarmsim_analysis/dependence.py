"""Table 1's arrows from results.csv files alone, and the table of what the results depend on.

`table1_rows` reads one results.csv (one row per run; its factor columns are those between
`experiment` and `seed`) and compares each learning variant with Baseline in every
environment × season cell (and every combination of any other factor's levels), with the
statistics of stats.py. `dependence_markdown` puts the arrows of several results folders
(one per model choice, e.g. prj/gecco2017/results/<shipped|calibrated|sensitivity-...>/) in
one Markdown table: a row per folder, a column per cell, "IL / EVO / EVO+IL" in each.
"""

import csv
from pathlib import Path

import numpy as np

from . import stats
from .gecco2017 import (ENVIRONMENTS, ROLE_NAMES, VARIANTS, season_label, variant_label)
from .logs import InputError

END_VALUE = "end_total_token_ratio"
LEARNING_VARIANTS = ("il", "evo", "evo_il")
TABLE1_COLUMNS_CORE = ("environment", "season", "variant", "n", "median", "baseline_n",
                       "baseline_median", "test", "p_value", "vargha_delaney_a", "arrow", "note")
# results folders listed first, in this order; the others follow by name
FIRST_FOLDERS = ("shipped", "calibrated")


def read_results(path: Path) -> tuple[list[str], list[dict]]:
    """The factor columns and the rows of one results.csv, as text."""
    try:
        with path.open(newline="", encoding="utf-8") as file:
            reader = csv.DictReader(file)
            header = reader.fieldnames or []
            rows = list(reader)
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise InputError(f"{path}: cannot read: {error}") from None
    for column in ("experiment", "seed", "excluded", END_VALUE):
        if column not in header:
            raise InputError(f"{path}:1: header lacks column '{column}' (not a results.csv "
                             "of tools/analyze)")
    factors = header[header.index("experiment") + 1:header.index("seed")]
    return factors, rows


def _roles(factors: list[str], path) -> dict[str, str]:
    roles = {}
    for role, names in ROLE_NAMES.items():
        found = [name for name in names if name in factors]
        if not found:
            raise InputError(f"{path}: no {role} factor: Table 1 needs environment, season and "
                             "variant columns")
        roles[role] = found[0]
    return roles


def _ordered(values, canonical=()) -> list[str]:
    present = list(dict.fromkeys(values))
    known = [level for level in map(str, canonical) if level in present]
    rest = [level for level in present if level not in known]
    numeric = all(_is_number(level) for level in rest)
    return known + sorted(rest, key=lambda v: (float(v) if numeric else 0, v))


def _is_number(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False


def table1_rows(path: Path, end_value: str = END_VALUE,
                seeds: tuple[int, int] | None = None) -> list[dict]:
    """Table 1 of one results.csv: a row per (other levels, environment, season, variant),
    comparing the END_VALUE column of the runs whose seed is within SEEDS (all by default)."""
    factors, rows = read_results(path)
    if rows and end_value not in rows[0]:
        raise InputError(f"{path}:1: header lacks column '{end_value}'")
    roles = _roles(factors, path)
    extras = [f for f in factors if f not in roles.values()]
    if seeds is not None:
        rows = [row for row in rows if seeds[0] <= int(row["seed"]) <= seeds[1]]
    used = [row for row in rows if not row["excluded"] and row[end_value] != ""]
    combos = list(dict.fromkeys(tuple(row[f] for f in extras) for row in rows))
    table = []
    for combo in combos:
        for environment in _ordered([r[roles["environment"]] for r in rows], ENVIRONMENTS):
            for season in _ordered([r[roles["season_length"]] for r in rows]):
                cell = {**dict(zip(extras, combo)), roles["environment"]: environment,
                        roles["season_length"]: season}

                def values(variant):
                    return [float(r[end_value]) for r in used if r[roles["variant"]] == variant
                            and all(r[k] == v for k, v in cell.items())]
                baseline = values("baseline")
                for variant in LEARNING_VARIANTS:
                    table.append(_table1_row(cell, roles, extras, environment, season,
                                             variant, values(variant), baseline))
    return table


def _table1_row(cell, roles, extras, environment, season, variant, sample, baseline) -> dict:
    row = {**{f: cell[f] for f in extras}, "environment": environment, "season": season,
           "variant": variant, "n": len(sample), "baseline_n": len(baseline),
           "median": float(np.median(sample)) if sample else None,
           "baseline_median": float(np.median(baseline)) if baseline else None}
    if min(len(sample), len(baseline)) < stats.MIN_SAMPLE_SIZE:
        row["note"] = f"a test needs {stats.MIN_SAMPLE_SIZE} end values per sample"
        return row
    comparison = stats.compare(sample, baseline)
    row.update(test=comparison.test, p_value=comparison.p_value,
               vargha_delaney_a=comparison.a_measure, arrow=comparison.arrow, note="")
    return row


def table1_columns(rows: list[dict]) -> list[str]:
    extras = [k for k in (rows[0] if rows else {}) if k not in TABLE1_COLUMNS_CORE]
    return extras + list(TABLE1_COLUMNS_CORE)


def results_folders(folder: Path) -> list[Path]:
    if not folder.is_dir():
        raise InputError(f"{folder}: no such folder" if not folder.exists()
                         else f"{folder}: not a folder")
    found = [p for p in folder.iterdir() if (p / "results.csv").is_file()]
    if not found:
        raise InputError(f"{folder}: no results folder (<name>/results.csv) in it")

    def key(path):
        return (FIRST_FOLDERS.index(path.name) if path.name in FIRST_FOLDERS
                else len(FIRST_FOLDERS), path.name)
    return sorted(found, key=key)


def dependence_markdown(folder: Path, end_value: str = END_VALUE,
                        seeds: tuple[int, int] | None = None) -> str:
    """One row per results folder (and per level of any extra factor in it), one column per
    environment × season cell, the arrows of IL / EVO / EVO+IL against Baseline in each
    (END_VALUE and SEEDS as table1_rows takes them)."""
    tables = [(path.name, table1_rows(path / "results.csv", end_value, seeds))
              for path in results_folders(folder)]
    cells = list(dict.fromkeys((r["environment"], r["season"]) for _, rows in tables
                               for r in rows))
    header = ["results"] + [f"{environment} {season_label(int(season))}"
                            if _is_number(season) else f"{environment} {season}"
                            for environment, season in cells]
    lines = ["| " + " | ".join(header) + " |", "|:--|" + ":-:|" * len(cells)]
    for name, rows in tables:
        extras = [k for k in (rows[0] if rows else {}) if k not in TABLE1_COLUMNS_CORE]
        for combo in dict.fromkeys(tuple(r[k] for k in extras) for r in rows):
            label = name + "".join(f" ({k} = {v})" for k, v in zip(extras, combo))
            mine = [r for r in rows if tuple(r[k] for k in extras) == combo]
            texts = []
            for environment, season in cells:
                arrows = {r["variant"]: r.get("arrow") or "–" for r in mine
                          if (r["environment"], r["season"]) == (environment, season)}
                texts.append(" / ".join(arrows.get(v, "–") for v in LEARNING_VARIANTS))
            lines.append(f"| {label} | " + " | ".join(texts) + " |")
    legend = (" / ".join(variant_label(v) for v in LEARNING_VARIANTS) + " against "
              f"{variant_label(VARIANTS[0])}, Table 1's arrows from each folder's results.csv "
              "(↑ higher, ↓ lower end totalTokenRatio; 1–3 arrows: small, medium, large "
              "Vargha–Delaney effect; ↔ negligible or p ≥ 0.05; – no test). End value: "
              f"{end_value}" + (f"; seeds {seeds[0]}–{seeds[1]} of each folder" if seeds else
                                "; every seed of each folder") + ".")
    return "\n".join(lines) + "\n\n" + legend + "\n"
