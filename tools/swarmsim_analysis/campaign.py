"""A campaign folder: <campaign>/<experiment>/seed-<n>/ run folders, loaded and checked.

Only runs whose run.json says "complete" and whose logs are all there, whole (epochs.csv
holds iterations / gLogEpoch rows, epochs 1..N), are used; every other run is kept in the list
with the reason it is excluded, so the report can name it. The design (factors, levels,
controls) is the campaign's own (design.py).
"""

import dataclasses
from dataclasses import dataclass, field
import json
from pathlib import Path
import re

import pandas as pd

from .design import SOURCE_NAMES, Design, design_from_manifest, design_from_names
from .gecco2017 import (ENVIRONMENT_TOKENS, EXPERIMENT_NAME_FORM, Factors, environment_levels,
                        season_length_levels, variant_levels)
from .logs import (EPOCH_COLUMNS, InputError, epoch_rows_problem, property_number, read_epochs,
                   read_properties, read_run_json, read_seasons, season_end_ratio)

SEED_FOLDER = re.compile(r"^seed-(\d+)$")
END_VALUE_KEY = "end_total_token_ratio"


@dataclass
class Run:
    """One run folder and what the analysis could read from it."""

    experiment: str
    factors: Factors | None  # the GECCO roles' levels, when the design has them
    seed: int
    path: Path
    status: str  # complete, running, failed, or "missing" when there is no run.json
    exclusion: str | None = None  # why the run is left out; None when it is used
    end_value: float | None = None  # None: undefined (nothing collected at the end)
    error: str | None = None
    info: dict = field(default_factory=dict)
    properties: dict = field(default_factory=dict)
    epochs: pd.DataFrame | None = None
    seasons: pd.DataFrame | None = None
    levels: dict = field(default_factory=dict)  # {design factor: level}
    season_end_value: float | None = None  # the ratio of the last complete season

    @property
    def included(self) -> bool:
        return self.exclusion is None

    @property
    def has_end_value(self) -> bool:
        return self.included and self.end_value is not None


@dataclass
class Campaign:
    """All run folders of a campaign, and notes on anything unusual found while reading."""

    path: Path
    runs: list[Run]
    notes: list[str]
    design: Design
    # the experiments the campaign was run with (its campaign.json), None without one: the
    # design is then the study's (MODEL.md §10) plus what the folder holds
    planned: list[str] | None = None
    planned_seeds: list[int] | None = None  # and its seeds
    slice_levels: dict = field(default_factory=dict)  # a slice: the extra factors' levels

    # experiment names in design order (each factor's levels in order), then the others
    def experiments(self) -> list[str]:
        names = {run.experiment for run in self.runs}
        factors = self.design.factors
        ordered = {f.name: self._ordered_levels(f.name) for f in factors}

        def key(name):
            levels = self.design.experiments.get(name, {})
            if not factors or any(f.name not in levels for f in factors):
                return (1, (), name)
            return (0, tuple(_index(ordered[f.name], levels[f.name]) for f in factors), name)
        return sorted(names, key=key)

    def runs_of(self, experiment: str) -> list[Run]:
        return [run for run in self.runs if run.experiment == experiment]

    # the levels of one GECCO role that appear in the campaign
    def present(self, factor: str) -> set:
        return {getattr(run.factors, factor) for run in self.runs if run.factors is not None}

    # the levels of a GECCO role (environment, season_length, variant) in table order
    def levels(self, factor: str) -> list:
        roles = self.design.gecco_roles() or {}
        return self._ordered_levels(roles.get(factor, factor))

    def _ordered_levels(self, name: str) -> list:
        declared = self.design.factor(name)
        role = next((r for r, n in (self.design.gecco_roles() or {}).items() if n == name), None)
        if self.design.source == SOURCE_NAMES and role is not None:
            # no declared design: the study's levels plus those present (or planned)
            choose = {"environment": environment_levels, "season_length": season_length_levels,
                      "variant": variant_levels}[role]
            levels = choose(self.present(role))
            if self.planned is None:
                return levels
            wanted = {getattr(f, role) for f in map(_gecco_factors_of_name, self.planned)
                      if f is not None} | self.present(role)
            return [level for level in levels + sorted(wanted - set(levels), key=str)
                    if level in wanted]
        return list(declared.levels) if declared is not None else []

    # the runs of one combination of the extra factors' levels, as a campaign of its own
    def sliced(self, levels: dict) -> "Campaign":
        runs = [run for run in self.runs
                if all(run.levels.get(name) == level for name, level in levels.items())]
        return dataclasses.replace(self, runs=runs, slice_levels=dict(levels))

    # the end values of the used runs whose levels include LEVELS
    def end_values_where(self, levels: dict) -> list[float] | None:
        runs = [run for run in self.runs
                if all(run.levels.get(name) == level for name, level in levels.items())]
        if not runs:
            return None
        return [run.end_value for run in runs if run.has_end_value]

    # the end window of the runs (gEndWindow of their config.properties; None: not recorded)
    def end_windows(self) -> list[int]:
        found = set()
        for run in self.runs:
            value = (run.properties or {}).get("gEndWindow") if run.included else None
            if value is not None:
                try:
                    found.add(int(float(value)))
                except ValueError:
                    pass
        return sorted(found)

    # "the final 10,000 iterations", as the runs' gEndWindow says
    def end_window_text(self) -> str:
        windows = self.end_windows()
        if len(windows) == 1:
            return f"the final {windows[0]:,} iterations"
        if not windows:
            return "the final gEndWindow iterations"
        return (f"the final gEndWindow iterations ({windows[0]:,} to {windows[-1]:,}: "
                "it varies between runs)")

    # the end values of the used runs of one experiment (None: no such experiment)
    def end_values(self, factors: Factors) -> list[float] | None:
        runs = [run for run in self.runs if run.factors == factors]
        if not runs:
            return None
        return [run.end_value for run in runs if run.has_end_value]

    def factorial_runs(self) -> list[Run]:
        return [run for run in self.runs if run.factors is not None]


