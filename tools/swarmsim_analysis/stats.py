"""Two-sample comparison of run end values, as in MODEL.md §11.4.

The procedure follows Segura et al. (2016), with alpha = 0.05:

1. Shapiro–Wilk on each sample.
2. Both normal: Levene's test for equal variances, then one-way ANOVA (equal variances) or
   Welch's t-test (unequal variances).
3. Otherwise: Kruskal–Wallis.

Decisions where the procedure is silent (also in the report's method section):

- Levene is centred on the mean (Levene's original test, scipy ``center='mean'``). Levene is
  only reached when both samples passed Shapiro–Wilk, and for normal data the mean-centred
  test is the classical and most powerful one; the median-centred Brown–Forsythe variant is the
  robust choice for non-normal data, which goes to Kruskal–Wallis here anyway.
- A sample whose values are all equal (sd = 0) has no Shapiro–Wilk statistic (W = 0/0; scipy
  returns a meaningless p = 1). Such a sample is treated as *not normal*, so the pair goes to
  Kruskal–Wallis. When every value of both samples is the same number no test can separate
  them: the result is test "identical", p = 1, direction '=', A = 0.5.
- A sample with fewer than 3 values is too small for Shapiro–Wilk and is likewise treated as
  not normal (Kruskal–Wallis). A sample with fewer than ``MIN_SAMPLE_SIZE`` values is not
  tested at all (``compare`` raises ``SampleTooSmall``; the tables print n/a with the reason).
- Direction compares the medians and is '=' when p >= alpha. When p < alpha but the medians
  are equal, the direction follows Vargha–Delaney A (A > 0.5 means '>').
- The arrow points the way of A (up: the first sample tends to be larger), repeated 1, 2 or 3
  times for a small, medium or large effect. It is '↔' when the effect is negligible *or* the
  test is not significant (p >= alpha): an arrow claims a difference, and that needs both.
"""

from dataclasses import dataclass
import math
import warnings

import numpy as np
from scipy import stats as scipy_stats

ALPHA = 0.05
MIN_SAMPLE_SIZE = 2
SHAPIRO_MIN_SIZE = 3

# |A - 0.5| thresholds (Vargha & Delaney 2000), largest first
MAGNITUDE_THRESHOLDS = (("large", 0.21), ("medium", 0.14), ("small", 0.06))
# so that A = 0.71 (0.20999999999999996 away from 0.5 in binary) still counts as large
THRESHOLD_TOLERANCE = 1e-9
ARROW_REPEATS = {"negligible": 0, "small": 1, "medium": 2, "large": 3}

TEST_ANOVA = "ANOVA"
TEST_WELCH = "Welch"
TEST_KRUSKAL = "Kruskal-Wallis"
TEST_IDENTICAL = "identical"
TEST_ABBREVIATIONS = {TEST_ANOVA: "ANOVA", TEST_WELCH: "Welch", TEST_KRUSKAL: "KW",
                      TEST_IDENTICAL: "none"}


class SampleTooSmall(ValueError):
    """A sample has fewer values than a comparison needs."""


@dataclass(frozen=True)
class Comparison:
    """The outcome of comparing sample a against sample b."""

    test: str  # TEST_ANOVA, TEST_WELCH, TEST_KRUSKAL or TEST_IDENTICAL
    statistic: float  # F, Welch's t, Kruskal–Wallis H (NaN for TEST_IDENTICAL)
    p_value: float
    direction: str  # '<', '=' or '>': median of a against median of b
    a_measure: float  # Vargha–Delaney A(a, b): probability that a value of a beats one of b
    magnitude: str  # negligible, small, medium or large
    arrow: str  # '↑', '↑↑', '↑↑↑', '↔', '↓', '↓↓' or '↓↓↓'
    median_a: float
    median_b: float
    size_a: int
    size_b: int
    normal_a: bool
    normal_b: bool
    equal_variances: bool | None  # Levene's verdict, None when Levene was not run

    @property
    def significant(self) -> bool:
        return self.p_value < ALPHA

    @property
    def test_abbreviation(self) -> str:
        return TEST_ABBREVIATIONS[self.test]


