"""Writes small synthetic campaign folders in the simulator's file formats, for the tests.

The numbers are made up but self-consistent: totalTokenRatio = positive / (positive +
negative), normalised p − n = (positive − negative) / (positive + negative).
"""

import json
from pathlib import Path

import numpy as np

from swarmsim_analysis.logs import EPOCH_COLUMNS

EPOCH = 5000
ENVIRONMENT_TOKENS = {"scarce": (300, 1150), "balanced": (625, 625), "abundant": (1150, 425)}


# the token counts of one epoch or season whose ratio is close to RATIO
def _tokens(rng, ratio, total):
    positive = int(rng.binomial(total, min(max(ratio, 0.0), 1.0)))
    return positive, total - positive


# one run folder; END_VALUE None writes a null end value
def write_run(run_dir: Path, *, seed: int, environment="balanced", season_length=0,
              variant="baseline", status="complete", end_value=0.7, iterations=20000,
              error=None, rng=None):
    rng = rng or np.random.default_rng(seed)
    run_dir.mkdir(parents=True, exist_ok=True)
    count, value = ENVIRONMENT_TOKENS.get(environment, (500, 500))
    # epochs.csv: the ratio climbs towards the end value
    rows = []
    for k in range(1, iterations // EPOCH + 1):
        iteration = k * EPOCH
        season = (iteration - 1) // season_length if season_length else 0
        target = 0.5 + (0.7 if end_value is None else end_value - 0.5) * k / (iterations // EPOCH)
        positive, negative = _tokens(rng, target, 200)
        ended = int(rng.integers(5, 30))
        rows.append([iteration, k, season, season % 2, positive, negative,
                     positive / (positive + negative), 100 - int(rng.integers(0, 10)),
                     round(float(rng.uniform(300, 700)), 3), round(float(rng.normal(0, 50)), 3),
                     ended // 2, ended - ended // 2, ended, round(float(rng.uniform()), 3),
                     "", "", round(float(rng.uniform(-1, 1)), 3)])
    header = list(EPOCH_COLUMNS[:13]) + ["mean_initial_multiplier_0", "mean_initial_multiplier_1",
                                         "mean_learning_rate", "mean_learning_sign"]
    lines = [",".join(header)] + [",".join(str(cell) for cell in row) for row in rows]
    (run_dir / "epochs.csv").write_text("\n".join(lines) + "\n")
    # seasons.csv: p − n improves over time, worse in seasons where type 1 is positive
    length = season_length or iterations
    season_rows = []
    for season in range(iterations // length):
        progress = (season + 1) / (iterations // length)
        ratio = 0.5 + 0.4 * progress - (0.15 if season % 2 else 0.0)
        positive, negative = _tokens(rng, ratio, 300)
        season_rows.append([season, season * length, (season + 1) * length - 1, season % 2,
                            positive, negative, (positive - negative) / (positive + negative)])
    lines = ["season,start_iteration,end_iteration,positive_type,positive_tokens,"
             "negative_tokens,normalised_p_minus_n"]
    lines += [",".join(str(cell) for cell in row) for row in season_rows]
    (run_dir / "seasons.csv").write_text("\n".join(lines) + "\n")
    # config.properties and run.json
    (run_dir / "config.properties").write_text(
        f"# resolved configuration\ngTokenCount = {count}\ngTokenValue = {value}\n"
        f"gSeasonLength = {season_length}\ngLearningMode = {variant}\ngTokenTypes = 2\n")
    info = {"status": status, "error": error, "seed": seed, "version": "0.1.0",
            "git_commit": "abc", "host": "test", "start_time": "2024-01-01T00:00:00Z",
            "end_time": "2024-01-01T00:01:00Z", "iterations": iterations, "robots": 100,
            "controller": "medea_rf", "wall_seconds": 1.0, "robot_steps_per_second": 1e6,
            "results": {"end_total_token_ratio": end_value, "lives": 42}}
    (run_dir / "run.json").write_text(json.dumps(info))


# a campaign: EXPERIMENTS maps a name to a list of (seed, end value) or (seed, end value, status)
def write_campaign(root: Path, experiments: dict, iterations=20000) -> Path:
    for name, runs in experiments.items():
        parts = name.split("-")
        environment, season_length, variant = parts[0], int(parts[1][1:]), parts[2]
        for run in runs:
            seed, end_value = run[0], run[1]
            status = run[2] if len(run) > 2 else "complete"
            write_run(root / name / f"seed-{seed}", seed=seed, environment=environment,
                      season_length=season_length, variant=variant, status=status,
                      end_value=end_value, iterations=iterations,
                      error="robot exploded" if status == "failed" else None)
    return root
