"""The experimental design of a spec: its factors, their levels, a control level per factor.

A factor of `[experiments.factors]` is either a placeholder of `pattern` (its level picks the
properties file) or a model key (a name like `gLearningValue`: its level becomes
`--set KEY=VALUE` for the experiment). Every experiment is one combination of the levels:
the pattern's file, then the keys' levels, named `<file stem>.<key>=<value>...`.
`[experiments.control]` names each factor's control level, the one the analysis compares
the others against (default: the factor's first level).
"""

from __future__ import annotations

import itertools
import re
import string

# a model key as the simulator spells them (Roborobo's names: gMaxIt, gLearningValue)
MODEL_KEY = re.compile(r"^g[A-Z][A-Za-z0-9_]*$")
# a key factor's level goes into folder names and job scripts: kept to these characters
LEVEL_TEXT = re.compile(r"^[A-Za-z0-9_.+-]+$")
# keys every run's command line sets from the spec (--iterations, --seed), not overridable
SET_BY_CAMPAIGN = {"gMaxIt": "campaign.iterations", "gRandomSeed": "campaign.seeds"}


def level_text(level) -> str:
    """A level as the simulator's --set reads it (booleans as true/false)."""
    if isinstance(level, bool):
        return "true" if level else "false"
    return str(level)


def pattern_placeholders(pattern: str) -> set[str]:
    return {field for _, field, _, _ in string.Formatter().parse(pattern) if field}


def check_factors(factors, pattern: str | None, problems: list[str]) -> dict[str, list]:
    """The factors table checked: each a non-empty list of distinct strings or numbers; the
    pattern's placeholders all present; every other factor a model key."""
    if factors is None:
        factors = {}
    if not isinstance(factors, dict):
        problems.append("experiments.factors: must be a table of factor = [levels]")
        return {}
    checked = {}
    placeholders = pattern_placeholders(pattern) if isinstance(pattern, str) else set()
    for name, levels in factors.items():
        where = f"experiments.factors.{name}"
        if not (isinstance(levels, list) and levels and all(
                isinstance(v, (str, int, float)) and not isinstance(v, bool) for v in levels)):
            problems.append(f"{where}: must be a non-empty list of strings or numbers")
            continue
        if len(set(map(level_text, levels))) != len(levels):
            problems.append(f"{where}: a level is listed twice")
            continue
        if name not in placeholders:
            if not MODEL_KEY.match(name):
                problems.append(f"{where}: neither a placeholder of experiments.pattern nor a "
                                "model key (g followed by a capital, e.g. gLearningValue)")
                continue
            if name in SET_BY_CAMPAIGN:
                problems.append(f"{where}: set by {SET_BY_CAMPAIGN[name]}, cannot be a factor")
                continue
            bad = [v for v in levels if not LEVEL_TEXT.match(level_text(v))]
            if bad:
                problems.append(f"{where}: level {level_text(bad[0])!r} may hold only letters, "
                                "digits and _ . + - (it names the experiment's folder)")
                continue
        checked[name] = levels
    missing = sorted(placeholders - set(factors))
    if missing:
        problems.append(f"experiments.pattern: placeholder(s) {', '.join(missing)} have no "
                        "factor in [experiments.factors]")
    return checked


def check_control(control, factors: dict[str, list], problems: list[str]) -> dict[str, object]:
    """Each factor's control level: the declared one (a level of that factor), else the first."""
    if control is None:
        control = {}
    if not isinstance(control, dict):
        problems.append("experiments.control: must be a table of factor = level")
        return {}
    chosen = {}
    for name, level in control.items():
        if name not in factors:
            problems.append(f"experiments.control.{name}: not a factor of [experiments.factors]")
        elif level_text(level) not in map(level_text, factors[name]):
            problems.append(f"experiments.control.{name}: {level_text(level)!r} is not one of "
                            f"its levels ({', '.join(map(level_text, factors[name]))})")
        else:
            chosen[name] = next(v for v in factors[name] if level_text(v) == level_text(level))
    return {name: chosen.get(name, levels[0]) for name, levels in factors.items()}


def combinations(factors: dict[str, list]) -> list[dict]:
    """Every combination of the levels, in the order of the factors' lists."""
    names = list(factors)
    return [dict(zip(names, combination))
            for combination in itertools.product(*(factors[name] for name in names))]


def key_suffix(levels: dict, key_factors: list[str]) -> str:
    """`.gLearningValue=step` for the key factors' levels of one experiment."""
    return "".join(f".{key}={level_text(levels[key])}" for key in key_factors)


def design_document(factors: dict[str, list], control: dict, file_factors: set[str]) -> dict:
    """The design as campaign.json records it (the analysis reads it from there); FILE_FACTORS
    are those that pick the properties file (the pattern's placeholders, or `file`)."""
    placeholders = file_factors
    return {"factors": [{"name": name, "kind": "file" if name in placeholders else "key",
                         "levels": levels, "control": control[name]}
                        for name, levels in factors.items()]}
