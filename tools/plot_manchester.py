#!/usr/bin/env python3
"""plot_manchester.py -- plots of a `wheelrail manchester` output directory.

usage: plot_manchester.py DIR

Reads DIR/<case>_<model>.csv, DIR/<case>_<model>_patches.csv, DIR/wheel.txt and
DIR/rail.txt and writes, for each sub-case:
  <case>_positions.png              contact points on the wheel and rail profiles, per model
  <case>_curves.png                 delta r, contact angle and area against y, all models
  <case>_<model>_<side>_patches.png one sheet per wheel and model: the patch shape and
                                    pressure at each of the 21 positions
and, when present (case A-2), <case>_<normal>_<tangential>_creep.png.
Every PNG is written atomically (temporary file, then rename).
"""
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
import numpy as np  # noqa: E402
from wrplot import save_png  # noqa: E402

MODELS = ["hertz", "multi-hertz", "semi-hertz", "kik-piotrowski", "exact"]
COLORS = {"hertz": "tab:blue", "multi-hertz": "tab:orange", "semi-hertz": "tab:green",
          "kik-piotrowski": "tab:red", "exact": "tab:purple"}


def save(fig, path):
    save_png(fig, path, 90)


def read_csv(path):
    d = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8",
                      missing_values="", filling_values=np.nan)
    return np.atleast_1d(d)


def positions(case, tables, wheel, rail, out):
    fig, axes = plt.subplots(1, 2, figsize=(13, 5), constrained_layout=True)
    axes[0].plot(wheel[:, 0], wheel[:, 1], "k-", lw=0.8)
    axes[1].plot(rail[:, 0], rail[:, 1], "k-", lw=0.8)
    for model, t in tables.items():
        t = t[t["contact"] > 0]
        for side, mk in (("right", "o"), ("left", "^")):
            s = t[t["side"] == side]
            axes[0].plot(s["y_wheel_mm"], s["z_wheel_mm"], mk, ms=4, mfc="none",
                         color=COLORS.get(model, "k"), label=f"{model}, {side}")
            axes[1].plot(s["y_rail_mm"], s["z_rail_mm"], mk, ms=4, mfc="none",
                         color=COLORS.get(model, "k"), label=f"{model}, {side}")
    axes[0].invert_yaxis()
    axes[1].invert_yaxis()
    axes[0].set_xlabel("y wheel [mm]")
    axes[0].set_ylabel("z wheel [mm]")
    axes[1].set_xlabel("y rail [mm]")
    axes[1].set_ylabel("z rail [mm]")
    axes[0].set_title(f"{case}: contact points on the wheel (local)")
    axes[1].set_title(f"{case}: contact points on the rail (local)")
    axes[1].legend(fontsize=7, ncol=2)
    save(fig, out)


def curves(case, tables, out):
    fig, axes = plt.subplots(2, 2, figsize=(13, 9), constrained_layout=True)
    for model, t in tables.items():
        col = COLORS.get(model, "k")
        t = t[t["contact"] > 0]
        prim_r = t[(t["side"] == "right") & (t["contact"] == 1)]
        axes[0, 0].plot(prim_r["y_mm"], prim_r["delta_r_mm"], ".-", color=col, label=model)
        for side, ls in (("right", "-"), ("left", "--")):
            s = t[t["side"] == side]
            for c in sorted(set(s["contact"])):
                sc = s[s["contact"] == c]
                lab = f"{model} {side} {c}" if c == 1 else None
                axes[0, 1].plot(sc["y_mm"], sc["angle_mrad"], ls, marker=".", color=col, lw=0.8,
                                label=lab)
                axes[1, 0].plot(sc["y_mm"], sc["area_mm2"], ls, marker=".", color=col, lw=0.8,
                                label=lab)
                axes[1, 1].plot(sc["y_mm"], sc["fn_N"] * 1e-3, ls, marker=".", color=col, lw=0.8,
                                label=lab)
    axes[0, 0].set_ylabel("delta r = r_left - r_right [mm]")
    axes[0, 1].set_ylabel("contact angle [mrad]")
    axes[1, 0].set_ylabel("contact area [mm^2]")
    axes[1, 1].set_ylabel("normal force [kN]")
    for ax in axes.flat:
        ax.set_xlabel("y [mm]")
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    axes[0, 1].legend(fontsize=6, ncol=2)
    fig.suptitle(f"{case}: solid right wheel, dashed left wheel; each contact point")
    save(fig, out)


