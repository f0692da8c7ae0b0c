#pragma once
// Fixed particles for the gas coupling's tests (coupling.cpp, time_averages.cpp):
// spheres of the thesis' 1 mm on a lattice in a 2D grid of 3.6 mm cells, and the coupling of
// that grid with Ergun/Wen-Yu drag.

#include <gas/coupling.hpp>

#include <cohesive/fluidization/drag_ergun_wen_yu.hpp>

#include <random>
#include <utility>
#include <vector>

namespace safire::gas::testing {
using cohesive::Vec;

inline constexpr GasProperties air{1.15, 1.75e-5}; // Mikami 1998, Table 3.1
inline constexpr double dp = 1e-3, cell = 3.6e-3;  // 1 mm particles, cells of 3.6 d_p

// Spheres on a square lattice of pitch 1.2 d_p, three per cell and axis, filling `rows` cell
// rows of an nx-wide 2D bed; jitter (m) displaces each one at random.
struct Bed {
    std::vector<Vec<2>> x, v;
    std::vector<double> r;
};
inline Bed lattice_bed(int nx, int rows, double jitter, unsigned seed = 7) {
    Bed b;
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (int j = 0; j < 3 * rows; ++j)
        for (int i = 0; i < 3 * nx; ++i) {
            b.x.push_back(Vec<2>{(i + 0.5) * 1.2e-3 + u(gen), (j + 0.5) * 1.2e-3 + u(gen)});
            b.v.push_back(Vec<2>::Zero());
            b.r.push_back(0.5 * dp);
        }
    return b;
}

using Coupling = GasCoupling<2, cohesive::fluidization::ErgunWenYuDrag>;
inline Coupling make_coupling(int nx, int ny, double superficial) {
    StaggeredGrid<2> grid({nx, ny}, {nx * cell, ny * cell}, {0.0, 0.0}, dp);
    InflowPlan<2> plan;
    plan.distributor.initial = superficial;
    Inflow<2> inflow(grid, plan);
    return Coupling(SimpleSolver<2>(grid, air), std::move(inflow),
                    cohesive::fluidization::ErgunWenYuDrag(
                        cohesive::fluidization::Gas{air.density, air.viscosity}));
}
inline double total_volume(const Bed& b) {
    double v = 0.0;
    for (double r : b.r)
        v += cohesive::sphere_volume(r);
    return v;
}

} // namespace safire::gas::testing
