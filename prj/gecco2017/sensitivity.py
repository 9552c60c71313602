#!/usr/bin/python3
"""The sensitivity study: each reading the paper leaves open, its alternative against the default.

Every alternative is one campaign of all 36 experiments, 10 seeds, 200,000 iterations, named
sensitivity-<name>. One whose alternative changes the energy balance gets its own environments
first, the paper's token counts with the values on the neutral line found again under it,
where such a line exists (else it runs in the calibrated environments: see ALTERNATIVES).

  prj/gecco2017/sensitivity.py specs            write prj/gecco2017/campaigns/sensitivity-*.toml
  prj/gecco2017/sensitivity.py calibrate NAME [BINARY]
                                                find NAME's neutral line (runs/calibration-NAME)
                                                and write config/gecco2017-sensitivity/NAME/
  prj/gecco2017/sensitivity.py list             the alternatives, one a line

Run from the repository root. docs/MODEL.md §13 gives the paper's sentence behind each reading.
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CAMPAIGNS = ROOT / "prj" / "gecco2017" / "campaigns"
SEEDS = 10
ITERATIONS = 200000
# the neutral-line search: as for config/gecco2017-calibrated/ (prj/gecco2017/README.md), but
# to ±2% (it took ±1%): a model with small robots or costly messages has noisier lives, and
# 64 seeds did not always bring the interval within ±1% (the issue asks for ±5%)
ROOT_SEARCH = ["--roots", "--counts", "300,625,1150", "--values", "300,425,550,700,900,1150",
               "--seeds", "8", "--tolerance", "0.02", "--step", "0.03", "--max-seeds", "64",
               "--jobs", "2"]
# the coarse scan of an alternative whose line lies outside 300..1150
COARSE_VALUES = {"gCommunicationCost-every-neighbour": "300,1150,2000,4000,8000,16000"}
# where each alternative's search is kept (its config set names it as the source)
CALIBRATION = ROOT / "prj" / "gecco2017" / "calibration"

# name: (the --set pairs, whether it runs on a neutral line of its own: it moves the energy
# balance and such a line exists)
ALTERNATIVES = {
    "gLearningValue-step": ({"gLearningValue": "step"}, False),
    "gLearningUpdateValue-consumed": ({"gLearningUpdateValue": "consumed"}, False),
    "gMultiplierClamp-false": ({"gMultiplierClamp": "false"}, False),
    "gInitialMultiplierDraw-load": ({"gInitialMultiplierDraw": "load"}, False),
    "gLearningSign-gene": ({"gLearningSign": "gene"}, False),
    "gInboxKey-sender": ({"gInboxKey": "sender"}, False),
    "gEnergyAtLoad-start": ({"gEnergyAtLoad": "start"}, True),
    # a cap of 2500: the energy of a whole life at full speed (2500 steps of E_step <= 1), so a
    # full robot can live out its life without a token; a cap at the start energy (500, as
    # Roborobo3's templates set gEnergyMax = gEnergyInit) starves every life whatever the
    # token value (tools/calibrate --set gEnergyMax=500: mean δE -572 to -615 and 99.99% of
    # lives ending by energy loss at every point of 300..1150 x 300..1150; no neutral line,
    # prj/gecco2017/calibration/gEnergyMax-500/)
    # (under net δE the cap has no neutral line either: a robot at the cap starts its next life
    # there and cannot end above it, and mean δE rose only to -324..-364 at v = 1150, so the
    # net twin runs in the calibrated environments, the same supply; the flows twin has one)
    "gEnergyMax-2500": ({"gEnergyMax": "2500"}, False),
    "gEnergyMax-2500-gDeltaEnergy-flows": ({"gEnergyMax": "2500", "gDeltaEnergy": "flows"}, True),
    # (every copy paid costs about 25 a step at the study's density: the line lies far above
    # the paper's values, so its search scans up to 16,000; see COARSE_VALUES)
    "gCommunicationCost-every-neighbour": ({"gCommunicationCost": "every-neighbour"}, True),
    "gRobotDiameter-5": ({"gRobotDiameter": "5"}, True),
    "gEnergyStepSpeeds-signed": ({"gEnergyStepSpeeds": "signed"}, True),
}

SPEC = """\
# sensitivity-{name}: {settings_text} against the default;
# all 36 experiments, {seeds} seeds, {iterations:,} iterations, in {environments}.
# Written by prj/gecco2017/sensitivity.py specs; the default arm is the calibrated campaign.
# Run it:  tools/campaign run prj/gecco2017/campaigns/sensitivity-{name}.toml