def patch_sheet(case, model, side, patches, table, out):
    p = patches[patches["side"] == side] if len(patches) else patches
    fig, axes = plt.subplots(3, 7, figsize=(18, 8.5), constrained_layout=True)
    pmax = np.nanmax(p["pmax_MPa"]) if len(p) else 1.0
    norm = plt.Normalize(0.0, pmax)
    cmap = plt.get_cmap("inferno")
    for step in range(21):
        ax = axes.flat[step]
        q = p[p["step"] == step] if len(p) else p
        t = table[(table["step"] == step) & (table["side"] == side)]
        y = t["y_mm"][0] if len(t) else np.nan
        ax.set_title(f"y {y:.1f} mm", fontsize=8)
        ax.tick_params(labelsize=6)
        for c in sorted(set(q["contact"])) if len(q) else []:
            s = q[q["contact"] == c]
            xmin, xmax = np.min(s["xl_mm"]), np.max(s["xr_mm"])
            xs = np.linspace(xmin, xmax, 41)
            ue = np.concatenate([s["u_mm"] - 0.5 * s["du_mm"], [s["u_mm"][-1] + 0.5 * s["du_mm"][-1]]])
            xm = 0.5 * (s["xl_mm"] + s["xr_mm"])
            hl = 0.5 * (s["xr_mm"] - s["xl_mm"])
            xc = 0.5 * (xs[:-1] + xs[1:])
            arg = 1.0 - ((xc[None, :] - xm[:, None]) / hl[:, None]) ** 2
            P = np.where(arg > 0, s["pmax_MPa"][:, None] * np.sqrt(np.clip(arg, 0, None)), np.nan)
            # contact c's patch, drawn across u (horizontal) and x (vertical)
            off = float(t["y_rail_mm"][t["contact"] == c][0]) if np.any(t["contact"] == c) else 0.0
            ax.pcolormesh(ue + off, xs, P.T, cmap=cmap, norm=norm, shading="flat")
        ax.set_aspect("equal", adjustable="datalim")
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=axes, label="pressure [MPa]", shrink=0.6)
    fig.suptitle(f"{case}, {model}, {side} wheel: patches (horizontal: lateral, at the rail "
                 f"contact position y_rail [mm]; vertical: x [mm], rolling direction up)")
    save(fig, out)


def creep(case, name, t, out):
    fig, axes = plt.subplots(2, 3, figsize=(15, 8), constrained_layout=True)
    t = t[t["contact"] > 0]
    for side, ls in (("right", "-"), ("left", "--")):
        s = t[t["side"] == side]
        for c in sorted(set(s["contact"])):
            sc = s[s["contact"] == c]
            lab = f"{side} {c}"
            axes[0, 0].plot(sc["y_mm"], sc["xi"], ls, marker=".", label=lab)
            axes[0, 1].plot(sc["y_mm"], sc["eta"], ls, marker=".", label=lab)
            axes[0, 2].plot(sc["y_mm"], sc["phi_1pm"], ls, marker=".", label=lab)
            axes[1, 0].plot(sc["y_mm"], sc["fx_N"], ls, marker=".", label=lab)
            axes[1, 1].plot(sc["y_mm"], sc["fy_N"], ls, marker=".", label=lab)
            axes[1, 2].plot(sc["y_mm"], sc["mz_Nm"], ls, marker=".", label=lab)
    for ax, lab in zip(axes.flat, ["xi [-]", "eta [-]", "phi [1/m]", "Fx [N]", "Fy [N]", "Mz [N m]"]):
        ax.set_ylabel(lab)
        ax.set_xlabel("y [mm]")
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"{case} {name}: creepages and creep forces on the wheel (contact-patch frame)")
    save(fig, out)


def spacing(v):
    """The grid spacing of coordinates v: the most common positive difference
    of its sorted distinct values (FASTSIM strips and rows, exact elements)."""
    d = np.diff(np.unique(np.round(v, 6)))
    d = d[d > 1e-6]
    if len(d) == 0:
        return 0.1
    return float(np.median(d[d < 1.5 * np.min(d)]))


