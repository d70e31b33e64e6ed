"""The vehicle models' undamped eigenfrequencies from the dynamics the simulator integrates
(the Jacobian of Derivatives, in C++) against numpy's eigenvalues of M^-1 K, from the mass and
stiffness matrices the models declare. Reads the JSON file the gtest
VehicleModels.UndampedEigenfrequencies writes ({"quarter": {"mass", "stiffness",
"frequencies_of_dynamics_rad_per_s"}, "half": {...}, "full": {...}}). Exits non-zero when the file is missing,
a model is missing, or a frequency differs by more than 1e-9 relative.

    /usr/bin/python3 tests/python/modal_numpy_check.py FILE
"""
import json
import sys

import numpy as np

TOLERANCE = 1e-9
MODELS = ("quarter", "half", "full")


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: modal_numpy_check.py FILE")
    try:
        with open(argv[1], encoding="utf-8") as f:
            models = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"modal_numpy_check: cannot read {argv[1]}: {e}")
    for name in MODELS:
        if name not in models:
            sys.exit(f"modal_numpy_check: no model '{name}' in {argv[1]}")
        m = np.array(models[name]["mass"])
        k = np.array(models[name]["stiffness"])
        expected = np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(m, k)).real))
        measured = np.array(models[name]["frequencies_of_dynamics_rad_per_s"])
        if measured.shape != expected.shape:
            sys.exit(f"modal_numpy_check: {name}: {measured.size} frequencies, numpy has "
                     f"{expected.size}")
        error = np.max(np.abs(measured - expected) / expected)
        print(f"{name}: {np.round(expected / (2 * np.pi), 4)} Hz, worst relative error {error:.2e}")
        if not error <= TOLERANCE:
            sys.exit(f"modal_numpy_check: {name}: relative error {error:.3e} > {TOLERANCE}")


if __name__ == "__main__":
    main(sys.argv)
