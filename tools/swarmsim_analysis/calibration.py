"""tools/calibrate: the environment calibration sweep of MODEL.md §12.

A grid of token count × token value is run with the mEDEA_rf Baseline controller (static
seasons) by the real simulator binary, one run folder per grid point and seed:

    OUT/runs/n<count>-v<value>/seed-<seed>/

The measure of a run is its mean δE over robot lives, as the paper words it ("the difference
between start and end energy"; docs/MODEL.md §12): δE of a life is its energy when it ends
(by energy or by age) minus its energy when its genome was loaded; the epochs' mean_delta_e
are averaged with the lives ended in each epoch (lives_ended_energy + lives_ended_age) as
weights. Lives still running when the run stops are excluded: their δE is that of a part of
a life, and lives end by age at the latest (gMaxLifetime), so each robot leaves out at most
its one last life.
A grid point pools the lives of all its complete runs. Runs whose run.json already says
"complete" are never run again, so an interrupted sweep resumes where it stopped; an OUT
folder records the base file and --set pairs its runs were made with (settings.json) and
refuses others. --roots finds the δE = 0 value per count (calibration_roots.py).
"""

import argparse
from concurrent.futures import ThreadPoolExecutor
import csv
from dataclasses import dataclass
import json
import math
from pathlib import Path
import subprocess
import sys
import threading

import numpy as np

from tool_exit import UsageError, one_line, one_line_parser, run_tool, write_text_atomically

from .logs import (InputError, epoch_rows_problem, property_number, read_epochs,
                   read_properties, read_run_json)

REPOSITORY = Path(__file__).resolve().parents[2]
DEFAULT_COUNTS = "100,200,300,450,625,800,1000,1150,1400"
DEFAULT_VALUES = "200,300,425,625,800,1000,1150,1400"
RUN_COLUMNS = ("token_count", "token_value", "seed", "status", "lives", "mean_delta_e",
               "energy_death_share", "note")
POINT_COLUMNS = ("token_count", "token_value", "runs_complete", "runs_planned", "lives",
                 "mean_delta_e", "sd_of_run_means", "energy_death_share")


@dataclass(frozen=True)
class GridRun:
    """One run of the sweep."""

    token_count: int
    token_value: float
    seed: int
    path: Path


@dataclass
class RunMeasure:
    """What one run folder says about δE (lives = 0 when nothing is known)."""

    run: GridRun
    status: str  # complete, running, failed, missing
    lives: int = 0
    mean_delta_e: float | None = None
    energy_death_share: float | None = None
    note: str = ""