def traction_sheet(case, name, side, tr, table, out):
    q = tr[tr["side"] == side] if len(tr) else tr
    fig, axes = plt.subplots(3, 7, figsize=(18, 8.5), constrained_layout=True)
    mag = np.hypot(q["px_MPa"], q["py_MPa"]) if len(q) else np.array([1.0])
    norm = plt.Normalize(0.0, np.nanmax(mag) if len(mag) else 1.0)
    cmap = plt.get_cmap("viridis")
    for step in range(21):
        ax = axes.flat[step]
        s = q[q["step"] == step] if len(q) else q
        t = table[(table["step"] == step) & (table["side"] == side)]
        y = t["y_mm"][0] if len(t) else np.nan
        ax.set_title(f"y {y:.1f} mm", fontsize=8)
        ax.tick_params(labelsize=6)
        if len(s) == 0:
            continue
        off = np.zeros(len(s))
        for c in sorted(set(s["contact"])):
            sel = t["contact"] == c
            if np.any(sel):
                off[s["contact"] == c] = float(t["y_rail_mm"][sel][0])
        m = np.hypot(s["px_MPa"], s["py_MPa"])
        adh = s["state"] == "adhesion"
        colours = cmap(norm(m))
        colours[adh] = (0.75, 0.75, 0.75, 1.0)
        uu = s["u_mm"] + off
        xx = s["x_mm"]
        # each element (FASTSIM cell or boundary element) as its rectangle:
        # the lateral spacing per contact, the longitudinal one per row
        du = np.zeros(len(s))
        dx = np.zeros(len(s))
        for c in set(s["contact"]):
            sc = s["contact"] == c
            du[sc] = spacing(s["u_mm"][sc])
            for u in np.unique(s["u_mm"][sc]):
                row = sc & (s["u_mm"] == u)
                dx[row] = spacing(s["x_mm"][row])
        verts = [((u - a / 2, x - b / 2), (u + a / 2, x - b / 2), (u + a / 2, x + b / 2),
                  (u - a / 2, x + b / 2)) for u, x, a, b in zip(uu, xx, du, dx)]
        ax.add_collection(PolyCollection(verts, facecolors=colours, edgecolors="none"))
        ax.set_xlim(np.min(uu - du), np.max(uu + du))
        ax.set_ylim(np.min(xx - dx), np.max(xx + dx))
        ax.set_aspect("equal", adjustable="datalim")
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=axes, label="|tangential stress| [MPa]", shrink=0.6)
    fig.suptitle(f"{case}, {name}, {side} wheel: tangential stress in the slip area (colour), "
                 f"adhesion area grey; horizontal: lateral at y_rail [mm], vertical: x [mm]")
    save(fig, out)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    d = argv[1]
    wheel = np.loadtxt(os.path.join(d, "wheel.txt"), comments="#")
    rail = np.loadtxt(os.path.join(d, "rail.txt"), comments="#")
    for case in ("A1.1", "A1.2", "A2.1", "A2.2"):
        tables = {}
        for model in MODELS:
            f = os.path.join(d, f"{case}_{model}.csv")
            if os.path.exists(f):
                tables[model] = read_csv(f)
        if tables:
            positions(case, tables, wheel, rail, os.path.join(d, f"{case}_positions.png"))
            curves(case, tables, os.path.join(d, f"{case}_curves.png"))
            for model, t in tables.items():
                pf = os.path.join(d, f"{case}_{model}_patches.csv")
                if not os.path.exists(pf):
                    continue
                patches = read_csv(pf)
                for side in ("left", "right"):
                    patch_sheet(case, model, side, patches, t,
                                os.path.join(d, f"{case}_{model}_{side}_patches.png"))
        for f in sorted(glob.glob(os.path.join(d, f"{case}_*_*.csv"))):
            m = re.match(rf"{re.escape(case)}_(.+)_(.+)\.csv$", os.path.basename(f))
            if not m or m.group(2) in ("patches", "traction") or m.group(1).endswith("_fastsim"):
                continue
            t = read_csv(f)
            if "xi" in t.dtype.names:
                creep(case, f"{m.group(1)} + {m.group(2)}", t,
                      os.path.join(d, f"{case}_{m.group(1)}_{m.group(2)}_creep.png"))
                tf = os.path.join(d, f"{case}_{m.group(1)}_{m.group(2)}_traction.csv")
                if os.path.exists(tf):
                    tr = read_csv(tf)
                    for side in ("left", "right"):
                        traction_sheet(case, f"{m.group(1)} + {m.group(2)}", side, tr, t,
                                       os.path.join(d, f"{case}_{m.group(1)}_{m.group(2)}_{side}_traction.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
