#!/usr/bin/python3
"""The 36 GECCO 2017 files pass the real binary's validation (core and medea_rf keys).

Runs `swarmsim -l FILE --print-config` for each and checks the exit code and the four
experiment keys in the resolved configuration. Exit code 0 on success, 1 with a reason.
"""
import argparse
import pathlib
import subprocess
import sys

ENVIRONMENTS = {"scarce": ("300", "1150"), "balanced": ("625", "625"), "abundant": ("1150", "425")}


def resolved(binary, properties):
    done = subprocess.run([binary, "-l", str(properties), "--print-config"], capture_output=True,
                          text=True, timeout=30)
    if done.returncode != 0:
        sys.exit(f"FAIL: {properties.name}: exit {done.returncode}: {done.stderr.strip()}")
    values = {}
    for line in done.stdout.splitlines():
        if "=" in line and not line.lstrip().startswith("#"):
            key, value = line.split("=", 1)
            values[key.strip()] = value.strip()
    return values


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", required=True)
    parser.add_argument("--configs", required=True)
    args = parser.parse_args()
    folder = pathlib.Path(args.configs)
    count = 0
    for environment, (tokens, value) in ENVIRONMENTS.items():
        for season in ["0", "5000", "15000"]:
            for variant in ["baseline", "il", "evo", "evo_il"]:
                name = f"{environment}-s{season}-{variant}.properties"
                values = resolved(args.binary, folder / name)
                expected = {"gTokenCount": tokens, "gTokenValue": value,
                            "gSeasonLength": season, "gLearningMode": variant,
                            "gController": "medea_rf"}
                for key, want in expected.items():
                    if values.get(key) != want:
                        sys.exit(f"FAIL: {name}: {key} = {values.get(key)}, expected {want}")
                count += 1
    print(f"ok: {count} experiment files validate")


if __name__ == "__main__":
    main()
