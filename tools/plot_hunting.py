#!/usr/bin/env python3
"""plot_hunting.py -- plots of a `wheelrail hunting` output directory.

usage: plot_hunting.py DIR

Writes DIR/response.png (y(t), psi(t) below and above the critical speed, with the
lateral wheel forces), DIR/damping.png (damping ratio of the linear modes and the
nonlinear logarithmic decrement against speed) and DIR/cycles.png (limit-cycle
amplitude and flange force against speed), each from the CSV files present.
PNGs are written atomically.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from wrplot import save_png  # noqa: E402


def save(fig, path):
    save_png(fig, path, 100)


def read(path):
    return np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True, dtype=None,
                                       encoding="utf-8"))


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    d = argv[1]
    f = [os.path.join(d, n) for n in ("response_below.csv", "response_above.csv")]
    if all(os.path.exists(p) for p in f):
        fig, axes = plt.subplots(3, 2, figsize=(13, 10), constrained_layout=True, sharex="col")
        for col, (p, title) in enumerate(zip(f, ("below the critical speed", "above the critical speed"))):
            t = read(p)
            axes[0, col].plot(t["t_s"], t["y_mm"], "b-")
            axes[0, col].set_ylabel("y [mm]")
            axes[0, col].set_title(title)
            axes[1, col].plot(t["t_s"], t["psi_mrad"], "r-")
            axes[1, col].set_ylabel("psi [mrad]")
            names = t.dtype.names
            for n, lab in (("fy_total_left_N", "left wheel"), ("fy_total_right_N", "right wheel")):
                if n in names:
                    axes[2, col].plot(t["t_s"], t[n] * 1e-3, label=lab)
            axes[2, col].set_ylabel("lateral wheel-rail force [kN]")
            axes[2, col].set_xlabel("t [s]")
            axes[2, col].legend(fontsize=8)
            for ax in axes[:, col]:
                ax.grid(True, alpha=0.3)
        save(fig, os.path.join(d, "response.png"))
    p1, p2 = os.path.join(d, "damping.csv"), os.path.join(d, "logdec.csv")
    if os.path.exists(p1) or os.path.exists(p2):
        fig, ax = plt.subplots(figsize=(9, 5), constrained_layout=True)
        if os.path.exists(p1):
            t = read(p1)
            for mode in sorted(set(t["mode"])):
                s = t[t["mode"] == mode]
                ax.plot(s["speed_kmh"], s["zeta"], ".-", label=f"linear, mode {mode}: zeta")
        if os.path.exists(p2):
            t = read(p2)
            ax.plot(t["speed_kmh"], t["logdec"] / (2 * np.pi), "ks-", ms=4,
                    label="nonlinear: log decrement / 2 pi")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("speed [km/h]")
        ax.set_ylabel("damping")
        ax.set_ylim(-0.5, 1.0)
        ax.legend(fontsize=8)
        ax.grid(True, alpha=0.3)
        save(fig, os.path.join(d, "damping.png"))
    p = os.path.join(d, "cycles.csv")
    if os.path.exists(p):
        t = read(p)
        if t.size and "speed_kmh" in (t.dtype.names or ()):
            fig, ax = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True)
            ax[0].plot(t["speed_kmh"], t["y_amp_mm"], "bo-")
            ax[0].set_xlabel("speed [km/h]")
            ax[0].set_ylabel("limit-cycle amplitude of y [mm]")
            ax[1].plot(t["speed_kmh"], t["fy_max_kN"], "ro-", label="max lateral wheel force")
            ax[1].plot(t["speed_kmh"], t["fy_flange_max_kN"], "ks--", label="max flange force")
            ax[1].set_xlabel("speed [km/h]")
            ax[1].set_ylabel("[kN]")
            ax[1].legend(fontsize=8)
            for a in ax:
                a.grid(True, alpha=0.3)
            save(fig, os.path.join(d, "cycles.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
