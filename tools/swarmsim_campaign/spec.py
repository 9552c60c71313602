"""Campaign description: parse a TOML spec, validate it, resolve it into runs.

A spec names the experiments (properties files, listed or built from a
product of factors), the seeds, the iteration count, the --set overrides and
the default campaign folder. Relative paths in the spec are taken from its
project root: `root` (relative to the spec file), by default the spec's folder.
"""

from __future__ import annotations

import dataclasses
import hashlib
import re
import tomllib
from pathlib import Path

from .design import (SET_BY_CAMPAIGN, check_control, check_factors, combinations,
                     design_document, key_suffix, level_text, pattern_placeholders)


class SpecError(Exception):
    """A campaign spec that cannot be used; the message says why."""


# the fields each table of a spec may hold
CAMPAIGN_FIELDS = {"name", "root", "dir", "binary", "iterations", "seeds", "overrides"}
EXPERIMENT_FIELDS = {"files", "pattern", "factors", "control"}
TOP_LEVEL_FIELDS = {"campaign", "experiments"}
SEED_RANGE_FIELDS = {"first", "last"}
DEFAULT_BINARY = "build/swarmsim"
MISSING_FILES_SHOWN = 3
# a campaign of more runs than this is refused at once (a typo such as last = 100000000
# would otherwise fill memory with run records before anything starts)
MAX_SEEDS = 100_000
MAX_RUNS = 1_000_000


@dataclasses.dataclass(frozen=True)
class Experiment:
    """One properties file with the key factors' settings, named by its file stem and the
    keys' levels (`balanced-s0-il.gLearningValue=step`)."""

    name: str
    properties: Path
    properties_sha256: str
    settings: tuple[tuple[str, str], ...] = ()  # --set KEY=VALUE of its key factors
    levels: tuple[tuple[str, object], ...] = ()  # (factor, level) of every factor


@dataclasses.dataclass(frozen=True)
class Run:
    """One (experiment, seed) pair and the folder its swarmsim process writes."""

    experiment: Experiment
    seed: int
    run_dir: Path

    @property
    def label(self) -> str:
        return f"{self.experiment.name} seed {self.seed}"


@dataclasses.dataclass(frozen=True)
class CampaignSpec:
    """A validated spec with every path made absolute."""

    spec_path: Path
    name: str
    root: Path
    campaign_dir: Path
    binary: Path
    iterations: int
    seeds: tuple[int, ...]
    overrides: tuple[tuple[str, str], ...]
    experiments: tuple[Experiment, ...]
    design: dict = dataclasses.field(default_factory=dict, compare=False)

    def runs(self) -> list[Run]:
        """Every run of the campaign, experiment-major, seeds ascending."""
        return [
            Run(experiment, seed, run_dir_of(self.campaign_dir, experiment.name, seed))
            for experiment in self.experiments
            for seed in self.seeds
        ]

    def experiment_command(self, experiment: Experiment, seed: int) -> list[str]:
        """swarmsim on one experiment with the overrides, the seed and the iterations (what
        a run adds after it says where and how)."""
        command = [str(self.binary), "-l", str(experiment.properties)]
        for key, value in self.overrides + experiment.settings:
            command += ["--set", f"{key}={value}"]
        return command + ["--seed", str(seed), "--iterations", str(self.iterations)]

    def swarmsim_command(self, run: Run) -> list[str]:
        """The argv that runs one run (its run dir must be absent or cleared)."""
        return self.experiment_command(run.experiment, run.seed) + [
            "--out", str(run.run_dir), "--force", "--quiet"]

    def with_campaign_dir(self, campaign_dir: Path) -> "CampaignSpec":
        return dataclasses.replace(self, campaign_dir=campaign_dir.resolve())

    def with_binary(self, binary: Path) -> "CampaignSpec":
        return dataclasses.replace(self, binary=binary.resolve())


def run_dir_of(campaign_dir: Path, experiment_name: str, seed: int) -> Path:
    return campaign_dir / experiment_name / f"seed-{seed}"


# ---- loading -------------------------------------------------------------

def load_spec(spec_path: str | Path) -> CampaignSpec:
    """Reads and validates a spec file; raises SpecError listing every problem."""
    spec_path = Path(spec_path).resolve()
    try:
        with open(spec_path, "rb") as spec_file:
            document = tomllib.load(spec_file)
    except FileNotFoundError:
        raise SpecError(f"{spec_path}: no such spec file") from None
    except tomllib.TOMLDecodeError as error:
        raise SpecError(f"{spec_path}: not valid TOML: {error}") from None
    problems: list[str] = []
    spec = _resolve(spec_path, document, problems)
    if problems:
        raise SpecError(f"{spec_path}: invalid campaign spec: " + "; ".join(problems))
    assert spec is not None
    return spec


