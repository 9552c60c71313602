#!/usr/bin/python3
"""Fits the coefficients of mEDEA_rf's tanh (plugins/medea_rf/activation.h) and checks them.

tanh x ~ x P(x^2) / Q(x^2), P of degree 5 and Q of degree 3 (Q(0) = P(0) = 1), evaluated in
float by Estrin's scheme exactly as activation.h does it, 1 from END on:
  1. a minimax fit of the relative error on [0, 9] in doubles (Lawson's iteratively
     reweighted least squares on x P - tanh(x) Q, in u = (x / 9)^2 for conditioning);
  2. the coefficients rounded to float (nudging each by a few ulps against the float
     evaluation was tried: it lowered no worst error);
  3. every float of [0.5, 9.5] evaluated: the largest error, and that no value passes 1.
Prints the coefficients as C++ hex floats. Run: /usr/bin/python3 tools/fit_tanh.py
"""
import numpy as np

DEGREE_P, DEGREE_Q, FIT_END = 5, 3, 9.0
END = np.float32(7.84)  # from here on the function is 1 (the float quotient passes 1 beyond)


def fit():
    """minimax coefficients (P then Q, both in powers of x^2) in doubles"""
    n = 20000
    xs = (FIT_END / 2) * (1 - np.cos(np.pi * (np.arange(n) + 0.5) / n))
    xs = xs[xs > 1e-6]
    t = np.tanh(xs)
    u = (xs / FIT_END) ** 2
    weights = np.ones_like(xs) / len(xs)
    q_before = np.ones_like(xs)
    best = None
    for _ in range(300):
        columns = [xs * u**i for i in range(DEGREE_P + 1)]
        columns += [-t * u**j for j in range(1, DEGREE_Q + 1)]
        a = np.stack(columns, axis=1)
        w = np.sqrt(weights) / (t * q_before)
        sol, *_ = np.linalg.lstsq(a * w[:, None], t * w, rcond=None)
        p = sum(sol[i] * u**i for i in range(DEGREE_P + 1))
        q = 1 + sum(sol[DEGREE_P + j] * u**j for j in range(1, DEGREE_Q + 1))
        q_before = q
        error = (xs * p / q - t) / t
        worst = np.max(np.abs(error))
        if best is None or worst < best[0]:
            best = (worst, sol.copy())
        weights = np.maximum(weights * np.abs(error) / np.sum(weights * np.abs(error)), 1e-15)
    sol = best[1]
    p = [sol[i] / FIT_END ** (2 * i) for i in range(DEGREE_P + 1)]
    q = [1.0] + [sol[DEGREE_P + j] / FIT_END ** (2 * j) for j in range(1, DEGREE_Q + 1)]
    print(f"minimax relative error in doubles: {best[0]:.3g}")
    return np.array(p + q, dtype=np.float32)


def evaluate(c, a):
    """activation.h's float evaluation of |x| = a (a >= 0)"""
    p, q = c[: DEGREE_P + 1], c[DEGREE_P + 1 :]
    capped = np.minimum(a, END)
    z = capped * capped
    z2 = z * z
    z4 = z2 * z2
    pz = (p[0] + p[1] * z) + z2 * (p[2] + p[3] * z) + z4 * (p[4] + p[5] * z)
    qz = (q[0] + q[1] * z) + z2 * (q[2] + q[3] * z)
    t = (capped * pz) / qz
    return np.where(a < END, t, np.float32(1))


def errors(c, a):
    """the largest error over A: in ulps of tanh, absolute, and the largest value"""
    exact = np.tanh(a.astype(np.float64))
    got = evaluate(c, a).astype(np.float64)
    off = np.abs(got - exact)
    ulp = np.maximum(np.abs(exact), 1e-38) * 2.0**-24
    return (off / ulp).max(), off.max(), got.max()


def main():
    c = fit()
    c[0] = c[DEGREE_P + 1] = np.float32(1)
    every = np.arange(np.float32(0.5).view(np.int32), np.float32(9.5).view(np.int32),
                      dtype=np.int32).view(np.float32)
    ulps, absolute, largest = errors(c, every)
    print(f"every float of [0.5, 9.5]: {ulps:.2f} ulps, {absolute:.3g} absolute, largest {largest}")
    names = [f"p{i}" for i in range(DEGREE_P + 1)] + [f"q{j}" for j in range(DEGREE_Q + 1)]
    for name, value in zip(names, c):
        print(f"  {name} = {float(value).hex()}f  ({float(value):.9g})")


if __name__ == "__main__":
    main()
