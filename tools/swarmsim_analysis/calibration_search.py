"""tools/calibrate --roots with the real simulator: runs the searches of calibration_roots.py
count by count, prints each point with its interval and writes roots.csv and roots.json.

The runs are the sweep's own (OUT/runs/n<count>-v<value>/seed-<n>/), so a grid and a search
in one OUT folder share every run they have in common, and both resume.
"""

import datetime
import json
from pathlib import Path
import subprocess
import time

from tool_exit import write_text_atomically

from .calibration import grid_runs, measure_run, number_text, run_missing, write_csv
from .calibration_roots import RootPoint, find_root

ROOT_COLUMNS = ("token_count", "status", "value", "low", "high", "half_width_percent",
                "seeds", "runs", "rounds", "local_values", "slope", "note")


def search_roots(arguments, counts, coarse_values):
    """Every count's root; returns (points, {run: failure message})."""
    failures = {}

    def measure(count, values, seeds):
        runs = grid_runs([count], values, seeds, arguments.out)
        failures.update(run_missing(runs, arguments.binary, arguments.base,
                                    arguments.iterations, arguments.jobs, arguments.settings,
                                    log=lambda text: None))
        return {(run.token_value, run.seed): measure_run(run, arguments.iterations).mean_delta_e
                for run in runs}

    points, started = [], time.monotonic()
    for count in counts:
        point = find_root(count, measure, coarse_values, arguments.first_seed, arguments.seeds,
                          arguments.tolerance, arguments.step, arguments.max_seeds,
                          arguments.max_rounds, log=print)
        print(f"calibrate: n={count}: {point_text(point)}", flush=True)
        points.append(point)
    seconds = time.monotonic() - started
    write_csv(arguments.out / "roots.csv", ROOT_COLUMNS, [root_row(p) for p in points])
    write_text_atomically(arguments.out / "roots.json",
                          json.dumps(roots_document(arguments, points, seconds), indent=2) + "\n")
    print(f"calibrate: {len(points)} count(s) searched in {seconds:.0f} s; wrote "
          f"{arguments.out / 'roots.csv'} and {arguments.out / 'roots.json'}")
    return points, failures


def point_text(point: RootPoint) -> str:
    if point.value is None:
        return f"{point.status}: {point.note}"
    share = point.half_width_share
    interval = "unbounded interval" if share is None else \
        f"95% interval [{point.low:.1f}, {point.high:.1f}] (±{100 * share:.1f}%)"
    text = f"v = {point.value:.1f}, {interval}, {point.seeds} seeds, {point.runs} runs fitted"
    return text + ("" if point.status == "converged" else f" ({point.status}: {point.note})")


def root_row(point: RootPoint) -> dict:
    share = point.half_width_share
    return {"token_count": point.token_count, "status": point.status, "value": point.value,
            "low": point.low, "high": point.high,
            "half_width_percent": None if share is None else round(100 * share, 3),
            "seeds": point.seeds, "runs": point.runs, "rounds": point.rounds,
            "local_values": " ".join(number_text(v) for v in point.local_values),
            "slope": point.slope, "note": point.note}


def roots_document(arguments, points, seconds: float) -> dict:
    """roots.json: the points and how they were found (what a config generator needs)."""
    return {
        "method": "least-squares line of run mean δE on v near the root, 95% Fieller "
                  "interval over seeds (tools/swarmsim_analysis/calibration_roots.py)",
        "command": _command_line(arguments),
        "commit": _commit(),
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d"),
        "base": _shown_path(arguments.base), "settings": list(arguments.settings),
        "iterations": arguments.iterations, "tolerance": arguments.tolerance,
        "step": arguments.step, "seconds": round(seconds, 1),
        "points": [root_row(p) for p in points],
    }


def _shown_path(path: Path) -> str:
    """PATH relative to the repository when it lies inside it (roots.json gets committed)"""
    repository = Path(__file__).resolve().parents[2]
    try:
        return str(Path(path).resolve().relative_to(repository))
    except ValueError:
        return str(path)


def _command_line(arguments) -> str:
    parts = ["tools/calibrate", "--roots", "--counts",
             ",".join(str(p) for p in sorted({*map(int, arguments.counts.split(","))})),
             "--values", arguments.values, "--seeds", str(arguments.seeds),
             "--first-seed", str(arguments.first_seed), "--iterations", str(arguments.iterations),
             "--tolerance", f"{arguments.tolerance:g}", "--step", f"{arguments.step:g}",
             "--max-seeds", str(arguments.max_seeds), "--max-rounds", str(arguments.max_rounds)]
    for setting in arguments.settings:
        parts += ["--set", setting]
    return " ".join(parts)


def _commit() -> str | None:
    here = Path(__file__).resolve().parent
    try:
        result = subprocess.run(["git", "-C", str(here), "rev-parse", "HEAD"],
                                capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return result.stdout.strip() or None