# Vargha–Delaney A: P(X > Y) + 0.5 P(X = Y) over all pairs
def vargha_delaney_a(a, b) -> float:
    a = _as_sample(a, "a")
    b = _as_sample(b, "b")
    if a.size == 0 or b.size == 0:
        raise SampleTooSmall("Vargha–Delaney A needs at least one value in each sample")
    greater = (a[:, None] > b[None, :]).sum()
    ties = (a[:, None] == b[None, :]).sum()
    return float((greater + 0.5 * ties) / (a.size * b.size))


# negligible / small / medium / large from the distance of A to 0.5
def effect_magnitude(a_measure: float) -> str:
    distance = abs(a_measure - 0.5)
    for name, threshold in MAGNITUDE_THRESHOLDS:
        if distance >= threshold - THRESHOLD_TOLERANCE:
            return name
    return "negligible"


# the arrow shown in the tables; see the module comment for when it is '↔'
def effect_arrow(a_measure: float, p_value: float, alpha: float = ALPHA) -> str:
    repeats = ARROW_REPEATS[effect_magnitude(a_measure)]
    if repeats == 0 or p_value >= alpha or a_measure == 0.5:
        return "↔"
    return ("↑" if a_measure > 0.5 else "↓") * repeats


# Shapiro–Wilk verdict; constant or too-small samples are not normal (module comment)
def is_normal(sample, alpha: float = ALPHA) -> bool:
    sample = _as_sample(sample, "sample")
    if sample.size < SHAPIRO_MIN_SIZE or np.ptp(sample) == 0:
        return False
    return bool(scipy_stats.shapiro(sample).pvalue >= alpha)


# Segura et al. 2016: Shapiro–Wilk, then Levene + ANOVA/Welch, or Kruskal–Wallis
def compare(a, b, alpha: float = ALPHA) -> Comparison:
    a = _as_sample(a, "a")
    b = _as_sample(b, "b")
    if a.size < MIN_SAMPLE_SIZE or b.size < MIN_SAMPLE_SIZE:
        raise SampleTooSmall(f"needs at least {MIN_SAMPLE_SIZE} values per sample, "
                             f"has {a.size} and {b.size}")
    normal_a = is_normal(a, alpha)
    normal_b = is_normal(b, alpha)
    equal_variances = None
    # the test and its p-value
    if np.all(a == a[0]) and np.all(b == a[0]):
        test, result = TEST_IDENTICAL, None
    elif normal_a and normal_b:
        equal_variances = bool(scipy_stats.levene(a, b, center="mean").pvalue >= alpha)
        if equal_variances:
            test, result = TEST_ANOVA, scipy_stats.f_oneway(a, b)
        else:
            test, result = TEST_WELCH, scipy_stats.ttest_ind(a, b, equal_var=False)
    else:
        test, result = TEST_KRUSKAL, scipy_stats.kruskal(a, b)
    statistic = math.nan if result is None else float(result.statistic)
    p_value = 1.0 if result is None else float(result.pvalue)
    if math.isnan(p_value):
        raise ValueError(f"{test} returned no p-value for these samples")
    # effect size and direction
    a_measure = vargha_delaney_a(a, b)
    median_a, median_b = float(np.median(a)), float(np.median(b))
    direction = _direction(median_a, median_b, a_measure, p_value, alpha)
    return Comparison(test=test, statistic=statistic, p_value=p_value, direction=direction,
                      a_measure=a_measure, magnitude=effect_magnitude(a_measure),
                      arrow=effect_arrow(a_measure, p_value, alpha),
                      median_a=median_a, median_b=median_b, size_a=int(a.size),
                      size_b=int(b.size), normal_a=normal_a, normal_b=normal_b,
                      equal_variances=equal_variances)


# '<', '=' or '>' on the medians; '=' when not significant; ties on medians follow A
def _direction(median_a, median_b, a_measure, p_value, alpha) -> str:
    if p_value >= alpha:
        return "="
    if median_a != median_b:
        return ">" if median_a > median_b else "<"
    if a_measure != 0.5:
        return ">" if a_measure > 0.5 else "<"
    return "="


# a 1-D float array of finite values
def _as_sample(values, name: str) -> np.ndarray:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sample = np.asarray(values, dtype=float).ravel()
    if not np.all(np.isfinite(sample)):
        raise ValueError(f"sample {name} has a value that is not a finite number")
    return sample
