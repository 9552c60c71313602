#!/usr/bin/python3
"""Integration test of medea_rf with the real binary: a seeded 20,000-iteration run, twice.

The second run may use another thread count (--threads N): the logs must not depend on it.
Passes when both runs give byte-identical epochs.csv and seasons.csv and the run is sane:
every epoch collected tokens, robots are alive, every ratio lies in [0, 1], run.json has the
results. Exit code 0 on success, 1 with a one-line reason on failure.
"""
import argparse
import csv
import json
import pathlib
import shutil
import subprocess
import sys

ITERATIONS = 20000
SEED = 7


def run(binary, properties, out, threads):
    if out.exists():
        shutil.rmtree(out)
    command = [binary, "-l", properties, "--iterations", str(ITERATIONS), "--seed", str(SEED),
               "--out", str(out), "--quiet", "--set", f"gThreads={threads}"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=110)
    if done.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {done.returncode}: {done.stderr.strip()}")


def fail(message):
    sys.exit(f"FAIL: {message}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", required=True)
    parser.add_argument("--properties", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--threads", type=int, default=1, help="gThreads of the second run")
    args = parser.parse_args()
    work = pathlib.Path(args.work)
    work.mkdir(parents=True, exist_ok=True)

    # the same seed twice: the same logs, byte for byte
    first, second = work / "first", work / "second"
    run(args.binary, args.properties, first, 1)
    run(args.binary, args.properties, second, args.threads)
    for name in ["epochs.csv", "seasons.csv"]:
        if (first / name).read_bytes() != (second / name).read_bytes():
            fail(f"{name} differs between two runs with seed {SEED} "
                 f"(1 thread, then {args.threads})")

    # sane: 4 epochs of 5000, tokens collected, robots alive, ratios in [0, 1]
    rows = list(csv.DictReader(open(first / "epochs.csv")))
    if len(rows) != ITERATIONS // 5000:
        fail(f"{len(rows)} epoch rows, expected {ITERATIONS // 5000}")
    for row in rows:
        collected = int(row["positive_tokens"]) + int(row["negative_tokens"])
        if collected == 0:
            fail(f"epoch {row['epoch']} collected no token")
        ratio = float(row["total_token_ratio"])
        if not 0.0 <= ratio <= 1.0:
            fail(f"epoch {row['epoch']} ratio {ratio} outside [0, 1]")
        if abs(ratio - int(row["positive_tokens"]) / collected) > 1e-12:
            fail(f"epoch {row['epoch']} ratio {ratio} is not positive / collected")
        if int(row["active_robots"]) <= 0:
            fail(f"epoch {row['epoch']} has no active robot")
    seasons = list(csv.DictReader(open(first / "seasons.csv")))
    if len(seasons) != ITERATIONS // 5000:
        fail(f"{len(seasons)} season rows, expected {ITERATIONS // 5000} (season length 5000)")
    results = json.load(open(first / "run.json"))["results"]
    end = results.get("end_total_token_ratio")
    if end is None or not 0.0 <= end <= 1.0:
        fail(f"end_total_token_ratio {end} is not a ratio")
    if results.get("genomes_loaded", 0) <= 0:
        fail("no genome was ever loaded")
    print(f"ok: {args.properties}: end ratio {end:.4f}, "
          f"{int(results['genomes_loaded'])} genomes loaded")


if __name__ == "__main__":
    main()
