"""The design of a campaign: its factors, their levels, each factor's control level, and the
levels of every experiment, read from the campaign's own description.

The design comes from campaign.json (written by tools/campaign: `design.factors` and each
experiment's `levels`). A campaign folder without one (older campaigns, hand-made folders)
falls back to the GECCO name pattern `<environment>-s<season>-<variant>` (gecco2017.py):
the factors environment, season_length and variant, with control levels scarce, 0 and
baseline. Experiments whose names do
not follow it are outside the design (listed, plotted, not tested).
"""

from dataclasses import dataclass, field

from . import gecco2017

SOURCE_MANIFEST = "campaign.json"
SOURCE_NAMES = "experiment names (GECCO pattern; no design in campaign.json)"


@dataclass(frozen=True)
class Factor:
    """One factor: its levels in the spec's order and the level the others are compared to."""

    name: str
    kind: str  # file (picks the properties file), key (a --set model key), name (from names)
    levels: tuple
    control: object


@dataclass
class Design:
    factors: list[Factor]
    experiments: dict[str, dict]  # experiment name -> {factor name: level}
    source: str
    planned: bool = False  # the experiments are the campaign's plan (campaign.json)
    notes: list[str] = field(default_factory=list)

    def factor(self, name: str) -> Factor | None:
        return next((f for f in self.factors if f.name == name), None)

    @property
    def names(self) -> list[str]:
        return [f.name for f in self.factors]

    # the design factor playing each GECCO role, or None when one of the three is absent
    def gecco_roles(self) -> dict[str, str] | None:
        roles = {}
        for role, names in gecco2017.ROLE_NAMES.items():
            found = [name for name in names if name in self.names]
            if not found:
                return None
            roles[role] = found[0]
        return roles

    # the factors the GECCO tables do not use: compared level by level against their control
    def extra_factors(self) -> list[Factor]:
        used = set((self.gecco_roles() or {}).values())
        return [f for f in self.factors if f.name not in used]


def design_from_manifest(document: dict) -> Design | None:
    """The design tools/campaign recorded, or None when campaign.json has none."""
    declared = document.get("design")
    if not isinstance(declared, dict) or not isinstance(declared.get("factors"), list):
        return None
    factors = [Factor(str(f["name"]), str(f.get("kind", "file")), tuple(f["levels"]),
                      f.get("control", f["levels"][0])) for f in declared["factors"]]
    experiments = {str(e["name"]): dict(e.get("levels", {})) for e in document["experiments"]}
    design = Design(factors, experiments, SOURCE_MANIFEST, planned=True)
    if design.gecco_roles() is None:
        _add_roles_from_names(design)
    return design


def design_from_names(names, planned: bool = False) -> Design:
    """The fallback: the GECCO factors parsed from the experiment names."""
    design = Design([], {name: {} for name in names}, SOURCE_NAMES, planned=planned)
    _add_roles_from_names(design)
    return design


# environment, season and variant from the names' stems (the part before the first '.',
# where tools/campaign puts key levels), when every experiment's stem follows the pattern
def _add_roles_from_names(design: Design):
    parsed = {name: gecco2017.parse_experiment_name(name.split(".", 1)[0])
              for name in design.experiments}
    matching = {name: f for name, f in parsed.items() if f is not None}
    if not matching or (design.source == SOURCE_MANIFEST and len(matching) < len(parsed)):
        return
    for role, control, order in (("environment", "scarce", gecco2017.environment_levels),
                                 ("season_length", 0, gecco2017.season_length_levels),
                                 ("variant", "baseline", gecco2017.variant_levels)):
        attribute = role
        present = {getattr(f, attribute) for f in matching.values()}
        levels = tuple(level for level in order(present) if level in present)
        design.factors.append(Factor(role, "name", levels,
                                     control if control in levels else levels[0]))
        for name, factors in matching.items():
            design.experiments[name][role] = getattr(factors, attribute)
    # (a spec's list of files was a factor `file`; the three roles now say what it did)
    design.factors = [f for f in design.factors if not (f.name == "file" and f.kind == "file")]