def number_text(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else repr(float(value))


def parse_list(text: str, kind, name: str) -> list:
    try:
        values = [kind(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise InputError(f"--{name}: expected comma-separated numbers, got {text!r}") from None
    if not values or any(not math.isfinite(v) for v in values):
        raise InputError(f"--{name}: expected comma-separated numbers, got {text!r}")
    if kind is int and any(v < 0 for v in values):
        raise InputError(f"--{name}: counts cannot be negative")
    return sorted(set(values))


def grid_runs(counts, values, seeds: list[int], out_dir: Path) -> list[GridRun]:
    return [GridRun(count, value, seed,
                    out_dir / "runs" / f"n{count}-v{number_text(value)}" / f"seed-{seed}")
            for count in counts for value in values for seed in seeds]


# the status in a run folder's run.json ("missing" when there is none); a complete run of
# another length than ITERATIONS is "stale", so changing --iterations never mixes run lengths
def run_status(run: GridRun, iterations: int | None = None) -> str:
    path = run.path / "run.json"
    if not path.is_file():
        return "missing"
    info = read_run_json(path)
    if info["status"] == "complete" and iterations is not None \
            and info.get("iterations", iterations) != iterations:
        return "stale"
    return info["status"]


def simulator_command(binary: Path, base: Path, run: GridRun, iterations: int,
                      extra_settings=(), force=False) -> list[str]:
    command = [str(binary), "-l", str(base),
               "--set", f"gTokenCount={run.token_count}",
               "--set", f"gTokenValue={number_text(run.token_value)}",
               "--set", "gLearningMode=baseline", "--set", "gSeasonLength=0"]
    for setting in extra_settings:
        command += ["--set", setting]
    command += ["--seed", str(run.seed), "--iterations", str(iterations), "--out", str(run.path),
                "--quiet"]
    if force:
        command.append("--force")
    return command


class SimulatorFailure(Exception):
    """The simulator refused its input (exit code 2): every other run would fail alike."""


# runs every grid run that is not complete yet; returns {run: failure message}
def run_missing(runs, binary: Path, base: Path, iterations: int, jobs: int,
                extra_settings=(), log=print) -> dict:
    pending = [run for run in runs if run_status(run, iterations) != "complete"]
    log(f"calibrate: {len(runs) - len(pending)} of {len(runs)} runs already complete; "
        f"running {len(pending)} with {jobs} job(s)")
    failures, refused = {}, threading.Event()
    done = [0]
    lock = threading.Lock()
    processes = set()  # the simulators running now, stopped if the sweep is interrupted

    def execute(run: GridRun):
        if refused.is_set():
            return
        force = run.path.exists()
        run.path.parent.mkdir(parents=True, exist_ok=True)
        command = simulator_command(binary, base, run, iterations, extra_settings, force)
        process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                   text=True)
        with lock:
            processes.add(process)
        _, stderr = process.communicate()
        with lock:
            processes.discard(process)
        if refused.is_set() and process.returncode < 0:
            return  # (stopped by an interruption)
        message = None
        if process.returncode == 2:
            refused.set()
            message = _last_line(stderr) or "bad input (exit code 2)"
            failures[run] = f"refused: {message}"
        elif process.returncode != 0:
            message = _last_line(stderr) or f"exit code {process.returncode}"
            failures[run] = message
        elif run_status(run, iterations) != "complete":
            failures[run] = "the simulator exited 0 but left no complete run.json"
        with lock:
            done[0] += 1
            state = "ok" if run not in failures else f"FAILED: {failures[run]}"
            log(f"calibrate: [{done[0]}/{len(pending)}] n={run.token_count} "
                f"v={number_text(run.token_value)} seed={run.seed}: {state}")

    pool = ThreadPoolExecutor(max_workers=max(1, jobs))
    try:
        list(pool.map(execute, pending))
    except BaseException:
        # interrupted: start nothing more, stop what runs (its folder is rerun on resume)
        refused.set()
        with lock:
            for process in processes:
                process.kill()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown()
    if refused.is_set():
        message = next(m for m in failures.values() if m.startswith("refused: "))
        raise SimulatorFailure(f"{binary} refused the input: {message[len('refused: '):]}")
    return failures


def _last_line(text: str) -> str:
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    return lines[-1] if lines else ""


# mean δE over the lives of one run, from its epochs.csv
def measure_run(run: GridRun, iterations: int) -> RunMeasure:
    status = run_status(run, iterations)
    if status == "stale":
        return RunMeasure(run, status, note=f"not a run of {iterations} iterations; excluded")
    if status != "complete":
        return RunMeasure(run, status, note="not complete; excluded")
    path = run.path / "epochs.csv"
    if not path.is_file():
        return RunMeasure(run, status, note="complete, but epochs.csv missing; excluded")
    epochs = read_epochs(path)
    properties = read_properties(run.path / "config.properties") \
        if (run.path / "config.properties").is_file() else {}
    problem = epoch_rows_problem(epochs, iterations, property_number(properties, "gLogEpoch"))
    if problem:
        return RunMeasure(run, status, note=f"complete, but {problem}; excluded")
    lives = epochs["lives_ended_energy"].fillna(0) + epochs["lives_ended_age"].fillna(0)
    counted = (lives > 0) & epochs["mean_delta_e"].notna()
    total = float(lives[counted].sum())
    if total == 0:
        return RunMeasure(run, status, note="no life ended with a defined mean_delta_e")
    mean = float((epochs["mean_delta_e"][counted] * lives[counted]).sum() / total)
    share = float(epochs["lives_ended_energy"].fillna(0)[counted].sum() / total)
    return RunMeasure(run, status, lives=int(round(total)), mean_delta_e=mean,
                      energy_death_share=share)


# one row per grid point: lives pooled over its complete runs
def summarise(measures: list[RunMeasure]) -> list[dict]:
    points = {}
    for measure in measures:
        key = (measure.run.token_count, measure.run.token_value)
        points.setdefault(key, []).append(measure)
    rows = []
    for (count, value), group in sorted(points.items()):
        valued = [m for m in group if m.mean_delta_e is not None]
        lives = sum(m.lives for m in valued)
        row = {"token_count": count, "token_value": value, "runs_complete":
               sum(m.status == "complete" for m in group), "runs_planned": len(group),
               "lives": lives, "mean_delta_e": None, "sd_of_run_means": None,
               "energy_death_share": None}
        if lives > 0:
            row["mean_delta_e"] = sum(m.mean_delta_e * m.lives for m in valued) / lives
            row["energy_death_share"] = sum(m.energy_death_share * m.lives for m in valued) / lives
            if len(valued) > 1:
                row["sd_of_run_means"] = float(np.std([m.mean_delta_e for m in valued], ddof=1))
        rows.append(row)
    return rows


def write_csv(path: Path, columns, rows: list[dict]):
    import io

    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({key: _cell_text(row.get(key)) for key in columns})
    write_text_atomically(path, text.getvalue())


# empty for undefined, no ".0" on integral numbers
def _cell_text(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return number_text(value)
    return str(value)


def measure_rows(measures: list[RunMeasure]) -> list[dict]:
    return [{"token_count": m.run.token_count, "token_value": m.run.token_value,
             "seed": m.run.seed, "status": m.status, "lives": m.lives,
             "mean_delta_e": m.mean_delta_e, "energy_death_share": m.energy_death_share,
             "note": m.note} for m in measures]


def parse_arguments(argv):
    parser = one_line_parser(argparse.ArgumentParser)(
        prog="calibrate", description="Sweep token count × token value with the mEDEA_rf "
        "Baseline controller and draw mean δE with its δE = 0 contour (MODEL.md §12); "
        "with --roots, find for each count the value where mean δE = 0, with a 95%% interval.")
    parser.add_argument("--counts", default=DEFAULT_COUNTS, help="tokens per type, "
                        f"comma-separated (default {DEFAULT_COUNTS})")
    parser.add_argument("--values", default=DEFAULT_VALUES, help="positive token values, "
                        f"comma-separated (default {DEFAULT_VALUES}); --roots: the coarse "
                        "scan that brackets each root")
    parser.add_argument("--seeds", type=int, default=3, help="runs per grid point (default 3); "
                        "--roots: the seeds the search starts with")
    parser.add_argument("--first-seed", type=int, default=1, help="seeds are first-seed.. "
                        "first-seed+seeds-1 (default 1)")
    parser.add_argument("--iterations", type=int, default=20000,
                        help="iterations per run (default 20000); epochs.csv holds full "
                        "logging epochs only, so use a multiple of gLogEpoch (5000)")
    parser.add_argument("--jobs", type=int, default=1, help="simulator runs at once (default 1)")
    parser.add_argument("--out", type=Path, default=Path("runs/calibration"),
                        help="output folder (default runs/calibration)")
    parser.add_argument("--binary", type=Path, default=REPOSITORY / "build" / "swarmsim",
                        help="the simulator (default build/swarmsim)")
    parser.add_argument("--base", type=Path,
                        default=REPOSITORY / "config" / "gecco2017" / "base.properties",
                        help="base properties file (default config/gecco2017/base.properties)")
    parser.add_argument("--set", dest="settings", action="append", default=[],
                        metavar="KEY=VALUE", help="one more --set for every run (repeatable), "
                        "e.g. gRobotDiameter=5 to find the line under another model")
    parser.add_argument("--plot-only", action="store_true",
                        help="run nothing; read the run folders there are and draw")
    roots = parser.add_argument_group("--roots: the δE = 0 value per count")
    roots.add_argument("--roots", action="store_true", help="find the neutral value of each "
                       "count (writes roots.csv, roots.json and the points on the heat map)")
    roots.add_argument("--tolerance", type=float, default=0.05, help="stop when the 95%% "
                       "interval is within ± this share of the value (default 0.05)")
    # (δE is convex in v, steeply above the line: a line fitted over ±10% put the root at
    # n = 1150 at 474.5, where 5 seeds measured δE = -148; over ±3% at 482.6, δE = -6)
    roots.add_argument("--step", type=float, default=0.03, help="local values at v·(1 ± step) "
                       "around the estimate (default 0.03: the surface is convex, so a wider "
                       "window biases the fitted line's root low)")
    roots.add_argument("--max-seeds", type=int, default=48, help="seeds per local value at "
                       "most (default 48)")
    roots.add_argument("--max-rounds", type=int, default=8, help="local rounds per count at "
                       "most (default 8)")
    arguments = parser.parse_args(argv)
    if arguments.seeds < 1 or arguments.iterations < 1 or arguments.jobs < 1 \
            or arguments.max_seeds < 1 or arguments.max_rounds < 1:
        parser.error("--seeds, --iterations, --jobs, --max-seeds and --max-rounds must be at "
                     "least 1")
    if not (0 < arguments.tolerance < 1 and 0 < arguments.step < 0.5):
        parser.error("--tolerance must be in (0, 1) and --step in (0, 0.5)")
    if arguments.roots and arguments.plot_only:
        parser.error("--roots runs the simulator; it cannot be combined with --plot-only")
    for setting in arguments.settings:
        key, equals, _ = setting.partition("=")
        if not equals or not key.strip():
            parser.error(f"--set {one_line(setting)!r}: expected KEY=VALUE")
    return arguments


SETTINGS_FILE = "settings.json"


# an OUT folder's runs were made with one base file and one list of --set pairs
def check_settings(out_dir: Path, base: Path, settings: list[str]):
    recorded = {"base": str(base.resolve()), "settings": list(settings)}
    path = out_dir / SETTINGS_FILE
    if path.is_file():
        try:
            earlier = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as error:
            raise InputError(f"{path}: unreadable ({error})") from None
        if earlier != recorded:
            raise InputError(f"{out_dir} holds runs made with base {earlier.get('base')} and "
                             f"--set {earlier.get('settings')}, not {recorded['base']} and "
                             f"{recorded['settings']}; use another --out")
        return
    out_dir.mkdir(parents=True, exist_ok=True)
    write_text_atomically(path, json.dumps(recorded, indent=2) + "\n")


def main(argv=None) -> int:
    return run_tool("calibrate", _main, (InputError, SimulatorFailure, UsageError), argv)


def _main(argv) -> int:
    from .calibration_figure import draw_heat_map  # matplotlib only when it is needed
    from .calibration_search import search_roots

    arguments = parse_arguments(argv)
    counts = parse_list(arguments.counts, int, "counts")
    values = parse_list(arguments.values, float, "values")
    if any(v <= 0 for v in values):
        raise InputError("--values: token values must be positive")
    seeds = list(range(arguments.first_seed, arguments.first_seed + arguments.seeds))
    failures = {}
    if not arguments.plot_only:
        for path, what in ((arguments.binary, "simulator binary"),
                           (arguments.base, "base file")):
            if not path.is_file():
                raise InputError(f"{path}: no such {what}")
        check_settings(arguments.out, arguments.base, arguments.settings)
    roots = None
    if arguments.roots:
        roots, failures = search_roots(arguments, counts, values)
        runs = sorted({run for run in _runs_under(arguments.out, counts)},
                      key=lambda r: (r.token_count, r.token_value, r.seed))
    else:
        runs = grid_runs(counts, values, seeds, arguments.out)
        if not arguments.plot_only:
            failures = run_missing(runs, arguments.binary, arguments.base, arguments.iterations,
                                   arguments.jobs, arguments.settings)
    measures = [measure_run(run, arguments.iterations) for run in runs]
    points = summarise(measures)
    arguments.out.mkdir(parents=True, exist_ok=True)
    write_csv(arguments.out / "calibration_runs.csv", RUN_COLUMNS, measure_rows(measures))
    write_csv(arguments.out / "calibration.csv", POINT_COLUMNS, points)
    # (the heat map is the coarse grid; the search's own values are in the roots' fits)
    grid_points = [p for p in points if p["token_value"] in values]
    figures = draw_heat_map(grid_points, arguments.out, roots)
    incomplete = [m for m in measures if m.mean_delta_e is None]
    print(f"calibrate: {len(measures) - len(incomplete)} of {len(measures)} runs measured; "
          f"wrote {arguments.out / 'calibration.csv'} and "
          f"{', '.join(str(path) for path in figures)}")
    for run, message in failures.items():
        print(f"calibrate: failed: {run.path}: {one_line(message)}", file=sys.stderr)
    return 1 if failures else 0


# every run folder of the given counts under OUT/runs (the roots search picks its values)
def _runs_under(out_dir: Path, counts) -> list[GridRun]:
    found = []
    for count in counts:
        for point_dir in (out_dir / "runs").glob(f"n{count}-v*"):
            value = float(point_dir.name.split("-v", 1)[1])
            for seed_dir in point_dir.glob("seed-*"):
                found.append(GridRun(count, value, int(seed_dir.name[5:]), seed_dir))
    return found