[campaign]
name = "gecco2017-sensitivity-{name}"
root = "../../.."
dir = "runs/gecco2017-sensitivity-{name}"
binary = "build/swarmsim"
iterations = {iterations}
seeds = {{ first = 1, last = {seeds} }}

[campaign.overrides]

[experiments]
pattern = "{config}/{{environment}}-s{{season}}-{{variant}}.properties"

[experiments.factors]
environment = ["scarce", "balanced", "abundant"]
season = [0, 5000, 15000]
variant = ["baseline", "il", "evo", "evo_il"]
{key_factors}
[experiments.control]
variant = "baseline"
"""


def config_set(name: str) -> str:
    settings, own_line = ALTERNATIVES[name]
    return f"config/gecco2017-sensitivity/{name}" if own_line else "config/gecco2017-calibrated"


def spec_texts() -> dict[str, str]:
    """{file name: TOML text} of every alternative's campaign spec"""
    texts = {}
    for name, (settings, own_line) in ALTERNATIVES.items():
        texts[f"sensitivity-{name}.toml"] = SPEC.format(
            name=name, seeds=SEEDS, iterations=ITERATIONS, config=config_set(name),
            settings_text=", ".join(f"{k} = {v}" for k, v in settings.items()),
            environments=("environments on the neutral line found again under it"
                          if own_line else "the calibrated environments"),
            key_factors="".join(f'{k} = ["{v}"]\n' for k, v in settings.items()))
    return texts


def write_specs():
    CAMPAIGNS.mkdir(parents=True, exist_ok=True)
    for file_name, text in spec_texts().items():
        (CAMPAIGNS / file_name).write_text(text)
    print(f"wrote {len(ALTERNATIVES)} specs into {CAMPAIGNS}")


def calibrate(name: str, binary: str | None = None) -> int:
    settings, own_line = ALTERNATIVES[name]
    if not own_line:
        print(f"sensitivity: {name} runs in config/gecco2017-calibrated/ (see ALTERNATIVES)",
              file=sys.stderr)
        return 2
    out = ROOT / "runs" / f"calibration-{name}"
    search = list(ROOT_SEARCH)
    if name in COARSE_VALUES:
        search[search.index("--values") + 1] = COARSE_VALUES[name]
    command = [str(ROOT / "tools" / "calibrate"), *search, "--out", str(out)]
    if binary is not None:
        command += ["--binary", binary]
    for key, value in settings.items():
        command += ["--set", f"{key}={value}"]
    done = subprocess.run(command, cwd=ROOT)
    if done.returncode != 0:
        return done.returncode
    # the search's record goes beside the calibrated set's, and the set names it
    kept = CALIBRATION / name
    kept.mkdir(parents=True, exist_ok=True)
    for file in ("roots.json", "roots.csv"):
        shutil.copyfile(out / file, kept / file)
    return subprocess.run(["/usr/bin/python3", str(ROOT / "tools" / "gen_gecco2017_configs.py"),
                           "--calibration", str(kept / "roots.json"),
                           "--out", str(ROOT / config_set(name))], cwd=ROOT).returncode


def main(argv) -> int:
    if argv == ["specs"]:
        write_specs()
        return 0
    if argv == ["list"]:
        for name, (settings, own_line) in ALTERNATIVES.items():
            print(f"{name}\t{' '.join(f'{k}={v}' for k, v in settings.items())}\t"
                  f"{'own neutral line' if own_line else 'calibrated environments'}")
        return 0
    if len(argv) in (2, 3) and argv[0] == "calibrate":
        if argv[1] not in ALTERNATIVES:
            print(f"sensitivity: unknown alternative '{argv[1]}' (list: "
                  f"prj/gecco2017/sensitivity.py list)", file=sys.stderr)
            return 2
        return calibrate(argv[1], argv[2] if len(argv) == 3 else None)
    print("usage: prj/gecco2017/sensitivity.py specs | list | calibrate NAME [BINARY]",
          file=sys.stderr)
    return 2


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BrokenPipeError:
        # (the reader went away, e.g. `| head`: stop quietly)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(0)
