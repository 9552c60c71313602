#!/usr/bin/python3
"""Tests of swarmsim_analysis.stats against hand arithmetic and against scipy called directly."""

import math
from pathlib import Path
import sys
import unittest
import warnings

import numpy as np
from scipy import stats as scipy_stats

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from swarmsim_analysis import stats  # noqa: E402


# n evenly spread normal quantiles (Blom's plotting positions): as normal as a sample gets
def normal_quantiles(n):
    return scipy_stats.norm.ppf((np.arange(1, n + 1) - 0.375) / (n + 0.25))


# two-sided p of Student's t with 4 degrees of freedom, from its closed-form CDF
def student_t4_two_sided_p(t):
    t = abs(t)
    u = t * t / 4
    cdf = 0.5 + (3 / 8) * (t / math.sqrt(1 + u)) * (1 - (t * t / (1 + u)) / 12)
    return 2 * (1 - cdf)


class VarghaDelaneyTest(unittest.TestCase):
    # [1,2,3] vs [2,3,4]: 9 pairs, 1 win (3>2) and 2 ties (2=2, 3=3) -> (1 + 2/2) / 9
    def test_hand_example_with_ties(self):
        self.assertAlmostEqual(stats.vargha_delaney_a([1, 2, 3], [2, 3, 4]), 2 / 9)
        self.assertAlmostEqual(stats.vargha_delaney_a([2, 3, 4], [1, 2, 3]), 7 / 9)

    def test_all_ties_give_one_half(self):
        self.assertEqual(stats.vargha_delaney_a([5, 5, 5], [5, 5]), 0.5)

    def test_complete_separation(self):
        self.assertEqual(stats.vargha_delaney_a([3, 4], [1, 2]), 1.0)
        self.assertEqual(stats.vargha_delaney_a([1, 2], [3, 4]), 0.0)

    # A equals the Mann–Whitney U of a divided by m n (scipy counts ties half too)
    def test_matches_mann_whitney_u(self):
        a = [0.1, 0.4, 0.4, 0.7, 0.9, 0.9]
        b = [0.2, 0.4, 0.5, 0.9]
        u = scipy_stats.mannwhitneyu(a, b, alternative="two-sided").statistic
        self.assertAlmostEqual(stats.vargha_delaney_a(a, b), u / (len(a) * len(b)))

    def test_empty_sample_is_refused(self):
        with self.assertRaises(stats.SampleTooSmall):
            stats.vargha_delaney_a([], [1])


class MagnitudeAndArrowTest(unittest.TestCase):
    def test_thresholds_on_both_sides(self):
        cases = {0.5: "negligible", 0.559: "negligible", 0.441: "negligible",
                 0.56: "small", 0.44: "small", 0.639: "small",
                 0.64: "medium", 0.36: "medium", 0.709: "medium",
                 0.71: "large", 0.29: "large", 1.0: "large", 0.0: "large"}
        for a_measure, magnitude in cases.items():
            self.assertEqual(stats.effect_magnitude(a_measure), magnitude, a_measure)

    def test_arrows_repeat_by_magnitude(self):
        self.assertEqual(stats.effect_arrow(0.57, 0.01), "↑")
        self.assertEqual(stats.effect_arrow(0.65, 0.01), "↑↑")
        self.assertEqual(stats.effect_arrow(0.9, 0.01), "↑↑↑")
        self.assertEqual(stats.effect_arrow(0.43, 0.01), "↓")
        self.assertEqual(stats.effect_arrow(0.35, 0.01), "↓↓")
        self.assertEqual(stats.effect_arrow(0.1, 0.01), "↓↓↓")

    def test_no_arrow_when_negligible_or_not_significant(self):
        self.assertEqual(stats.effect_arrow(0.52, 0.001), "↔")
        self.assertEqual(stats.effect_arrow(0.9, 0.05), "↔")
        self.assertEqual(stats.effect_arrow(0.1, 0.3), "↔")


