"""The half car's linear-quadratic design (SLICOT's SB02OD with a cross term) against an
independent solver: scipy's solve_continuous_are(a, b, q, r, s=s) on the same matrices, and the
gain K = R^-1 (B' X + S') from scipy's X. Reads the JSON file the gtest LqrDesignJson writes
({"designs": [{"a", "b", "q", "r", "s", "x", "k"}, ...]}, matrices as lists of rows). Exits
non-zero when the file is missing or holds no design, or when X or K differ by more than 1e-9
relative (Frobenius norm).

    /usr/bin/python3 tests/python/lqr_scipy_check.py FILE
"""
import json
import sys

import numpy as np
from scipy.linalg import solve_continuous_are

TOLERANCE = 1e-9


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: lqr_scipy_check.py FILE")
    try:
        with open(argv[1], encoding="utf-8") as f:
            designs = json.load(f)["designs"]
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"lqr_scipy_check: cannot read the designs from {argv[1]}: {e}")
    if not designs:
        sys.exit("lqr_scipy_check: no design to check")
    worst = 0.0
    for n, d in enumerate(designs):
        a, b, q, r, s = (np.array(d[key], dtype=float) for key in ("a", "b", "q", "r", "s"))
        x_ours, k_ours = np.array(d["x"], dtype=float), np.array(d["k"], dtype=float)
        x = solve_continuous_are(a, b, q, r, s=s)
        k = np.linalg.solve(r, b.T @ x + s.T)
        err_x = np.linalg.norm(x - x_ours) / np.linalg.norm(x)
        err_k = np.linalg.norm(k - k_ours) / np.linalg.norm(k)
        poles = np.linalg.eigvals(a - b @ k_ours)
        print(f"design {n}: |dX|/|X| = {err_x:.2e}, |dK|/|K| = {err_k:.2e}, "
              f"slowest pole {poles.real.max():.4f} 1/s")
        if not poles.real.max() < 0.0:
            sys.exit(f"lqr_scipy_check: design {n}: A - B K is not stable")
        worst = max(worst, err_x, err_k)
    if not worst <= TOLERANCE:
        sys.exit(f"lqr_scipy_check: worst relative difference {worst:.2e} > {TOLERANCE:g}")
    print(f"lqr_scipy_check: {len(designs)} designs agree with scipy, worst {worst:.2e}")


if __name__ == "__main__":
    main(sys.argv)