# every run folder under PATH; SKIP lists folders (such as the output folder) to pass over
def load_campaign(path: Path, skip=()) -> Campaign:
    path = Path(path)
    if not path.is_dir():
        raise InputError(f"{path}: not a folder" if path.exists() else f"{path}: no such folder")
    skip = {Path(folder).resolve() for folder in skip}
    document = _manifest(path)
    planned = [str(e["name"]) for e in document["experiments"]] if document else None
    planned_seeds = [int(seed) for seed in document["seeds"]] if document else None
    folders, stray = [], []
    for experiment_dir in sorted(p for p in path.iterdir() if p.is_dir()):
        if experiment_dir.resolve() in skip or experiment_dir.name.startswith("."):
            continue
        seed_dirs = sorted((d for d in experiment_dir.iterdir()
                            if d.is_dir() and SEED_FOLDER.match(d.name)),
                           key=lambda d: int(SEED_FOLDER.match(d.name)[1]))
        if seed_dirs:
            folders.append((experiment_dir.name, seed_dirs))
        else:
            stray.append(f"folder '{experiment_dir.name}' holds no seed-<n> run folders; "
                         "ignored")
    if not folders:
        raise InputError(f"{path}: not a campaign folder: no <experiment>/seed-<n>/ run folders")
    # the design: the campaign's own, else the GECCO names' (design.py)
    design = design_from_manifest(document) if document else None
    if design is None:
        design = design_from_names(sorted(set(planned or []) | {n for n, _ in folders}),
                                   planned=planned is not None)
    roles = design.gecco_roles()
    runs, notes = [], stray
    for name, seed_dirs in folders:
        levels = design.experiments.get(name, {})
        complete = bool(design.factors) and all(f.name in levels for f in design.factors)
        factors = Factors(levels[roles["environment"]], int(levels[roles["season_length"]]),
                          levels[roles["variant"]]) if roles and complete else None
        if not complete:
            notes.append(f"experiment '{name}' is {_design_form(design)}: it is listed in results.csv and the box "
                         "plots but left out of the tables and the p − n figures")
        for seed_dir in seed_dirs:
            run = load_run(name, factors, seed_dir, notes)
            run.levels = dict(levels) if complete else {}
            # a run of a seed the campaign does not (or no longer) declare: listed, not used
            if planned_seeds is not None and run.seed not in planned_seeds and run.included:
                run.exclusion = (f"seed {run.seed} is not among the seeds campaign.json "
                                 "declares")
            runs.append(run)
    if design.source == SOURCE_NAMES:
        notes.extend(_configuration_notes(runs))
    return Campaign(path=path, runs=runs, notes=notes, design=design, planned=planned,
                    planned_seeds=planned_seeds)


