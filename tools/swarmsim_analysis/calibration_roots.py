"""tools/calibrate --roots: the energy-neutral line, the token value v where mean δE = 0.

For each token count the search
1. scans the coarse values (--values) with the first seeds and takes the first bracket where
   the mean δE of the seeds changes sign; linear interpolation there is the first centre c;
2. runs the local values c·(1 − h), c, c·(1 + h) (h = --step, rounded to whole values) with
   k seeds and fits δE = a + b·v by least squares over every run whose value lies within
   c·(1 ± 1.5 h), each run one observation (seeds are the replicates);
3. takes the root v0 = −a/b and its 95% Fieller interval (the exact interval of a ratio of
   regression coefficients, from the residual, i.e. seed-to-seed, variation);
4. stops when the interval is within ±tolerance of v0 (default 5%) and inside the fitted
   window, over at least MIN_CONVERGED_RUNS runs; otherwise recentres on v0 when it moved more than h/2, else doubles k, until
   --max-seeds or --max-rounds is reached ("budget": the interval found is reported as it is).

Stopping when the interval first looks narrow enough favours rounds whose residual variance
came out low (optional stopping), so the interval would cover the root less often than 95%:
on a synthetic surface, 87% with no floor on the runs; with the floor of 24 runs, 91–95%
(tests/tools/calibration_roots_test.py measures it).

The search is independent of the simulator: `measure(count, values, seeds)` returns the mean
δE of each (value, seed) run (None for a run that failed); the command line passes one that
runs build/swarmsim, the tests a synthetic surface.
"""

from dataclasses import dataclass, field
import math

import numpy as np
from scipy import stats as scipy_stats

CONFIDENCE = 0.95
# a fit needs at least this many runs at this many distinct values
MIN_RUNS, MIN_VALUES = 4, 2
WINDOW_FACTOR = 1.5
# no convergence over fewer runs: the residual variance of a few runs is too rough (see above)
MIN_CONVERGED_RUNS = 24


@dataclass
class RootFit:
    """A least-squares line through (value, δE) runs and its root with a Fieller interval."""

    root: float | None
    low: float | None  # None: the interval is unbounded (the slope is not significant)
    high: float | None
    slope: float
    runs: int


@dataclass
class RootPoint:
    """The neutral value found for one token count."""

    token_count: int
    status: str  # converged, budget, no sign change, failed
    value: float | None = None
    low: float | None = None
    high: float | None = None
    slope: float | None = None
    seeds: int = 0
    runs: int = 0
    rounds: int = 0
    local_values: list = field(default_factory=list)
    note: str = ""

    @property
    def half_width_share(self) -> float | None:
        """The interval's larger half as a share of the value (0.05 = ±5%)."""
        if self.value is None or self.low is None or self.high is None:
            return None
        return max(self.value - self.low, self.high - self.value) / self.value


def fit_root(observations: list[tuple[float, float]]) -> RootFit:
    """δE = a + b (v − v̄) over the runs; the root v̄ − a/b and the set of roots d = v − v̄
    with (a + b d)² ≤ t² s² (1/N + d²/Sxx) (Fieller), which is an interval when b is
    significantly non-zero."""
    values = np.array([v for v, _ in observations], dtype=float)
    delta_e = np.array([d for _, d in observations], dtype=float)
    n = values.size
    centre = values.mean()
    sxx = float(((values - centre) ** 2).sum())
    slope = float(((values - centre) * (delta_e - delta_e.mean())).sum() / sxx)
    intercept = float(delta_e.mean())
    residual = delta_e - intercept - slope * (values - centre)
    s2 = float((residual ** 2).sum() / (n - 2))
    root = centre - intercept / slope if slope != 0 else None
    t2 = scipy_stats.t.ppf(0.5 + CONFIDENCE / 2, n - 2) ** 2
    # the quadratic A d² + 2 B d + C ≤ 0
    a_term = slope ** 2 - t2 * s2 / sxx
    b_term = intercept * slope
    c_term = intercept ** 2 - t2 * s2 / n
    if root is None or a_term <= 0:
        return RootFit(root, None, None, slope, n)
    spread = math.sqrt(max(b_term ** 2 - a_term * c_term, 0.0))
    low, high = (-b_term - spread) / a_term, (-b_term + spread) / a_term
    return RootFit(root, centre + low, centre + high, slope, n)