def _resolve(spec_path: Path, document: dict, problems: list[str]) -> CampaignSpec | None:
    _reject_unknown(document, TOP_LEVEL_FIELDS, "", problems)
    campaign = _table(document, "campaign", problems, required=True)
    experiments_table = _table(document, "experiments", problems, required=True)
    _reject_unknown(campaign, CAMPAIGN_FIELDS, "campaign.", problems)
    _reject_unknown(experiments_table, EXPERIMENT_FIELDS, "experiments.", problems)

    # scalar settings
    name = _string(campaign, "name", problems, default=spec_path.stem)
    root = (spec_path.parent / _string(campaign, "root", problems, default=".")).resolve()
    campaign_dir = root / _string(campaign, "dir", problems, default=f"runs/{name}")
    binary = root / _string(campaign, "binary", problems, default=DEFAULT_BINARY)
    iterations = _positive_int(campaign, "iterations", problems)
    seeds = _seeds(campaign.get("seeds", {"first": 1, "last": 30}), problems)
    overrides = _overrides(campaign.get("overrides", {}), problems)

    # experiments: the properties files (each checked to exist) times the key factors
    planned = _planned_experiments(experiments_table, problems)
    if planned is None:
        return None
    design, entries = planned
    properties_files = list(dict.fromkeys(path for path, _, _ in entries))
    missing = [path for path in properties_files if not (root / path).is_file()]
    if missing:
        problems += _levels_without_files(design, entries, set(missing))
        shown = ", ".join(str(root / path) for path in missing[:MISSING_FILES_SHOWN])
        more = f" and {len(missing) - MISSING_FILES_SHOWN} more" \
            if len(missing) > MISSING_FILES_SHOWN else ""
        problems.append(f"{len(missing)} experiment file(s) missing (of "
                        f"{len(properties_files)}): {shown}{more}")
    names = [name for _, name, _ in entries]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        problems.append("experiment names (file stems) repeat: " + ", ".join(duplicates))
    if seeds and len(entries) * len(seeds) > MAX_RUNS:
        problems.append(f"{len(entries)} experiments x {len(seeds)} seeds = "
                        f"{len(entries) * len(seeds):,} runs, more than the {MAX_RUNS:,} a "
                        "campaign may hold")
    if problems:
        return None
    hashes = {path: _sha256(root / path) for path in properties_files}
    key_factors = [f["name"] for f in design["factors"] if f["kind"] == "key"]
    experiments = tuple(
        Experiment(name, (root / path).resolve(), hashes[path],
                   tuple((key, level_text(levels[key])) for key in key_factors),
                   tuple(levels.items()))
        for path, name, levels in entries)
    return CampaignSpec(spec_path, name, root, campaign_dir.resolve(), binary, iterations,
                        seeds, overrides, experiments, design)


def _levels_without_files(design: dict, entries, missing: set[str]) -> list[str]:
    """`factor variant: level 'evo_ill' has no file` for each level all of whose files are
    missing (a misspelled level, the usual cause)."""
    found = []
    for factor in design["factors"]:
        if factor["kind"] != "file":
            continue
        for level in factor["levels"]:
            paths = {path for path, _, levels in entries if levels.get(factor["name"]) == level}
            if paths and paths <= missing:
                found.append(f"experiments.factors.{factor['name']}: level "
                             f"{level_text(level)!r} has no experiment file")
    return found


def _planned_experiments(table: dict, problems: list[str]):
    """The design and one (properties path, experiment name, levels) per experiment, from
    `files = [...]` or `pattern`, times the product of the key factors' levels."""
    has_files, has_pattern = "files" in table, "pattern" in table
    if has_files == has_pattern:
        problems.append("experiments: give exactly one of `files` or `pattern` (with `factors`)")
        return None
    pattern = table.get("pattern")
    if has_pattern and not isinstance(pattern, str):
        problems.append("experiments.pattern: must be a string")
        return None
    factors = check_factors(table.get("factors"), pattern, problems)
    if has_pattern and not factors:
        problems.append("experiments.factors: a table of factor = [levels] is required with "
                        "pattern")
    files = table.get("files")
    if has_files and not (isinstance(files, list) and files
                          and all(isinstance(f, str) and f for f in files)):
        problems.append("experiments.files: must be a non-empty list of paths")
    if problems:
        return None
    if has_files:
        # the files are a factor of their own, levelled by their stems
        stems = [Path(path).stem for path in files]
        factors = {"file": stems, **factors} if len(files) > 1 else factors
    control = check_control(table.get("control"), factors, problems)
    if problems:
        return None
    placeholders = pattern_placeholders(pattern) if has_pattern else {"file"}
    key_factors = [name for name in factors if name not in placeholders]
    entries = []
    for levels in combinations(factors):
        if has_pattern:
            path = pattern.format(**{name: levels[name] for name in placeholders})
        else:
            path = files[stems.index(levels["file"])] if "file" in levels else files[0]
        entries.append((path, Path(path).stem + key_suffix(levels, key_factors), levels))
    return design_document(factors, control, placeholders), entries