def _design_form(design: Design) -> str:
    if design.source == SOURCE_NAMES:
        return f"not named {EXPERIMENT_NAME_FORM}"
    return "not an experiment of its campaign.json"


def _index(levels: list, level) -> int:
    return levels.index(level) if level in levels else len(levels)


def _gecco_factors_of_name(name: str):
    from .gecco2017 import parse_experiment_name

    return parse_experiment_name(name.split(".", 1)[0])


# the campaign.json tools/campaign wrote into PATH, or None
def _manifest(path: Path) -> dict | None:
    manifest = path / "campaign.json"
    if not manifest.is_file():
        return None
    try:
        document = json.loads(manifest.read_text(encoding="utf-8"))
        [str(e["name"]) for e in document["experiments"]]
        [int(seed) for seed in document["seeds"]]
        return document
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError,
            ValueError) as error:
        raise InputError(f"{manifest}: not a campaign.json of tools/campaign ({error})") from None


# one run folder; NOTES collects anything odd that does not exclude the run
def load_run(experiment: str, factors: Factors | None, seed_dir: Path, notes: list) -> Run:
    seed = int(SEED_FOLDER.match(seed_dir.name)[1])
    run_json = seed_dir / "run.json"
    if not run_json.is_file():
        return Run(experiment, factors, seed, seed_dir, "missing",
                   exclusion="no run.json (not started, or killed before writing it)")
    info = read_run_json(run_json)
    run = Run(experiment, factors, seed, seed_dir, info["status"], info=info,
              error=info.get("error"))
    if info.get("seed") is not None and info.get("seed") != seed:
        notes.append(f"{experiment}/{seed_dir.name}: run.json says seed {info.get('seed')}")
    # only complete runs with all their logs are used
    if run.status == "running":
        run.exclusion = "still running"
        return run
    if run.status == "failed":
        run.exclusion = f"failed: {run.error or 'no error message'}"
        return run
    if (seed_dir / "config.properties").is_file():
        run.properties = read_properties(seed_dir / "config.properties")
    # a run shorter than one logging epoch has no epoch row, hence no epochs.csv
    iterations = info.get("iterations")
    log_epoch = property_number(run.properties, "gLogEpoch")
    no_epoch_expected = isinstance(iterations, (int, float)) and log_epoch is not None \
        and iterations < log_epoch
    missing = [name for name in ("epochs.csv", "seasons.csv") if not (seed_dir / name).is_file()
               and not (name == "epochs.csv" and no_epoch_expected)]
    if missing:
        run.exclusion = f"complete, but {' and '.join(missing)} missing"
        return run
    if END_VALUE_KEY not in info["results"]:
        run.exclusion = f"complete, but run.json has no results.{END_VALUE_KEY}"
        return run
    run.end_value = info["results"][END_VALUE_KEY]
    if (seed_dir / "epochs.csv").is_file():
        run.epochs = read_epochs(seed_dir / "epochs.csv")
    else:
        run.epochs = pd.DataFrame(columns=list(EPOCH_COLUMNS), dtype=float)
        notes.append(f"{experiment}/{seed_dir.name}: {iterations:g} iterations are less than "
                     f"one logging epoch ({log_epoch:g}), so it has no epochs.csv rows")
    problem = epoch_rows_problem(run.epochs, iterations, log_epoch)
    if problem:
        run.exclusion = f"complete, but {problem}"
        run.end_value = None
        return run
    run.seasons = read_seasons(seed_dir / "seasons.csv")
    run.season_end_value = season_end_ratio(run.seasons,
                                            property_number(run.properties, "gSeasonLength"))
    return run


# the resolved configuration should match the experiment name
def _configuration_notes(runs: list[Run]) -> list[str]:
    notes = set()
    for run in runs:
        if run.factors is None or not run.properties:
            continue
        expected = {"gSeasonLength": run.factors.season_length}
        if run.factors.environment in ENVIRONMENT_TOKENS:
            count, value = ENVIRONMENT_TOKENS[run.factors.environment]
            expected.update(gTokenCount=count, gTokenValue=value)
        for key, wanted in expected.items():
            found = property_number(run.properties, key)
            if found is not None and found != wanted:
                notes.add(f"{run.experiment}: config.properties has {key} = {found:g}, "
                          f"the name implies {wanted}")
        mode = run.properties.get("gLearningMode")
        if mode is not None and mode != run.factors.variant:
            notes.add(f"{run.experiment}: config.properties has gLearningMode = {mode}")
    return sorted(notes)
