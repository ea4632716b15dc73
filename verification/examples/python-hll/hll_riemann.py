#!/usr/bin/python3
"""A two-wave HLL Riemann solver for elastic-plastic solids, speaking ep1d's Riemann protocol.

An example of an external solver verified by `ep1d verify riemann --command`: it is written from
the protocol alone (README.md, "Verifying your solver"), in plain Python, and knows nothing of
ep1d's internals.

Protocol: one problem per line on stdin,
    {"name": ID, "left": STATE, "right": STATE},
    STATE = {"rho", "u", "p", "s_xx", "material": {"eos": {...}, "shear_modulus", "yield_strength"}};
one answer per line on stdout, in order: {"u_star", "sigma_star", "left_star", "right_star",
"lambda_left", "lambda_right", "plastic_left", "plastic_right"}, or {"error": MESSAGE}.

The model (solver/MODEL.md section 1): p(rho, e) = A(rho) + B(rho) e (Mie-Grueneisen, ideal or
stiffened gas), Cauchy stress sigma = s_xx - p, longitudinal elastic sound speed
c^2 = dA/drho + dB/drho e + (p - s) B / rho^2 + 4 mu / (3 rho), von Mises yield |s_xx| <= 2 Y0 / 3.

The solver: Harten-Lax-van Leer in mass coordinates (the Lagrangian form of the equations,
U = (tau, u, E) with tau = 1/rho, flux F = (-u, -sigma, -sigma u)), with the two waves at the
acoustic impedances Z_K = rho_K c_K (mass speeds -Z_L and +Z_R). The HLL state and flux give
    u*     = (Z_L u_L + Z_R u_R + sigma_R - sigma_L) / (Z_L + Z_R),
    sigma* = (Z_R sigma_L + Z_L sigma_R + Z_L Z_R (u_R - u_L)) / (Z_L + Z_R),
    tau*   = (Z_L tau_L + Z_R tau_R + u_R - u_L) / (Z_L + Z_R),
one specific volume for both sides. Each side's deviator follows the hypo-elastic path to it,
s*_K = s_K - (4/3) mu_K ln(rho* / rho_K), returned to its own yield surface; p*_K = s*_K - sigma*
keeps the stress continuous, and e*_K is the EOS inverse of (rho*, p*_K). The wave speeds reported
are u_L - c_L and u_R + c_R. It has no contact wave (rho* is one density for both materials) and no
plastic wave: it does not satisfy the Rankine-Hugoniot relations across each wave, and it is not
exact on shock-only problems. Its report card says so.
"""
import json
import math
import sys


class Eos:
    """p = A(rho) + B(rho) e with the derivatives the sound speed needs."""

    def __init__(self, spec):
        self.kind = spec["type"]
        if self.kind == "mie-gruneisen":
            self.rho0, self.a0 = float(spec["rho0"]), float(spec["a0"])
            self.gamma0, self.slope = float(spec["gamma0"]), float(spec["s"])
        elif self.kind in ("ideal-gas", "stiffened-gas"):
            self.gamma = float(spec["gamma"])
            self.p_inf = float(spec.get("p_inf", 0.0))
        else:
            raise ValueError("unknown EOS type " + repr(self.kind))

    def linear(self, rho):
        """(A, B, dA/drho, dB/drho) at rho."""
        if self.kind == "mie-gruneisen":
            eta = rho / self.rho0
            x = eta - 1.0
            d = eta - self.slope * x
            a = self.rho0 * self.a0 ** 2 * x * (eta - 0.5 * self.gamma0 * x) / d ** 2
            da = self.a0 ** 2 * (eta + (self.slope - self.gamma0) * x) / d ** 3
            return a, self.rho0 * self.gamma0, da, 0.0
        return -self.gamma * self.p_inf, (self.gamma - 1.0) * rho, 0.0, self.gamma - 1.0

    def energy(self, rho, p):
        a, b, _, _ = self.linear(rho)
        return (p - a) / b


class Material:
    def __init__(self, spec):
        if not isinstance(spec, dict):
            raise ValueError("materials must be inline objects")
        self.eos = Eos(spec["eos"])
        self.mu = float(spec.get("shear_modulus", 0.0))
        self.y0 = float(spec.get("yield_strength", 0.0))
        # Hypo-elastic (a shear modulus without a yield strength): no yield surface.
        self.s_yield = 2.0 * self.y0 / 3.0 if "yield_strength" in spec else math.inf
        if self.mu == 0.0:
            self.s_yield = 0.0

    def clamp(self, s):
        return max(-self.s_yield, min(self.s_yield, s))

    def beyond_yield(self, s):
        """Beyond the surface by more than round-off (ep1d's band: 1e-12 of 2 Y0/3 + mu)."""
        return abs(s) > self.s_yield + 1e-12 * (self.s_yield + self.mu)


class Side:
    def __init__(self, spec):
        self.m = Material(spec["material"])
        self.rho, self.u, self.p = float(spec["rho"]), float(spec["u"]), float(spec["p"])
        self.s = float(spec.get("s_xx", 0.0))
        self.e = self.m.eos.energy(self.rho, self.p)
        a, b, da, db = self.m.eos.linear(self.rho)
        c2 = da + db * self.e + (self.p - self.s) * b / self.rho ** 2 + 4.0 * self.m.mu / (3.0 * self.rho)
        if not c2 > 0.0:
            raise ValueError("c^2 <= 0")
        self.c = math.sqrt(c2)
        self.sigma = self.s - self.p
        self.z = self.rho * self.c


def solve(left, right):
    l, r = Side(left), Side(right)
    zl, zr = l.z, r.z
    u = (zl * l.u + zr * r.u + r.sigma - l.sigma) / (zl + zr)
    sigma = (zr * l.sigma + zl * r.sigma + zl * zr * (r.u - l.u)) / (zl + zr)
    tau = (zl / l.rho + zr / r.rho + r.u - l.u) / (zl + zr)
    if not tau > 0.0:
        raise ValueError("the HLL state has tau <= 0 (cavitation)")
    rho = 1.0 / tau
    out = {"u_star": u, "sigma_star": sigma, "lambda_left": l.u - l.c, "lambda_right": r.u + r.c}
    for key, side in (("left", l), ("right", r)):
        trial = side.s - (4.0 / 3.0) * side.m.mu * math.log(rho / side.rho)
        s = side.m.clamp(trial)
        p = s - sigma
        out[key + "_star"] = {"rho": rho, "u": u, "p": p, "s_xx": s, "e": side.m.eos.energy(rho, p)}
        out["plastic_" + key] = side.m.beyond_yield(trial)
    for v in (u, sigma, rho):
        if not math.isfinite(v):
            raise ValueError("a non-finite result")
    return out


def main():
    for line in sys.stdin:
        if not line.strip():
            continue
        try:
            problem = json.loads(line)
            answer = solve(problem["left"], problem["right"])
            if "name" in problem:
                answer = {"name": problem["name"], **answer}
        except (ValueError, KeyError, TypeError, ZeroDivisionError) as e:
            answer = {"error": str(e)}
        sys.stdout.write(json.dumps(answer) + "\n")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