def _seeds(value, problems: list[str]) -> tuple[int, ...]:
    """`seeds = [1, 2, 5]` or `seeds = {first = 1, last = 30}`."""
    if isinstance(value, dict):
        _reject_unknown(value, SEED_RANGE_FIELDS, "campaign.seeds.", problems)
        first, last = value.get("first"), value.get("last")
        if not (_is_int(first) and _is_int(last) and 0 <= first <= last):
            problems.append("campaign.seeds: {first, last} must be integers with 0 <= first <= last")
            return ()
        if last - first + 1 > MAX_SEEDS:
            problems.append(f"campaign.seeds: {{first = {first}, last = {last}}} is "
                            f"{last - first + 1:,} seeds, more than the {MAX_SEEDS:,} a "
                            "campaign may hold")
            return ()
        return tuple(range(first, last + 1))
    if isinstance(value, list) and value and all(_is_int(s) and s >= 0 for s in value):
        if len(value) > MAX_SEEDS:
            problems.append(f"campaign.seeds: {len(value):,} seeds, more than the "
                            f"{MAX_SEEDS:,} a campaign may hold")
            return ()
        if len(set(value)) != len(value):
            problems.append("campaign.seeds: a seed is listed twice")
        return tuple(value)
    problems.append("campaign.seeds: must be a non-empty list of integers >= 0 or {first, last}")
    return ()


def _overrides(value, problems: list[str]) -> tuple[tuple[str, str], ...]:
    """A table KEY = value, each passed as --set KEY=VALUE (booleans as true/false)."""
    if not isinstance(value, dict):
        problems.append("campaign.overrides: must be a table of key = value")
        return ()
    pairs = []
    for key, setting in value.items():
        if key in SET_BY_CAMPAIGN:
            problems.append(f"campaign.overrides.{key}: set by {SET_BY_CAMPAIGN[key]} "
                            "(every run passes it, so an override would never apply)")
            continue
        if isinstance(setting, bool):
            pairs.append((key, "true" if setting else "false"))
        elif isinstance(setting, (str, int, float)):
            pairs.append((key, str(setting)))
        else:
            problems.append(f"campaign.overrides.{key}: must be a string, number or boolean")
    return tuple(pairs)


# ---- small field readers -------------------------------------------------

def _reject_unknown(table: dict, known: set[str], prefix: str, problems: list[str]) -> None:
    for field in sorted(set(table) - known):
        problems.append(f"unknown field `{prefix}{field}` (known: {', '.join(sorted(known))})")


def _table(document: dict, field: str, problems: list[str], required: bool) -> dict:
    value = document.get(field)
    if value is None:
        if required:
            problems.append(f"missing table [{field}]")
        return {}
    if not isinstance(value, dict):
        problems.append(f"`{field}` must be a table")
        return {}
    return value


def _string(table: dict, field: str, problems: list[str], default: str) -> str:
    value = table.get(field, default)
    if not isinstance(value, str) or not value:
        problems.append(f"campaign.{field}: must be a non-empty string")
        return default
    return value


def _positive_int(table: dict, field: str, problems: list[str]) -> int:
    value = table.get(field)
    if not (_is_int(value) and value > 0):
        problems.append(f"campaign.{field}: a positive integer is required")
        return 1
    return value


def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


# a properties file includes another with a line `import(relative/path.properties)`
IMPORT_LINE = re.compile(rb"^\s*import\((?P<path>[^)]+)\)\s*$", re.MULTILINE)


def _sha256(path: Path) -> str:
    """sha256 over a properties file and, recursively, the files it imports."""
    digest = hashlib.sha256()
    _hash_with_imports(path.resolve(), digest, seen=set())
    return digest.hexdigest()


def _hash_with_imports(path: Path, digest, seen: set[Path]) -> None:
    if path in seen:
        return
    seen.add(path)
    try:
        content = path.read_bytes()
    except OSError:
        digest.update(b"missing:" + str(path).encode())
        return
    digest.update(content)
    for match in IMPORT_LINE.finditer(content):
        imported = match.group("path").decode(errors="replace").strip()
        _hash_with_imports((path.parent / imported).resolve(), digest, seen)
