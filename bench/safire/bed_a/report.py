#!/usr/bin/env python3
"""Tables for docs/validation.md (safire-bed-a) from bed A's runs (bench/safire/bed_a/run.sh):
  - pressure_drop.csv of `safire run`: mean and RMS of the bed pressure drop per window,
    against the bed's weight less buoyancy per area (WEIGHT_PA, from run.json);
  - umf.csv of `safire umf`: the packed branch (drop below 0.6 of the plateau) as Ergun's
    a u + b u^2 with the voidage fitted, i.e. the voidage at which Ergun's equation (Mikami
    1998, Eq. 3.2, spheres) gives the branch the run measured, and that voidage's u_mf.
    report.py OUT_DIR WINDOW_S
"""
import csv
import json
import math
import sys

MU, RHO_F, RHO_P, D, G = 1.75e-5, 1.15, 2650.0, 1.0e-3, 9.81  # Table 3.3, air


def rows(path):
    with open(path) as f:
        return [(float(r[0]), float(r[1]), float(r[2])) for r in list(csv.reader(f))[1:]]


def ergun_drop_per_height(u, eps):
    return (150.0 * MU * (1 - eps) ** 2 / (eps ** 3 * D ** 2) * u +
            1.75 * RHO_F * (1 - eps) / (eps ** 3 * D) * u * u)


def ergun_umf(eps):
    a = 1.75 * RHO_F * (1 - eps) / (eps ** 3 * D)
    b = 150.0 * MU * (1 - eps) ** 2 / (eps ** 3 * D ** 2)
    c = (1 - eps) * (RHO_P - RHO_F) * G
    return (-b + math.sqrt(b * b + 4 * a * c)) / (2 * a)


def main():
    out, window = sys.argv[1], float(sys.argv[2])
    run = json.load(open(f"{out}/run.json"))
    weight = run["bed_weight_per_area"]
    s = rows(f"{out}/pressure_drop.csv")
    print(f"bed weight less buoyancy per area {weight:.1f} Pa\n")
    print("| window (s) | mean dp (Pa) | mean / weight | RMS dp (Pa) | min - max (Pa) |")
    print("|---|---|---|---|---|")
    t, end = 0.0, s[-1][0]
    while t + window <= end + 1e-6:
        dp = [x[2] for x in s if t <= x[0] < t + window]
        mean = sum(dp) / len(dp)
        rms = math.sqrt(sum((p - mean) ** 2 for p in dp) / len(dp))
        print(f"| {t:.2f}-{t + window:.2f} | {mean:.1f} | {mean / weight:.3f} | {rms:.1f} | "
              f"{min(dp):.0f} - {max(dp):.0f} |")
        t += window
    try:
        umf = json.load(open(f"{out}/umf.json"))
        s = rows(f"{out}/umf.csv")
    except (OSError, ValueError):
        return
    plateau, height = umf["plateau_pressure_drop"], None
    # The packed branch: 40 bins of u0 as safire's find_umf takes them, those below 0.6 plateau.
    bins = {}
    for _, u, dp in s:
        bins.setdefault(min(39, int(u / 1.2 * 40)), []).append((u, dp))
    branch = [(sum(u for u, _ in b) / len(b), sum(p for _, p in b) / len(b))
              for b in bins.values()]
    branch = [(u, p) for u, p in branch if u > 0 and p < 0.6 * plateau]
    # Bed height from its mass at the fitted voidage: H = W / ((1 - eps) (rho_p - rho_f) g).
    best = None
    for k in range(300, 601):
        eps = k / 1000.0
        height = weight / ((1 - eps) * (RHO_P - RHO_F) * G)
        err = sum((p - ergun_drop_per_height(u, eps) * height) ** 2 for u, p in branch)
        best = min(best or (err, eps), (err, eps))
    eps = best[1]
    print(f"\nu_mf run: umf {umf['umf']:.3f} m/s, plateau {plateau:.1f} Pa, "
          f"{len(branch)} packed bins (u0 {min(u for u, _ in branch):.3f}-"
          f"{max(u for u, _ in branch):.3f} m/s)")
    print(f"packed branch = Ergun at voidage {eps:.3f} (Ergun's u_mf there {ergun_umf(eps):.3f} m/s)")


if __name__ == "__main__":
    main()
