"""The GECCO 2017 study (MODEL.md §10): its three factors, their canonical levels and
labels, its environments' token counts and values, and its experiment names.

The generic design of any campaign (factors declared in its spec) is design.py; this module
is what the GECCO tables and figures (tables.py, figures.py) know about the study.
"""

from dataclasses import dataclass
import re

# the canonical levels, in the order the tables use
ENVIRONMENTS = ("scarce", "balanced", "abundant")
SEASON_LENGTHS = (0, 5000, 15000)
VARIANTS = ("baseline", "il", "evo", "evo_il")

VARIANT_LABELS = {"baseline": "Baseline", "il": "IL", "evo": "EVO", "evo_il": "EVO+IL"}
# token count per type and positive token value of each study environment
ENVIRONMENT_TOKENS = {"scarce": (300, 1150), "balanced": (625, 625), "abundant": (1150, 425)}

# the design factors that play the study's three roles, by the names a spec gives them
ROLE_NAMES = {"environment": ("environment",), "season_length": ("season", "season_length"),
              "variant": ("variant",)}

# <environment>-s<season length>-<variant>; the environment may be a new one
EXPERIMENT_NAME = re.compile(
    r"^(?P<environment>[A-Za-z0-9_]+)-s(?P<season_length>\d+)-(?P<variant>baseline|il|evo|evo_il)$")
EXPERIMENT_NAME_FORM = "<environment>-s<season length>-<baseline|il|evo|evo_il>"


@dataclass(frozen=True, order=True)
class Factors:
    """The three factors of one experiment."""

    environment: str
    season_length: int
    variant: str


# the factors of an experiment name, or None when the name does not follow the pattern
def parse_experiment_name(name: str) -> Factors | None:
    match = EXPERIMENT_NAME.match(name)
    if not match:
        return None
    return Factors(match["environment"], int(match["season_length"]), match["variant"])


def experiment_name(factors: Factors) -> str:
    return f"{factors.environment}-s{factors.season_length}-{factors.variant}"


def variant_label(variant: str) -> str:
    return VARIANT_LABELS.get(variant, variant)


def season_label(season_length: int) -> str:
    return "static" if season_length == 0 else f"S={season_length}"


# the canonical levels first, then any others present, sorted
def environment_levels(present) -> list[str]:
    return list(ENVIRONMENTS) + sorted(set(present) - set(ENVIRONMENTS))


def season_length_levels(present) -> list[int]:
    return sorted(set(SEASON_LENGTHS) | set(present))


def variant_levels(present) -> list[str]:
    return list(VARIANTS) + sorted(set(present) - set(VARIANTS))
