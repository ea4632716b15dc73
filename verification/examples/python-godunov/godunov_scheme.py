#!/usr/bin/python3
"""A first-order Lagrangian Godunov scheme for elastic-plastic solids, speaking ep1d's scheme protocol.

Usage: godunov_scheme.py SCENE.json CELLS OUT.json
(ep1d verify scheme --command "/usr/bin/python3 godunov_scheme.py {scene} {cells} {out}" SCENE.json ...)

An example of an external code verified by `ep1d verify scheme`, written from the protocol alone
(README.md, "Verifying your solver"), in Python with numpy. It reads a scene in ep1d's scene format
(layers of uniform initial states, materials inline as objects, each layer's "cells" already set),
runs to t_end, and writes {"t", "cells": {"x", "dx", "rho", "u", "p", "s_xx", "material"}}.

The scheme: cells carry mass m, specific volume tau, velocity u, specific total energy E and the
deviator s_xx; nodes move with the velocity of the acoustic (two-impedance) Riemann solution between
their two cells,
    u* = (Z_L u_L + Z_R u_R + sigma_R - sigma_L) / (Z_L + Z_R),
    sigma* = (Z_R sigma_L + Z_L sigma_R + Z_L Z_R (u_R - u_L)) / (Z_L + Z_R),   Z = rho c,
with sigma* = 0 at a free surface, u* imposed at a wall or piston (sigma* from the one-sided
relation sigma* = sigma_K -+ Z_K (u* - u_K)), and the end cell's own (u, sigma) at a transmissive end. Forward Euler in time, CFL 0.5 on the elastic sound
speed. The deviator follows the hypo-elastic path, s -= (4/3) mu ln(rho_new / rho_old) (compression
makes it negative: sigma = s - p, tension positive), and is
returned to the yield surface |s| <= 2 Y0 / 3 after each step.
"""
import json
import sys

import numpy as np


def eos_arrays(materials, index):
    """Per-cell EOS parameters: kind (0 Mie-Grueneisen, 1 gas), rho0, a0, gamma0, slope, gamma, p_inf."""
    cols = {k: np.zeros(len(index)) for k in ("kind", "rho0", "a0", "g0", "slope", "gamma", "pinf", "mu", "sy")}
    for i, name in enumerate(index):
        m = materials[name]
        eos = m["eos"]
        if eos["type"] == "mie-gruneisen":
            cols["rho0"][i], cols["a0"][i], cols["g0"][i], cols["slope"][i] = eos["rho0"], eos["a0"], eos["gamma0"], eos["s"]
        else:
            cols["kind"][i] = 1.0
            cols["gamma"][i], cols["pinf"][i] = eos["gamma"], eos.get("p_inf", 0.0)
        cols["mu"][i] = m.get("shear_modulus", 0.0)
        y0 = m.get("yield_strength")
        cols["sy"][i] = np.inf if (y0 is None and cols["mu"][i] > 0) else 2.0 * (y0 or 0.0) / 3.0
    return cols


def linear(c, rho):
    """p = A + B e: A, B, dA/drho, dB/drho per cell."""
    mg = c["kind"] == 0.0
    rho0 = np.where(mg, c["rho0"], 1.0)
    eta = rho / rho0
    x = eta - 1.0
    d = eta - c["slope"] * x
    a_mg = c["rho0"] * c["a0"] ** 2 * x * (eta - 0.5 * c["g0"] * x) / d ** 2
    da_mg = c["a0"] ** 2 * (eta + (c["slope"] - c["g0"]) * x) / d ** 3
    A = np.where(mg, a_mg, -c["gamma"] * c["pinf"])
    B = np.where(mg, c["rho0"] * c["g0"], (c["gamma"] - 1.0) * rho)
    dA = np.where(mg, da_mg, 0.0)
    dB = np.where(mg, 0.0, c["gamma"] - 1.0)
    return A, B, dA, dB


