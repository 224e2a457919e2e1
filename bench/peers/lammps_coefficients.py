#!/usr/bin/env python3
"""Prints the LAMMPS pair_style granular coefficients of in.intruder_drag.lammps from the
materials and pair table of the peer scene (the values of in.intruder_drag.liggghts).

usage: lammps_coefficients.py
Mapping (docs/dem-engine.md, "LAMMPS peer"): E = 2 Y* with nu = 0, k_t = 8 G*, Tsuji input
e_in with alpha(e_in) = sqrt(5) |beta(e)|, x_gt = sqrt(4 G* / Y*)."""
import math

YOUNGS = {"grain": 4.14e6, "intruder": 1.96e9, "wall": 0.64e11}  # Pa
POISSON = {"grain": 0.50, "intruder": 0.29, "wall": 0.23}
PAIRS = {  # (restitution, friction)
    ("grain", "grain"): (0.30, 1.20),
    ("grain", "intruder"): (0.70, 1.80),
    ("intruder", "intruder"): (0.56, 0.57),
    ("grain", "wall"): (0.70, 0.40),
}


def tsuji_alpha(e):
    """LAMMPS damping tsuji: eta_n = alpha(e) sqrt(m* k_n)."""
    c = (1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218)
    return sum(k * e**n for n, k in enumerate(c))


def tsuji_input(alpha):
    """e_in in [0, 1] with tsuji_alpha(e_in) = alpha (alpha decreases with e_in there)."""
    lo, hi = 0.0, 1.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if tsuji_alpha(mid) > alpha else (lo, mid)
    return 0.5 * (lo + hi)


def main():
    print("# pair  E(=2Y*) e_in nu k_t(=8G*) x_gt mu")
    for (a, b), (e, mu) in PAIRS.items():
        ys = 1 / ((1 - POISSON[a] ** 2) / YOUNGS[a] + (1 - POISSON[b] ** 2) / YOUNGS[b])
        gs = 1 / (2 * (2 - POISSON[a]) * (1 + POISSON[a]) / YOUNGS[a] +
                  2 * (2 - POISSON[b]) * (1 + POISSON[b]) / YOUNGS[b])
        beta = math.log(e) / math.sqrt(math.log(e) ** 2 + math.pi**2)
        e_in = tsuji_input(math.sqrt(5) * abs(beta))
        print(f"{a}-{b}: hertz/material {2 * ys:.10g} {e_in:.10f} 0.0 tangential mindlin "
              f"{8 * gs:.10g} {math.sqrt(4 * gs / ys):.10f} {mu:.2f} damping tsuji")


if __name__ == "__main__":
    main()
