#!/usr/bin/env python3
"""Groups `perf report --no-children --sort dso,symbol --stdio` self time into the parts of a
safire fluidized-bed step: gas (SIMPLE, pressure solver, voidage and drag coupling), contacts
(the engine's force loops and the contact law they inline), neighbour search (the rebuild, the
cell grid), integration and force gathering (Engine::step), OpenMP's waiting threads (libgomp),
kernel, other.
    perf report ... | perf_split.py
"""
import re
import sys

PARTS = [  # matched against the symbol without its template arguments; first match wins
    ("gas", re.compile(r"safire::gas::|Eigen::(Sparse|ConjugateGradient|internal::conservative_sparse|"
                       r"SimplicialLDLT|SimplicialCholesky|DiagonalPreconditioner|internal::sparse|"
                       r"internal::conjugate_gradient)")),
    ("contacts", re.compile(r"Engine::(compute_forces|pair_slot_force|wall_slot_force|"
                            r"forces_and_liquid_bridges)|cohesive::(Contact|Coulomb|"
                            r"LinearSpringDashpot|ContactLaw|Interaction|detail::sin_cos)|sincos")),
    ("neighbour search", re.compile(r"Engine::(rebuild|pairs_within_cutoff|walls_within_cutoff)|"
                                    r"CellGrid")),
    ("integration and force gathering", re.compile(r"Engine::step")),
    ("OpenMP waiting (libgomp)", re.compile(r"^libgomp")),
    ("kernel", re.compile(r"\[k\]")),
]


def without_template_arguments(symbol):
    while True:
        stripped = re.sub(r"<[^<>]*>", "", symbol)
        if stripped == symbol:
            return symbol
        symbol = stripped


def main():
    shares = {name: 0.0 for name, _ in PARTS}
    shares["other"] = 0.0
    for line in sys.stdin:
        m = re.match(r"\s*([0-9.]+)%\s+(\S+)\s+(\[.\].*)", line)
        if not m:
            continue
        share = float(m.group(1))
        symbol = m.group(2) + " " + without_template_arguments(m.group(3))
        part = next((name for name, pattern in PARTS if pattern.search(symbol)), "other")
        shares[part] += share
    for name, share in shares.items():
        print(f"{name:34s} {share:6.1f} %")


if __name__ == "__main__":
    main()
