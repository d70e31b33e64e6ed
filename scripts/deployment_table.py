"""The table of docs/deployment.md: every controller on every deployment scenario, in the ideal
chain (the scenario the deployment file was made from) and in the deployment chain. Runs
`suspsim run` for each and prints one markdown table per scenario.

usage: /usr/bin/python3 scripts/deployment_table.py BUILD/suspsim [WORK_DIR]"""
import json
import pathlib
import subprocess
import sys
import tempfile

CONTROLLERS = ["passive", "backstepping", "back-ppf", "afppf-printed", "afppf", "afppf-ftc"]
# The ISO case's fault, which its ideal scenario file does not have.
FRONT_FAULT = """
[[faults.front]]
start_s = 5.0
end_s = 10.0
effectiveness = 0.5
bias = 200.0
"""
# (deployment file, ideal scenario, window)
CASES = [
    ("scenarios/deployment/paper.toml", "paper", "5.5-10s"),
    ("scenarios/deployment/bump.toml", "scenarios/bump.toml", "bump"),
    ("scenarios/deployment/iso8608_c_72kmh_front_fault.toml", "iso+fault", "0-15s"),
]


ROOT = pathlib.Path(__file__).resolve().parent.parent


def run(cli, scenario, controller, out, sets=()):
    cmd = [cli, "run", scenario, "--controller", controller, "--out", str(out), "-q"]
    for s in sets:
        cmd += ["--set", s]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    # 0: reached the end; 3: stopped early with a named status (a result here)
    if done.returncode not in (0, 3):
        sys.exit(f"deployment_table: {' '.join(cmd)} exited {done.returncode}: {done.stderr}")
    return json.loads((out / "summary.json").read_text())


def verdict(summary, window, ideal, passive):
    """holds: no more envelope exits than in the ideal chain and RMS z_s'' within 2x the ideal
    chain's; diverges: the
    actuators saturated over half the window (both axles together) and the body shakes more
    than the passive car's; stops: the run ended early; degrades: anything between."""
    if summary["status"]["reason"] != "reached_end":
        return "stops"
    m = next(w for w in summary["metrics"] if w["window"] == window)
    rms = m["rms_zs_ddot_m_per_s2"]
    saturated = (m["saturation_time_front_s"] + m["saturation_time_rear_s"]) / 2.0
    if saturated > 0.5 * (m["end_s"] - m["start_s"]) and rms > passive:
        return "diverges"
    if len(summary["envelope_exits"]) <= len(ideal["envelope_exits"]) and rms <= 2.0 * rms_of(
            ideal, window):
        return "holds"
    return "degrades"


def rms_of(summary, window):
    return next(w for w in summary["metrics"] if w["window"] == window)["rms_zs_ddot_m_per_s2"]


def cells(summary, window):
    status = summary["status"]
    m = next(w for w in summary["metrics"] if w["window"] == window)
    ended = status["reason"] if status["reason"] != "reached_end" else "end"
    where = "" if status["reason"] == "reached_end" else f" at {status['t_s']:.2f} s"
    exits = len(summary["envelope_exits"])
    worst = max((e["worst_ratio"] for e in summary["envelope_exits"]), default=0.0)
    air = summary.get("plant_events")
    airborne = (f"{air['front']['airborne_time_s']:.2f} / {air['rear']['airborne_time_s']:.2f}"
                if air else "-")
    sat = m["saturation_time_front_s"] + m["saturation_time_rear_s"]
    return [f"{ended}{where}", f"{m['rms_zs_ddot_m_per_s2']:.3g}",
            f"{m['rms_pitch_ddot_rad_per_s2']:.3g}", f"{exits}" + (f" ({worst:.3g}x)" if exits else ""),
            f"{max(m['peak_abs_rsd_front'], m['peak_abs_rsd_rear']):.2f}", airborne, f"{sat:.2f}"]


def main():
    cli = str(pathlib.Path(sys.argv[1]).resolve())
    work = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp())
    work.mkdir(parents=True, exist_ok=True)
    iso = work / "iso8608_c_72kmh_front_fault_ideal.toml"
    iso.write_text((ROOT / "scenarios/iso8608_c_72kmh.toml").read_text() + FRONT_FAULT)
    found = 0
    for deployed_file, ideal, window in CASES:
        ideal = str(iso) if ideal == "iso+fault" else ideal
        print(f"\n### {pathlib.Path(deployed_file).name} (window {window})\n")
        print("| controller | chain | verdict | status | RMS z_s'' (m/s^2) | RMS psi'' (rad/s^2) | "
              "envelope exits (worst) | peak RSD | airborne f / r (s) | saturated f + r (s) |")
        print("|---|---|---|---|---:|---:|---|---:|---:|---:|")
        passive_rms = None
        stem = pathlib.Path(deployed_file).stem
        for c in CONTROLLERS:
            rows = [("ideal", run(cli, ideal, c, work / f"i_{stem}_{c}")),
                    # the deployment chain with the exact state: what the estimate costs
                    ("deployed, exact state",
                     run(cli, deployed_file, c, work / f"s_{stem}_{c}", ["sensors.feedback=state"])),
                    ("deployed", run(cli, deployed_file, c, work / f"d_{stem}_{c}"))]
            if c == "passive":
                passive_rms = rms_of(rows[2][1], window)
            for chain, summary in rows:
                v = "-" if chain == "ideal" else verdict(summary, window, rows[0][1], passive_rms)
                print(f"| {c} | {chain} | {v} | " + " | ".join(cells(summary, window)) + " |")
                found += 1
    if found != 3 * len(CASES) * len(CONTROLLERS):
        sys.exit(f"deployment_table: {found} runs, expected {3 * len(CASES) * len(CONTROLLERS)}")


if __name__ == "__main__":
    main()