class BranchTest(unittest.TestCase):
    # [1,2,3] vs [4,5,6]: SSB = 3(2-3.5)^2 + 3(5-3.5)^2 = 13.5 on 1 df, SSW = 2 + 2 on 4 df -> F = 13.5
    def test_normal_equal_variances_use_anova(self):
        a, b = [1, 2, 3], [4, 5, 6]
        result = stats.compare(a, b)
        self.assertEqual(result.test, stats.TEST_ANOVA)
        self.assertTrue(result.normal_a and result.normal_b)
        self.assertTrue(result.equal_variances)
        self.assertAlmostEqual(result.statistic, 13.5)
        # F(1, 4) = t(4)^2, so p is the two-sided t(4) tail at sqrt(13.5)
        self.assertAlmostEqual(result.p_value, student_t4_two_sided_p(math.sqrt(13.5)), places=12)
        self.assertAlmostEqual(result.p_value, scipy_stats.f_oneway(a, b).pvalue, places=12)
        self.assertEqual(result.direction, "<")
        self.assertEqual(result.a_measure, 0.0)
        self.assertEqual(result.magnitude, "large")
        self.assertEqual(result.arrow, "↓↓↓")
        self.assertEqual((result.median_a, result.median_b), (2.0, 5.0))

    def test_normal_unequal_variances_use_welch(self):
        a = normal_quantiles(20)
        b = 10 * normal_quantiles(20) + 3
        # the preconditions, checked with scipy directly
        self.assertGreater(scipy_stats.shapiro(a).pvalue, 0.05)
        self.assertGreater(scipy_stats.shapiro(b).pvalue, 0.05)
        self.assertLess(scipy_stats.levene(a, b, center="mean").pvalue, 0.05)
        result = stats.compare(a, b)
        self.assertEqual(result.test, stats.TEST_WELCH)
        self.assertFalse(result.equal_variances)
        # Welch's t by hand: (mean a - mean b) / sqrt(var a / n + var b / n)
        t = (np.mean(a) - np.mean(b)) / math.sqrt(np.var(a, ddof=1) / 20 + np.var(b, ddof=1) / 20)
        self.assertAlmostEqual(result.statistic, t, places=10)
        expected = scipy_stats.ttest_ind(a, b, equal_var=False).pvalue
        self.assertAlmostEqual(result.p_value, expected, places=12)
        # p is about 0.2: not significant, so '=' and no arrow whatever A says
        self.assertGreater(result.p_value, 0.05)
        self.assertEqual(result.direction, "=")
        self.assertEqual(result.arrow, "↔")

    # ranks: a -> 1,2,3,4,10 (sum 20), b -> 5..9 (sum 35); H = 12/(10*11) (20²/5 + 35²/5) - 3*11
    def test_non_normal_uses_kruskal_wallis(self):
        a, b = [1, 2, 3, 4, 100], [5, 6, 7, 8, 9]
        self.assertLess(scipy_stats.shapiro(a).pvalue, 0.05)
        result = stats.compare(a, b)
        self.assertEqual(result.test, stats.TEST_KRUSKAL)
        self.assertFalse(result.normal_a)
        self.assertTrue(result.normal_b)
        h = 12 / 110 * (20 ** 2 / 5 + 35 ** 2 / 5) - 33
        self.assertAlmostEqual(result.statistic, h, places=12)
        # chi-square with 1 df: P(X > h) = erfc(sqrt(h / 2))
        self.assertAlmostEqual(result.p_value, math.erfc(math.sqrt(h / 2)), places=12)
        self.assertAlmostEqual(result.p_value, scipy_stats.kruskal(a, b).pvalue, places=12)
        self.assertEqual(result.direction, "=")  # p is about 0.12
        self.assertAlmostEqual(result.a_measure, 5 / 25)  # only 100 wins: 5 of 25 pairs

    def test_significant_non_normal_pair_gets_direction_and_arrow(self):
        a = [0.9, 0.91, 0.92, 0.93, 0.94, 0.95, 0.96, 0.97, 0.98, 0.2]
        b = [0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.19]
        result = stats.compare(a, b)
        self.assertEqual(result.test, stats.TEST_KRUSKAL)
        self.assertLess(result.p_value, 0.05)
        self.assertEqual(result.direction, ">")
        self.assertEqual(result.arrow, "↑↑↑")
        mirrored = stats.compare(b, a)
        self.assertEqual(mirrored.direction, "<")
        self.assertEqual(mirrored.arrow, "↓↓↓")
        self.assertAlmostEqual(mirrored.a_measure, 1 - result.a_measure)
        self.assertAlmostEqual(mirrored.p_value, result.p_value)


class DegenerateSampleTest(unittest.TestCase):
    def test_constant_sample_is_not_normal(self):
        self.assertFalse(stats.is_normal([0.7] * 10))
        # scipy alone would call it perfectly normal (and warn that it may be wrong)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.assertEqual(scipy_stats.shapiro([0.7] * 10).pvalue, 1.0)

    def test_constant_against_normal_goes_to_kruskal_wallis(self):
        result = stats.compare([0.5] * 8, normal_quantiles(8) * 0.01 + 0.5)
        self.assertEqual(result.test, stats.TEST_KRUSKAL)
        self.assertFalse(result.normal_a)
        self.assertTrue(result.normal_b)

    def test_two_different_constants(self):
        result = stats.compare([0.4] * 10, [0.8] * 10)
        self.assertEqual(result.test, stats.TEST_KRUSKAL)
        self.assertAlmostEqual(result.p_value, scipy_stats.kruskal([0.4] * 10, [0.8] * 10).pvalue)
        self.assertLess(result.p_value, 0.05)
        self.assertEqual((result.direction, result.a_measure, result.arrow), ("<", 0.0, "↓↓↓"))

    def test_all_values_identical(self):
        result = stats.compare([0.6] * 5, [0.6] * 7)
        self.assertEqual(result.test, stats.TEST_IDENTICAL)
        self.assertEqual((result.p_value, result.direction, result.a_measure, result.arrow),
                         (1.0, "=", 0.5, "↔"))

    def test_samples_below_three_skip_shapiro(self):
        result = stats.compare([0.1, 0.2], [0.3, 0.4])
        self.assertEqual(result.test, stats.TEST_KRUSKAL)
        self.assertAlmostEqual(result.p_value, scipy_stats.kruskal([0.1, 0.2], [0.3, 0.4]).pvalue)

    def test_single_values_are_refused(self):
        with self.assertRaises(stats.SampleTooSmall):
            stats.compare([0.1], [0.3, 0.4])

    def test_non_finite_values_are_refused(self):
        with self.assertRaises(ValueError):
            stats.compare([0.1, float("nan"), 0.3], [0.3, 0.4, 0.5])


class DirectionTest(unittest.TestCase):
    def test_equal_medians_follow_a_when_significant(self):
        self.assertEqual(stats._direction(0.5, 0.5, 0.7, 0.01, 0.05), ">")
        self.assertEqual(stats._direction(0.5, 0.5, 0.3, 0.01, 0.05), "<")
        self.assertEqual(stats._direction(0.5, 0.5, 0.5, 0.01, 0.05), "=")
        self.assertEqual(stats._direction(0.9, 0.1, 0.9, 0.06, 0.05), "=")


if __name__ == "__main__":
    unittest.main()