def local_values(centre: float, step: float) -> list[float]:
    return sorted({float(round(centre * (1 - step))), float(round(centre)),
                   float(round(centre * (1 + step)))})


def first_sign_change(means: dict[float, float]) -> tuple[float, float] | None:
    """The first pair of consecutive values whose means have opposite signs (or a zero)."""
    ordered = sorted((v, d) for v, d in means.items() if d is not None)
    for (v1, d1), (v2, d2) in zip(ordered, ordered[1:]):
        if d1 == 0:
            return v1, v1
        if d1 * d2 < 0 or d2 == 0:
            return v1 + (v2 - v1) * (-d1) / (d2 - d1), v2
    return None


def _means(observed: dict, values) -> dict[float, float | None]:
    means = {}
    for value in values:
        runs = [d for (v, _), d in observed.items() if v == value and d is not None]
        means[value] = float(np.mean(runs)) if runs else None
    return means


def find_root(token_count: int, measure, coarse_values, first_seed: int = 1,
              start_seeds: int = 3, tolerance: float = 0.05, step: float = 0.1,
              max_seeds: int = 48, max_rounds: int = 8, log=lambda text: None) -> RootPoint:
    """The neutral value of one token count (see the module comment)."""
    observed = {}  # (value, seed) -> δE of that run, None when it failed

    def run(values, seed_count):
        seeds = list(range(first_seed, first_seed + seed_count))
        observed.update(measure(token_count, sorted(values), seeds))

    # the coarse scan and its first bracket
    run(coarse_values, start_seeds)
    means = _means(observed, coarse_values)
    crossing = first_sign_change(means)
    if crossing is None:
        measured = [d for d in means.values() if d is not None]
        note = "no run measured" if not measured else (
            f"mean δE is {'positive' if min(measured) > 0 else 'negative'} at every value "
            f"from {min(coarse_values):g} to {max(coarse_values):g}")
        return RootPoint(token_count, "failed" if not measured else "no sign change",
                         runs=sum(d is not None for d in observed.values()), note=note)
    centre, seeds = crossing[0], start_seeds
    point = RootPoint(token_count, "budget")
    for round_number in range(1, max_rounds + 1):
        values = local_values(centre, step)
        run(values, seeds)
        window = (centre * (1 - WINDOW_FACTOR * step), centre * (1 + WINDOW_FACTOR * step))
        used = [(v, d) for (v, _), d in observed.items()
                if d is not None and window[0] <= v <= window[1]]
        point = RootPoint(token_count, "budget", seeds=seeds, runs=len(used),
                          rounds=round_number, local_values=values)
        if len(used) < MIN_RUNS or len({v for v, _ in used}) < MIN_VALUES:
            point.note = f"only {len(used)} measured runs near v = {centre:g}"
            seeds = min(2 * seeds, max_seeds)
            continue
        fit = fit_root(used)
        point.value, point.low, point.high, point.slope = fit.root, fit.low, fit.high, fit.slope
        share = point.half_width_share
        log(f"calibrate: n={token_count} round {round_number}: {seeds} seeds at "
            f"{', '.join(f'{v:g}' for v in values)}: v0 = {_text(fit.root)} "
            f"[{_text(fit.low)}, {_text(fit.high)}]")
        inside = fit.root is not None and window[0] <= fit.root <= window[1]
        if len(used) >= MIN_CONVERGED_RUNS and share is not None and share <= tolerance \
                and inside \
                and window[0] <= point.low and point.high <= window[1]:
            point.status = "converged"
            return point
        # recentre when the root moved away; otherwise more seeds
        if fit.root is not None and fit.root > 0 and abs(fit.root - centre) > step / 2 * centre:
            centre = fit.root
        elif seeds >= max_seeds:
            point.note = f"the budget of {max_seeds} seeds is reached"
            return point
        else:
            seeds = min(2 * seeds, max_seeds)
    point.note = point.note or f"the budget of {max_rounds} rounds is reached"
    return point


def _text(value) -> str:
    return "unbounded" if value is None else f"{value:.1f}"
