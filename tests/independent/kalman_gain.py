"""The Kalman filter's steady-state covariance and gain against an independent solver: scipy's
solve_discrete_are (a different implementation of the Schur method from SLICOT's SB02OD) on the
same discrete model. Fails unless P and K agree to 1e-8 relative (Frobenius norm) for every
design kalman_design_dump writes, and there are some."""
import json
import subprocess
import sys

import numpy as np
from scipy.linalg import solve_discrete_are

out = subprocess.run([sys.argv[1]], check=True, capture_output=True, text=True).stdout
designs = json.loads(out)["designs"]
if not designs:
    sys.exit("kalman_gain: no design to check")
worst = 0.0
for n, d in enumerate(designs):
    a, c, q, r = (np.array(d[k]) for k in ("a", "c", "q", "r"))
    p_ours, k_ours = np.array(d["p"]), np.array(d["k"])
    p = solve_discrete_are(a.T, c.T, q, r)
    k = p @ c.T @ np.linalg.inv(c @ p @ c.T + r)
    err_p = np.linalg.norm(p - p_ours) / np.linalg.norm(p)
    err_k = np.linalg.norm(k - k_ours) / np.linalg.norm(k)
    print(f"design {n}: {c.shape[0]} channels, |dP|/|P| = {err_p:.2e}, |dK|/|K| = {err_k:.2e}")
    worst = max(worst, err_p, err_k)
if worst > 1e-8:
    sys.exit(f"kalman_gain: worst relative difference {worst:.2e} > 1e-8")
print(f"kalman_gain: {len(designs)} designs agree, worst {worst:.2e}")
