"""Readers for the files of one run folder: run.json, epochs.csv, seasons.csv, config.properties.

Every reader raises InputError with one complete line naming the file (and the line when
there is one) on anything malformed.
"""

import csv
import json
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd

EPOCH_COLUMNS = ("iteration", "epoch", "season", "positive_type", "positive_tokens",
                 "negative_tokens", "total_token_ratio", "active_robots", "mean_energy",
                 "mean_delta_e", "lives_ended_energy", "lives_ended_age", "genomes_loaded",
                 "mean_learning_rate", "mean_learning_sign")
SEASON_COLUMNS = ("season", "start_iteration", "end_iteration", "positive_type",
                  "positive_tokens", "negative_tokens", "normalised_p_minus_n")
RUN_STATUSES = ("complete", "running", "failed")


class InputError(Exception):
    """Bad input; the message is one line that says what and where."""


# run.json as a dict, checked for the fields the analysis reads
def read_run_json(path: Path) -> dict:
    try:
        info = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"{path}: cannot read: {error}") from None
    except json.JSONDecodeError as error:
        raise InputError(f"{path}:{error.lineno}: malformed JSON: {error.msg}") from None
    if not isinstance(info, dict):
        raise InputError(f"{path}: expected a JSON object")
    if info.get("status") not in RUN_STATUSES:
        raise InputError(f"{path}: 'status' is {info.get('status')!r}, "
                         f"expected one of {', '.join(RUN_STATUSES)}")
    results = info.get("results", {})
    if results is None:
        results = {}
    if not isinstance(results, dict):
        raise InputError(f"{path}: 'results' is not an object")
    for key, value in results.items():
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))
                                  or not math.isfinite(value)):
            raise InputError(f"{path}: results.{key} is {value!r}, expected a finite number "
                             "or null")
    info["results"] = results
    return info


# a numeric CSV with a header; empty cells become NaN ("undefined")
def read_numeric_csv(path: Path, required_columns) -> pd.DataFrame:
    header, rows, lines = _read_csv_rows(path)
    # the header
    missing = [column for column in required_columns if column not in header]
    if missing:
        raise InputError(f"{path}:1: header lacks column(s) {', '.join(missing)}")
    repeated = sorted({column for column in header if header.count(column) > 1})
    if repeated:
        raise InputError(f"{path}:1: column '{repeated[0]}' appears twice in the header")
    # every cell: a finite number or empty; numpy converts, Python names the first bad cell
    cells = np.char.strip(np.array(rows, dtype=str).reshape(len(rows), len(header)))
    empty = cells == ""
    try:
        values = np.where(empty, "nan", cells).astype(float)
    except ValueError:
        values = _cell_by_cell(path, header, lines, cells)
    if not np.isfinite(values[~empty]).all():
        values = _cell_by_cell(path, header, lines, cells)
    return pd.DataFrame(values, columns=header)


# the slow conversion, which stops at the first cell that is neither empty nor finite
def _cell_by_cell(path, header, lines, cells) -> np.ndarray:
    values = np.full(cells.shape, np.nan)
    for (row, column), text in np.ndenumerate(cells):
        if text == "":
            continue
        try:
            values[row, column] = float(text)
        except ValueError:
            values[row, column] = np.nan
        if not math.isfinite(values[row, column]):
            raise InputError(f"{path}:{lines[row]}: column '{header[column]}': {text!r} "
                             "is not a finite number")
    return values


# header, data rows and each row's line number; every row must have one cell per column
def _read_csv_rows(path: Path):
    try:
        with path.open(newline="", encoding="utf-8") as file:
            reader = csv.reader(file, strict=True)
            records = [(reader.line_num, row) for row in reader if row]
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except (csv.Error, UnicodeDecodeError, OSError) as error:
        raise InputError(f"{path}: malformed CSV: {error}") from None
    if not records:
        raise InputError(f"{path}: empty file, expected a header line")
    header = [name.strip() for name in records[0][1]]
    for line, row in records[1:]:
        if len(row) != len(header):
            raise InputError(f"{path}:{line}: row has {len(row)} cells, the header has "
                             f"{len(header)}")
    return header, [row for _, row in records[1:]], [line for line, _ in records[1:]]


def read_epochs(path: Path) -> pd.DataFrame:
    return read_numeric_csv(path, EPOCH_COLUMNS)


def read_seasons(path: Path) -> pd.DataFrame:
    return read_numeric_csv(path, SEASON_COLUMNS)


def season_end_ratio(seasons: pd.DataFrame, season_length: float | None) -> float | None:
    """totalTokenRatio within the last complete season: the paper's "at the end of the
    season" (docs/MODEL.md §11.3). A static run is one season, the whole run; a cut-short last
    season does not count. None when no season is complete or nothing was collected in it."""
    if seasons is None or seasons.empty:
        return None
    lengths = seasons["end_iteration"] - seasons["start_iteration"] + 1
    complete = seasons if not season_length else seasons[lengths == season_length]
    if complete.empty:
        return None
    last = complete.iloc[-1]
    total = last["positive_tokens"] + last["negative_tokens"]
    return None if total == 0 else float(last["positive_tokens"] / total)


# key = value lines; '#' at the start or after a space starts a comment; import(...) lines
# are skipped (config.properties is the resolved config, so it has none)
def read_properties(path: Path) -> dict[str, str]:
    properties = {}
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"{path}: cannot read: {error}") from None
    for number, line in enumerate(lines, start=1):
        text = line.strip()
        if not text or text.startswith("#") or text.startswith("import"):
            continue
        if "=" not in text:
            raise InputError(f"{path}:{number}: expected 'key = value'")
        key, value = text.split("=", 1)
        properties[key.strip()] = re.split(r"\s#", value, maxsplit=1)[0].strip()
    return properties


# a number from a properties dict, or None when absent or not a number
def property_number(properties: dict[str, str], key: str) -> float | None:
    try:
        value = float(properties[key])
    except (KeyError, ValueError):
        return None
    return value if math.isfinite(value) else None


# why an epochs.csv is not the whole log its run promised, or None when it is: a run of
# ITERATIONS with a logging epoch of LOG_EPOCH writes iterations // log_epoch rows, epochs
# 1..N without a gap (LOG_EPOCH None: the count is not checked, only the sequence)
def epoch_rows_problem(epochs: pd.DataFrame, iterations, log_epoch) -> str | None:
    numbers = [int(e) for e in epochs["epoch"].dropna()] if "epoch" in epochs else []
    if len(numbers) != len(epochs) or numbers != list(range(1, len(numbers) + 1)):
        gap = next((i + 1 for i, e in enumerate(numbers) if e != i + 1), len(numbers) + 1)
        return (f"epochs.csv's epochs are not 1..{len(epochs)} in order "
                f"(row {gap} breaks the sequence): the log is cut or mixed")
    if isinstance(iterations, (int, float)) and log_epoch and log_epoch > 0:
        expected = int(iterations // log_epoch)
        if len(epochs) != expected:
            return (f"epochs.csv has {len(epochs)} row(s), {expected} expected "
                    f"({iterations:g} iterations / gLogEpoch {log_epoch:g}): the log is cut")
    return None
