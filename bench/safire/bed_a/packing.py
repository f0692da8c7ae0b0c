#!/usr/bin/env python3
"""Packing of a settled 3D bed, from `safire lammps-data SCENE FILE` (atom_style sphere).

Prints, as JSON: the mean particle speed (how settled the bed is), the solid fraction of the interior (two diameters from the side walls, the
plate and the free surface; the fraction of a regular grid of sample points covered by a sphere,
as tests/safire/settled_bed.cpp measures it), the mean coordination number (overlapping pairs)
of the interior particles and of all particles, and the bed height.
    packing.py BED.data [SAMPLES_PER_AXIS]
"""
import json
import math
import sys
from collections import defaultdict


def read_spheres(path):
    """(x, y, z, r) of every atom, the box's upper corner and the atoms' speeds."""
    spheres, speeds, hi, section = [], [], [0.0, 0.0, 0.0], None
    with open(path) as f:
        for line in f:
            words = line.split()
            if len(words) == 4 and words[3] in ("xhi", "yhi", "zhi"):
                hi["xyz".index(words[3][0])] = float(words[1])
            elif line.startswith(("Atoms", "Velocities")):
                section = words[0]
            elif section == "Atoms" and len(words) == 7:
                d, x, y, z = float(words[2]), float(words[4]), float(words[5]), float(words[6])
                spheres.append((x, y, z, 0.5 * d))
            elif section == "Velocities" and len(words) == 7:
                speeds.append(math.sqrt(sum(float(w) ** 2 for w in words[1:4])))
    return spheres, hi, speeds


def main():
    spheres, hi, speeds = read_spheres(sys.argv[1])
    samples = int(sys.argv[2]) if len(sys.argv) > 2 else 50
    d = 2.0 * max(s[3] for s in spheres)
    cells = defaultdict(list)
    for k, (x, y, z, _) in enumerate(spheres):
        cells[(int(x // d), int(y // d), int(z // d))].append(k)

    def near(x, y, z):
        i, j, k = int(x // d), int(y // d), int(z // d)
        for a in (i - 1, i, i + 1):
            for b in (j - 1, j, j + 1):
                for c in (k - 1, k, k + 1):
                    yield from cells.get((a, b, c), ())

    top = max(s[2] for s in spheres)
    margin = 2.0 * d
    lo_c, hi_c = [margin] * 3, [hi[0] - margin, hi[1] - margin, top - margin]
    covered = 0
    for ix in range(samples):
        for iy in range(samples):
            for iz in range(samples):
                q = [lo_c[a] + (n + 0.5) * (hi_c[a] - lo_c[a]) / samples
                     for a, n in enumerate((ix, iy, iz))]
                covered += any((spheres[p][0] - q[0]) ** 2 + (spheres[p][1] - q[1]) ** 2 +
                               (spheres[p][2] - q[2]) ** 2 < spheres[p][3] ** 2
                               for p in near(*q))
    z_all, z_in, n_in = 0, 0, 0
    for k, (x, y, z, r) in enumerate(spheres):
        contacts = sum(1 for p in near(x, y, z) if p != k and
                       (spheres[p][0] - x) ** 2 + (spheres[p][1] - y) ** 2 +
                       (spheres[p][2] - z) ** 2 < (spheres[p][3] + r) ** 2)
        z_all += contacts
        if all(lo_c[a] < c < hi_c[a] for a, c in enumerate((x, y, z))):
            z_in += contacts
            n_in += 1
    volume = sum(4.0 / 3.0 * math.pi * s[3] ** 3 for s in spheres)
    print(json.dumps({
        "particles": len(spheres),
        "mean_speed_m_s": sum(speeds) / len(speeds),
        "max_speed_m_s": max(speeds),
        "bed_top_m": top,
        "mean_solid_fraction_below_top": volume / (hi[0] * hi[1] * top),
        "interior_solid_fraction": covered / samples ** 3,
        "interior_sample_points": samples ** 3,
        "interior_particles": n_in,
        "interior_mean_coordination": z_in / n_in,
        "mean_coordination_all": z_all / len(spheres),
    }, indent=1))


if __name__ == "__main__":
    main()