def main(scene_file, cells, out_file):
    scene = json.load(open(scene_file))
    materials = scene["materials"]
    x_nodes, rho, u, p, s, names = [np.array([scene["layers"][0]["x"][0]])], [], [], [], [], []
    for layer in scene["layers"]:
        n = int(layer["cells"])
        x0, x1 = layer["x"]
        x_nodes.append(np.linspace(x0, x1, n + 1)[1:])
        init = layer["initial"]
        for key, arr in (("rho", rho), ("u", u), ("p", p), ("s_xx", s)):
            arr.append(np.full(n, float(init.get(key, 0.0))))
        names += [layer["material"]] * n
    x = np.concatenate(x_nodes)
    rho, u, p, s = (np.concatenate(a) for a in (rho, u, p, s))
    c = eos_arrays(materials, names)
    m = rho * np.diff(x)
    A, B, dA, dB = linear(c, rho)
    e = (p - A) / B
    E = e + 0.5 * u ** 2
    bl, br = scene["boundaries"]["left"], scene["boundaries"]["right"]
    t, t_end = 0.0, float(scene["t_end"])
    while t < t_end:
        A, B, dA, dB = linear(c, rho)
        e = E - 0.5 * u ** 2
        p = A + B * e
        c2 = dA + dB * e + (p - s) * B / rho ** 2 + 4.0 * c["mu"] / (3.0 * rho)
        if not np.all(c2 > 0):
            raise SystemExit("c^2 <= 0 in cell %d at t = %g" % (int(np.argmin(c2)), t))
        cs = np.sqrt(c2)
        z, sigma = rho * cs, s - p
        dt = min(0.5 * float(np.min(np.diff(x) / cs)), t_end - t)
        # Nodes: interior acoustic problems, then the two boundaries.
        zl, zr = z[:-1], z[1:]
        us = np.empty(len(x))
        ss = np.empty(len(x))
        us[1:-1] = (zl * u[:-1] + zr * u[1:] + sigma[1:] - sigma[:-1]) / (zl + zr)
        ss[1:-1] = (zr * sigma[:-1] + zl * sigma[1:] + zl * zr * (u[1:] - u[:-1])) / (zl + zr)
        for side, b, k in (("left", bl, 0), ("right", br, -1)):
            sign = -1.0 if side == "left" else 1.0  # sigma* = sigma_K + sign Z_K (u* - u_K)
            if b["type"] == "free":
                us[k] = u[k] - sign * sigma[k] / z[k]
                ss[k] = 0.0
            elif b["type"] == "transmissive":  # the cell against its own copy
                us[k] = u[k]
                ss[k] = sigma[k]
            elif b["type"] in ("wall", "piston"):
                us[k] = float(b.get("u", 0.0))
                ss[k] = sigma[k] + sign * z[k] * (us[k] - u[k])
            else:
                raise SystemExit("boundary type %r is not supported by this example" % b["type"])
        rho_old = rho
        tau = 1.0 / rho + dt / m * (us[1:] - us[:-1])
        u = u + dt / m * (ss[1:] - ss[:-1])
        E = E + dt / m * (ss[1:] * us[1:] - ss[:-1] * us[:-1])
        x = x + dt * us
        rho = 1.0 / tau
        s = np.clip(s - (4.0 / 3.0) * c["mu"] * np.log(rho / rho_old), -c["sy"], c["sy"])
        t += dt
    A, B, _, _ = linear(c, rho)
    p = A + B * (E - 0.5 * u ** 2)
    out = {"t": t, "cells": {"x": (0.5 * (x[1:] + x[:-1])).tolist(), "dx": np.diff(x).tolist(), "rho": rho.tolist(),
                             "u": u.tolist(), "p": p.tolist(), "s_xx": s.tolist(), "material": names}}
    with open(out_file, "w") as f:
        json.dump(out, f)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit("usage: godunov_scheme.py SCENE.json CELLS OUT.json")
    main(sys.argv[1], int(sys.argv[2]), sys.argv[3])
