#!/usr/bin/env python3
"""plot_geometry.py -- plot a wheelrail geometry table.

usage: plot_geometry.py TABLE.csv WHEEL.txt RAIL.txt OUT.png

TABLE.csv is the output of `wheelrail geometry` (one row per contact point);
WHEEL.txt and RAIL.txt are the placed profiles in their local coordinates
(plain y_mm z_mm tables).  Draws the contact points on the two profiles
(right side, coloured by the lateral displacement) and delta_r, the contact
angles and the roll angle against y; positions where a wheel's primary
contact is past its flank's steepest point (flange column: climb, beyond the
derailment limit; tip; over) are ringed on the delta_r curve.  Writes OUT.png
atomically.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from wrplot import save_png  # noqa: E402


def read_table(path):
    data = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    return np.atleast_1d(data)


def read_profile(path):
    return np.loadtxt(path, comments="#")


def main(argv):
    if len(argv) != 5:
        sys.stderr.write(__doc__)
        return 2
    table, wheel_path, rail_path, out = argv[1:]
    t = read_table(table)
    wheel = read_profile(wheel_path)
    rail = read_profile(rail_path)
    ok = t["contact"] > 0
    t = t[ok]
    fig, axes = plt.subplots(3, 2, figsize=(12, 12), constrained_layout=True)
    cmap = plt.get_cmap("viridis")
    ys = t["y_mm"]
    norm = plt.Normalize(ys.min() if len(ys) else 0, ys.max() if len(ys) else 1)

    ax = axes[0, 0]
    ax.plot(wheel[:, 0], wheel[:, 1], "k-", lw=1)
    for side, marker in (("right", "o"), ("left", "^")):
        s = t[t["side"] == side]
        ax.scatter(s["y_wheel_mm"], s["z_wheel_mm"], c=s["y_mm"], cmap=cmap, norm=norm,
                   marker=marker, s=14, label=f"{side} wheel")
    ax.invert_yaxis()
    ax.set_xlabel("y wheel [mm] (local, flange at y < 0)")
    ax.set_ylabel("z wheel [mm] (toward the flange tip)")
    ax.set_title("contact points on the wheel")
    ax.legend(fontsize=8)
    ax.set_aspect("auto")

    ax = axes[0, 1]
    ax.plot(rail[:, 0], rail[:, 1], "k-", lw=1)
    for side, marker in (("right", "o"), ("left", "^")):
        s = t[t["side"] == side]
        sc = ax.scatter(s["y_rail_mm"], s["z_rail_mm"], c=s["y_mm"], cmap=cmap, norm=norm,
                        marker=marker, s=14, label=f"{side} rail")
    ax.invert_yaxis()
    ax.set_xlabel("y rail [mm] (local, gauge side at y < 0)")
    ax.set_ylabel("z rail [mm] (down)")
    ax.set_title("contact points on the rail")
    ax.legend(fontsize=8)
    fig.colorbar(sc, ax=axes[0, 1], label="lateral displacement y [mm]")

    prim = t[t["contact"] == 1]
    right = prim[prim["side"] == "right"]
    left = prim[prim["side"] == "left"]

    ax = axes[1, 0]
    ax.plot(right["y_mm"], right["delta_r_mm"], "b.-", ms=3)
    ax.set_xlabel("y [mm]")
    ax.set_ylabel("delta r = r_left - r_right [mm]")
    ax.set_title("rolling radius difference")
    ax.grid(True, alpha=0.3)
    if "flange" in (prim.dtype.names or ()):
        for zone, col in (("climb", "orange"), ("tip", "red"), ("over", "purple")):
            z = prim[prim["flange"] == zone]
            if len(z):
                ax.plot(z["y_mm"], z["delta_r_mm"], "o", mfc="none", color=col, ms=6,
                        label=f"flange {zone}")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)

    ax = axes[1, 1]
    for side, s, col in (("right", t[t["side"] == "right"], "b"), ("left", t[t["side"] == "left"], "r")):
        ax.plot(s["y_mm"], s["angle_mrad"], col + ".", ms=3, label=side)
    ax.set_xlabel("y [mm]")
    ax.set_ylabel("contact angle [mrad]")
    ax.set_title("contact angles (all contact points)")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)

    ax = axes[2, 0]
    ax.plot(right["y_mm"], right["roll_mrad"], "k.-", ms=3)
    ax.set_xlabel("y [mm]")
    ax.set_ylabel("roll [mrad]")
    ax.set_title("wheelset roll angle")
    ax.grid(True, alpha=0.3)

    ax = axes[2, 1]
    ax.plot(right["y_mm"], right["y_wheel_mm"], "b.", ms=3, label="right, on the wheel")
    ax.plot(left["y_mm"], left["y_wheel_mm"], "r.", ms=3, label="left, on the wheel")
    ax.plot(right["y_mm"], right["x_mm"], "c.", ms=3, label="right, lead x")
    ax.plot(left["y_mm"], left["x_mm"], "m.", ms=3, label="left, lead x")
    ax.set_xlabel("y [mm]")
    ax.set_ylabel("[mm]")
    ax.set_title("primary contact position")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)

    yaw = t["yaw_mrad"][0] if len(t) else 0.0
    fig.suptitle(f"wheelrail geometry: {os.path.basename(table)} (yaw {yaw:g} mrad)")
    save_png(fig, out, 110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
