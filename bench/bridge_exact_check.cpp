// The exact solver (laplace_young.hpp) against its own earlier results: rupture gaps and forces
// over a grid of the domain, written once by the solver as it was before its speed-up (commit
// 518d081: one Gauss-Kronrod pass per integral, scans and bracketing searches from scratch) to
// bench/bridge_exact_reference.csv. A faster solver must give the same bridges to within the
// solver's own accuracy (docs/bridge-models.md: standard against fine quadrature, 1.4e-14 in the
// force and 5e-15 in the rupture gap) and refuse the same inputs.
//   bench_bridge_exact_check write bench/bridge_exact_reference.csv   (the reference)
//   bench_bridge_exact_check check bench/bridge_exact_reference.csv   (exit 1 if off)
// Grid: sphere-sphere and sphere-wall, V^ in [1e-5, 0.1] by half decades, theta 0-60 deg by
// 7.5 deg, gaps u h_c^ for u = 0, 0.1, ..., 0.9, 0.95, 0.99, 0.999 (u = 0.999: next to the fold,
// where F(h) is steepest); unequal spheres R2 / R1 = 1.5, 2, 4 at V^ 1e-4, 1e-3, 1e-2 and
// theta 0-30 deg. Forces are compared at the reference's gap.

#include <cohesive/bridge/liquid/laplace_young.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using cohesive::BridgeGeometry;
using cohesive::LaplaceYoungSolver;

constexpr double deg = std::numbers::pi / 180.0;

// One pair of bodies: geometry code 0 sphere-sphere, 1 sphere-wall, 2 unequal (ratio).
struct Case {
    int geometry;
    double ratio, volume_hat, theta_deg;
};

std::vector<Case> grid() {
    std::vector<Case> cases;
    for (const int g : {0, 1})
        for (int iv = 0; iv <= 8; ++iv)
            for (int it = 0; it <= 8; ++it)
                cases.push_back({g, 1.0, 1e-5 * std::pow(10.0, 0.5 * iv), 7.5 * it});
    for (const double r : {1.5, 2.0, 4.0})
        for (const double v : {1e-4, 1e-3, 1e-2})
            for (const double t : {0.0, 10.0, 20.0, 30.0})
                cases.push_back({2, r, v, t});
    return cases;
}

LaplaceYoungSolver solve(const Case& c) {
    const double theta = c.theta_deg * deg;
    if (c.geometry == 2)
        return LaplaceYoungSolver::unequal_spheres(c.ratio, c.volume_hat, theta);
    return LaplaceYoungSolver(c.geometry == 0 ? BridgeGeometry::sphere_sphere
                                              : BridgeGeometry::sphere_wall,
                              c.volume_hat, theta);
}

constexpr double fractions[] = {0.0, 0.1, 0.2, 0.3,  0.4,  0.5,  0.6,
                                0.7, 0.8, 0.9, 0.95, 0.99, 0.999};

// One line per case: geometry ratio V^ theta h_c (or "refused") then gap force pairs.
int write(const char* path) {
    std::FILE* out = std::fopen(path, "w");
    if (!out)
        return 2;
    std::fprintf(out, "# bench_bridge_exact_check write: geometry ratio V^ theta_deg h_c^ "
                      "(gap_hat force_hat)...\n");
    for (const Case& c : grid()) {
        std::fprintf(out, "%d %.17g %.17g %.17g", c.geometry, c.ratio, c.volume_hat, c.theta_deg);
        try {
            const LaplaceYoungSolver s = solve(c);
            std::fprintf(out, " %.17g", s.rupture_gap_hat());
            for (const double u : fractions) {
                const double h = u * s.rupture_gap_hat();
                std::fprintf(out, " %.17g %.17g", h, s.at_gap(h).force_hat);
            }
        } catch (const cohesive::invalid_parameter&) {
            std::fprintf(out, " refused");
        }
        std::fprintf(out, "\n");
    }
    return std::fclose(out) == 0 ? 0 : 2;
}

double relative(double a, double b) {
    return std::abs(a - b) / std::abs(b);
}

int check(const char* path) {
    std::ifstream in(path);
    if (!in)
        return 2;
    std::string line;
    double worst_gap = 0.0, worst_force = 0.0, worst_force_near_fold = 0.0;
    int cases = 0, points = 0, mismatched_refusals = 0;
    std::string where_gap, where_force;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream row(line);
        Case c{};
        std::string hc_text;
        row >> c.geometry >> c.ratio >> c.volume_hat >> c.theta_deg >> hc_text;
        ++cases;
        std::ostringstream name;
        name << "geometry " << c.geometry << " ratio " << c.ratio << " V^ = " << c.volume_hat
             << " theta = " << c.theta_deg;
        const bool refused = hc_text == "refused";
        try {
            const LaplaceYoungSolver s = solve(c);
            if (refused) {
                ++mismatched_refusals;
                std::printf("solved, was refused: %s\n", name.str().c_str());
                continue;
            }
            const double e = relative(s.rupture_gap_hat(), std::stod(hc_text));
            if (e > worst_gap) {
                worst_gap = e;
                where_gap = name.str();
            }
            double h = 0.0, f = 0.0;
            for (int k = 0; row >> h >> f; ++k) {
                ++points;
                const double ef = relative(s.at_gap(h).force_hat, f);
                if (fractions[k] > 0.95) {
                    worst_force_near_fold = std::max(worst_force_near_fold, ef);
                } else if (ef > worst_force) {
                    worst_force = ef;
                    where_force = name.str() + " u = " + std::to_string(fractions[k]);
                }
            }
        } catch (const cohesive::invalid_parameter&) {
            if (!refused) {
                ++mismatched_refusals;
                std::printf("refused, was solved: %s\n", name.str().c_str());
            }
        }
    }
    std::printf("%d cases, %d forces\n", cases, points);
    std::printf("rupture gap: max relative difference %.3g (%s)\n", worst_gap, where_gap.c_str());
    std::printf("force, u <= 0.95: max relative difference %.3g (%s)\n", worst_force,
                where_force.c_str());
    std::printf("force, u = 0.99 and 0.999: max relative difference %.3g\n", worst_force_near_fold);
    std::printf("refusals that differ: %d\n", mismatched_refusals);
    // The solver's documented accuracy (self-convergence, docs/bridge-models.md), with room for
    // the two solvers' independent errors of that size. Over this wider grid standard and fine
    // quadrature differ by up to 3.7e-13 in h_c^ and 2.1e-13 in F^ (V^ = 0.01-0.1 at the wall,
    // 37.5-52.5 deg), so the bound is tighter than the solver's own accuracy there.
    const bool ok = cases > 0 && worst_gap <= 2e-14 && worst_force <= 3e-14 &&
                    worst_force_near_fold <= 3e-14 && mismatched_refusals == 0;
    std::printf("%s\n", ok ? "agrees" : "DIFFERS");
    return ok ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    if (argc == 3 && std::strcmp(argv[1], "write") == 0)
        return write(argv[2]);
    if (argc == 3 && std::strcmp(argv[1], "check") == 0)
        return check(argv[2]);
    std::fprintf(stderr, "usage: bench_bridge_exact_check write|check FILE\n");
    return 2;
}
