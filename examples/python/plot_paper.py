#!/usr/bin/env python3
"""Draws the sprung-mass heave and pitch of the paper scenario for passive, back-ppf and afppf
with the actuator fault, from the Python module (like the paper's figures 3 and 4).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/plot_paper.py out.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import suspsim  # noqa: E402


def main(out_path="paper_heave_pitch.png", duration_s=15.0):
    scenario = suspsim.scenario("paper")
    scenario["simulation.duration_s"] = duration_s
    fig, (ax_heave, ax_pitch) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    for controller in ("passive", "back-ppf", "afppf"):
        r = suspsim.simulate(scenario, controller=controller, fault=True)
        ax_heave.plot(r["t_s"], 1e3 * r["z_s_m"], label=controller, linewidth=0.8)
        ax_pitch.plot(r["t_s"], r["psi_rad"], label=controller, linewidth=0.8)
        rms = r.metrics["0-15s"]["rms_zs_ddot_m_per_s2"]
        print(f"{controller:>10}: rms heave acceleration {rms:.4f} m/s^2 (up to {duration_s} s)")
    ax_heave.set_ylabel("heave z_s (mm)")
    ax_pitch.set_ylabel("pitch psi (rad)")
    ax_pitch.set_xlabel("time (s)")
    for ax in (ax_heave, ax_pitch):
        ax.axvspan(5.0, 10.0, color="0.9", label="fault" if ax is ax_heave else None)
        ax.grid(True, linewidth=0.3)
    ax_heave.legend(loc="upper right")
    fig.suptitle("suspsim: paper scenario, actuator fault 5-10 s")
    fig.tight_layout()
    fig.savefig(out_path, dpi=120)
    print(f"wrote {out_path}")


if __name__ == "__main__":
    main(*sys.argv[1:2], *[float(a) for a in sys.argv[2:3]])
