"""Summary of studies/deployment-robustness.toml: reads OUT_DIR/runs.csv of `suspsim sweep` and
prints markdown tables of

- per controller: the runs, how each ended (reached_end or the stop reason), and the median,
  95th percentile and maximum of the RMS heave acceleration z_s'' and pitch acceleration psi''
  over the fault window 5.5-10 s, over the runs that reached the end;
- per draw, afppf-ftc against the best of the other laws: B is the smallest RMS over 5.5-10 s of
  backstepping, back-ppf and afppf among those that reached the end, and the ratio is
  afppf-ftc's RMS over B (for z_s'' and psi'' separately): its median, 95th percentile and
  maximum, and the share of draws with a ratio <= 0.319 and <= 0.5 (over the draws with a
  ratio: afppf-ftc and at least one of the others reached the end);
- which PPF laws (back-ppf, afppf, afppf-ftc) stopped with a step-size collapse, in how many
  draws.

Percentiles are numpy's default (linear interpolation), as in the sweep's summary.md. The study
has one fault case ("on") and no grid, so a run is a draw.

usage: /usr/bin/python3 scripts/deployment_robustness.py OUT_DIR"""
import collections
import csv
import pathlib
import sys

import numpy as np

WINDOW = "5.5-10s"
METRICS = [("z_s''", f"rms_zs_ddot_m_per_s2@{WINDOW}", "m/s^2"),
           ("psi''", f"rms_pitch_ddot_rad_per_s2@{WINDOW}", "rad/s^2")]
REFERENCES = ["backstepping", "back-ppf", "afppf"]
CANDIDATE = "afppf-ftc"
PPF_LAWS = ["back-ppf", "afppf", "afppf-ftc"]
THRESHOLDS = [0.319, 0.5]
# statuses shown even when no run has them (docs/sweeps.md); others found are added after
STATUSES = ["reached_end", "step_size_collapse", "physically_invalid", "non_finite",
            "wall_time_budget", "invalid"]


def number(text):
    return float(text) if text != "" else float("nan")


def stats(values):
    """median, p95, max of a list (NaNs for an empty one)"""
    if not values:
        return [float("nan")] * 3
    a = np.asarray(values, dtype=float)
    return [np.percentile(a, 50), np.percentile(a, 95), a.max()]


def fmt(x):
    return "-" if np.isnan(x) else f"{x:.4g}"


def main(out_dir):
    with open(pathlib.Path(out_dir) / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    faults = {r["fault"] for r in rows}
    if len(faults) != 1:
        sys.exit(f"deployment_robustness: expected one fault case, found {sorted(faults)}")
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    statuses = STATUSES + sorted({r["status"] for r in rows} - set(STATUSES))
    # by_run[run][controller] = row
    by_run = collections.defaultdict(dict)
    for r in rows:
        by_run[int(r["run"])][r["controller"]] = r

    def finished(row):
        return row is not None and row["status"] == "reached_end"

    print(f"# Deployment robustness: `{out_dir}/runs.csv`\n")
    print(f"{len(by_run)} draws x {len(controllers)} controllers, fault {faults.pop()}; "
          f"RMS over {WINDOW} of the runs that reached the end.\n")

    print("## Per controller\n")
    head = ["controller", "runs"] + statuses
    for name, _, unit in METRICS:
        head += [f"RMS {name} p50", "p95", f"max ({unit})"]
    print("| " + " | ".join(head) + " |")
    print("|---|" + "---:|" * (len(head) - 1))
    for c in controllers:
        mine = [r for r in rows if r["controller"] == c]
        ended = collections.Counter(r["status"] for r in mine)
        cells = [c, str(len(mine))] + [str(ended[s]) for s in statuses]
        for _, column, _ in METRICS:
            cells += [fmt(x) for x in stats([number(r[column]) for r in mine if finished(r)])]
        print("| " + " | ".join(cells) + " |")

    print(f"\n## {CANDIDATE} over B = min({', '.join(REFERENCES)}), per draw\n")
    head = ["RMS", "draws with a ratio", "without", "p50", "p95", "max"]
    head += [f"ratio <= {t}" for t in THRESHOLDS]
    print("| " + " | ".join(head) + " |")
    print("|---|" + "---:|" * (len(head) - 1))
    for name, column, _ in METRICS:
        ratios = []
        for cases in by_run.values():
            refs = [number(cases[c][column]) for c in REFERENCES if finished(cases.get(c))]
            if refs and finished(cases.get(CANDIDATE)):
                ratios.append(number(cases[CANDIDATE][column]) / min(refs))
        cells = [name, str(len(ratios)), str(len(by_run) - len(ratios))]
        cells += [fmt(x) for x in stats(ratios)]
        for t in THRESHOLDS:
            k = sum(x <= t for x in ratios)
            cells.append(f"{k} ({100.0 * k / len(ratios):.1f} %)" if ratios else "-")
        print("| " + " | ".join(cells) + " |")

    print("\n## Step-size collapses of the PPF laws\n")
    for c in PPF_LAWS:
        stops = sorted((int(r["draw"]), number(r["t_end_s"])) for r in rows
                       if r["controller"] == c and r["status"] == "step_size_collapse")
        if stops:
            where = ", ".join(f"{d} at t = {t:.4g} s" for d, t in stops[:20])
            print(f"- {c}: {len(stops)} draw(s): {where}" + (" ..." if len(stops) > 20 else ""))
        else:
            print(f"- {c}: none")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__.rsplit("\n\n", 1)[-1])
    main(sys.argv[1])
