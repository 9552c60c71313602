#!/usr/bin/python3
"""The state hashes of a few fixed runs, pinned.

A run's state hash (run.json) digests every robot's and token's state at the end. These cases
cover the wander example, the four mEDEA_rf variants, forage (the floor, carried tokens,
the world edits) and every reading key of docs/MODEL.md
whose alternative is not the default. A change that moves any of them changes results: update
the hash here in the same commit, and say why in its body (`--print` prints the table anew:
`/usr/bin/python3 tests/determinism/pinned_hashes_test.py --print`). The same bits without
AVX-512 are instruction_sets_test.py's business.
"""

from pathlib import Path
import sys
import tempfile
import unittest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_state  # noqa: E402

GECCO = "config/gecco2017/"

# name: (properties file, iterations, --set overrides), all with seed 3
CASES = {
    "wander, 2x1150 tokens": ("config/wander.properties", 2000, ["gTokenCount=1150"]),
    "medea_rf baseline, balanced, S=5000": (GECCO + "balanced-s5000-baseline.properties", 3000, []),
    "medea_rf il, scarce, static": (GECCO + "scarce-s0-il.properties", 3000, []),
    "medea_rf evo, abundant, S=15000": (GECCO + "abundant-s15000-evo.properties", 3000, []),
    "medea_rf evo_il, balanced, S=5000": (GECCO + "balanced-s5000-evo_il.properties", 3000, []),
    "il, V_x over the step": (GECCO + "scarce-s0-il.properties", 3000, ["gLearningValue=step"]),
    "il, update by the consumed value": (
        GECCO + "scarce-s0-il.properties", 3000, ["gLearningUpdateValue=consumed"]),
    "evo_il, no clamp": (GECCO + "balanced-s5000-evo_il.properties", 3000, ["gMultiplierClamp=false"]),
    "il, initial multipliers at load": (
        GECCO + "scarce-s0-il.properties", 3000, ["gInitialMultiplierDraw=load"]),
    "evo_il, LS the gene's value": (
        GECCO + "balanced-s5000-evo_il.properties", 3000, ["gLearningSign=gene"]),
    "evo_il, inbox by sender": (GECCO + "balanced-s5000-evo_il.properties", 3000, ["gInboxKey=sender"]),
    "evo_il, cap 500, delta E as flows": (
        GECCO + "scarce-s0-evo_il.properties", 3000, ["gEnergyMax=500", "gDeltaEnergy=flows"]),
    "evo_il, start energy at every load": (
        GECCO + "scarce-s0-evo_il.properties", 3000, ["gEnergyAtLoad=start"]),
    "baseline, every neighbour pays, 5 px robots": (
        GECCO + "abundant-s0-baseline.properties", 3000,
        ["gCommunicationCost=every-neighbour", "gRobotDiameter=5"]),
    # the floor (ground sensor), carried tokens and the plugins' world edits (removals,
    # colours), through the forage example
    "forage: floor, carried tokens, world edits": ("config/forage.properties", 2000, []),
}

PINNED = {
    "wander, 2x1150 tokens": "ae3bb208c8a57839",
    "medea_rf baseline, balanced, S=5000": "ae71b6cb3edd191c",
    "medea_rf il, scarce, static": "135a2ea4d93a8e6f",
    "medea_rf evo, abundant, S=15000": "fd23eb127e594333",
    "medea_rf evo_il, balanced, S=5000": "90f6da194d49ef82",
    "il, V_x over the step": "d7bbae824dea39d6",
    "il, update by the consumed value": "42ab8b998906e7b4",
    "evo_il, no clamp": "d50eeec97837bba8",
    "il, initial multipliers at load": "d82c28daeb2155a2",
    "evo_il, LS the gene's value": "95b617d7a76b9b4c",
    "evo_il, inbox by sender": "56de65c030fe457e",
    "evo_il, cap 500, delta E as flows": "c7bea059ceb00eff",
    "evo_il, start energy at every load": "e461ea62d62afd85",
    "baseline, every neighbour pays, 5 px robots": "70ad3ac458ca2054",
    "forage: floor, carried tokens, world edits": "e1558db4488dd708",
}


def state_hash(properties, iterations, overrides, out):
    return run_state.state_hash(properties, iterations, overrides, out, seed=3)


class PinnedHashesTest(unittest.TestCase):
    def test_every_case_has_its_pinned_hash(self):
        self.assertEqual(set(CASES), set(PINNED))
        for name, (properties, iterations, overrides) in CASES.items():
            with self.subTest(name), tempfile.TemporaryDirectory() as tmp:
                got = state_hash(properties, iterations, overrides, Path(tmp) / "run")
                self.assertEqual(got, PINNED[name], f"{name}: results changed")


def print_table():
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, (properties, iterations, overrides)) in enumerate(CASES.items()):
            got = state_hash(properties, iterations, overrides, Path(tmp) / f"run{k}")
            print(f'    "{name}": "{got}",')


if __name__ == "__main__":
    if sys.argv[1:] == ["--print"]:
        print_table()
    else:
        unittest.main()
