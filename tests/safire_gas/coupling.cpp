// Voidage (Eq. 3.1) and the drag coupling with fixed or prescribed-motion particles: Ergun's
// pressure drop through a packed bed, the force bookkeeping, d(eps)/dt of a moving bed.

#include "lattice_bed.hpp"

#include <cohesive/fluidization/ergun.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace safire::gas;
using namespace safire::gas::testing;
namespace fl = cohesive::fluidization;

TEST_CASE("sphere split: the cap fraction against quadrature of the sphere's slices") {
    // Volume below the plane z = s r: integral of pi (r^2 - z^2) dz from -r to s r.
    for (double s : {-0.9, -0.5, 0.0, 0.3, 0.75}) {
        const int n = 20000;
        double v = 0.0;
        for (int k = 0; k < n; ++k) {
            const double z = -1.0 + (s + 1.0) * (k + 0.5) / n;
            v += std::numbers::pi * (1.0 - z * z) * (s + 1.0) / n;
        }
        CHECK(sphere_fraction_below(s) == Approx(v / (4.0 / 3.0 * std::numbers::pi)).epsilon(1e-7));
    }
    CHECK(sphere_fraction_below(-1.5) == 0.0);
    CHECK(sphere_fraction_below(2.0) == 1.0);
}

TEST_CASE("sphere split: shares add to one and straddle the right cells") {
    StaggeredGrid<3> grid({4, 4, 4}, {4 * cell, 4 * cell, 4 * cell}, {0.0, 0.0, 0.0});
    const auto s = cell_shares(grid, Vec<3>{cell - 0.1e-3, 2.5 * cell, 2 * cell + 0.2e-3}, 0.5e-3);
    CHECK(s.count == 4); // straddles the x = cell and z = 2 cell planes
    double sum = 0.0;
    for (int k = 0; k < s.count; ++k)
        sum += s.weight[k];
    CHECK(sum == Approx(1.0).epsilon(1e-14));
    // Wholly inside one cell, and a sphere poking out of the box counts in its boundary cell.
    CHECK(cell_shares(grid, Vec<3>{1.5 * cell, 1.5 * cell, 1.5 * cell}, 0.5e-3).count == 1);
    CHECK(cell_shares(grid, Vec<3>{0.2e-3, 1.5 * cell, 1.5 * cell}, 0.5e-3).count == 1);
}

TEST_CASE("voidage: the solid volume of the bed is conserved, cell by cell it is Eq. 3.1") {
    auto coupling = make_coupling(6, 12, 0.3);
    const Bed bed = lattice_bed(6, 5, 0.15e-3);
    coupling.update_cells(bed.x, bed.v, bed.r);
    double solid = 0.0;
    for (double s : coupling.solid_volume())
        solid += s;
    CHECK(solid == Approx(total_volume(bed)).epsilon(1e-12));
    // An unjittered lattice: nine spheres per cell, eps = 1 - 9 V_p / (dx dy d_p).
    const Bed exact = lattice_bed(6, 5, 0.0);
    coupling.update_cells(exact.x, exact.v, exact.r);
    const double eps = 1.0 - 9.0 * cohesive::sphere_volume(0.5 * dp) / (cell * cell * dp);
    CHECK(coupling.voidage()[0] == Approx(eps).epsilon(1e-12));
    CHECK(coupling.voidage()[6 * 11] == 1.0);
}

namespace {
// Steady gas through the fixed bed; returns {pressure drop, Ergun's for the bed's own voidage,
// sum of the fluid forces on the particles less their buoyancy}.
struct PackedResult {
    double pressure_drop, ergun, particle_force;
};
PackedResult packed_bed(double superficial, double jitter) {
    const int nx = 6, ny = 20, rows = 8;
    auto coupling = make_coupling(nx, ny, superficial);
    const Bed bed = lattice_bed(nx, rows, jitter);
    std::vector<Vec<2>> force(bed.x.size());
    for (int s = 0; s < 60; ++s)
        coupling.step(bed.x, bed.v, bed.r, 0.0, 2e-3, force);
    const double height = rows * cell;
    const double area = coupling.grid().cross_section();
    const double eps = 1.0 - total_volume(bed) / (area * height);
    double fz = 0.0;
    for (const auto& f : force)
        fz += f.y();
    fz -= total_volume(bed) * air.density * 9.81;
    return {coupling.solver().pressure_drop(),
            fl::ergun_pressure_gradient(superficial, eps, dp, fl::Gas{air.density, air.viscosity}) *
                height,
            fz / area};
}
} // namespace

TEST_CASE("packed bed below u_mf: Ergun's pressure drop for the bed's own voidage") {
    for (double u0 : {0.1, 0.3, 0.5}) {
        const auto lattice = packed_bed(u0, 0.0);
        CHECK(lattice.pressure_drop == Approx(lattice.ergun).epsilon(0.05));
        // Particles straddling cell borders: the split voidage still gives Ergun's drop.
        const auto jittered = packed_bed(u0, 0.15e-3);
        CHECK(jittered.pressure_drop == Approx(jittered.ergun).epsilon(0.05));
        // Force bookkeeping: what the gas loses the particles gain.
        CHECK(jittered.particle_force == Approx(jittered.pressure_drop).epsilon(0.02));
    }
}

TEST_CASE("d(eps)/dt: a bed rising through the grid displaces gas, and stays stable") {
    // 1D incompressible two-phase flow: eps u + (1 - eps) w is the same at every height, so
    // inside a bed rising at w the gas carries U - (1 - eps) w; below and above it, U.
    const int nx = 4, ny = 24, rows = 8;
    const double u0 = 0.2, w = 0.05, dt = 1e-3;
    auto coupling = make_coupling(nx, ny, u0);
    Bed bed = lattice_bed(nx, rows, 0.0); // the motion makes every sphere cross cell borders
    for (auto& x : bed.x)
        x.y() += 4 * cell;
    for (auto& v : bed.v)
        v = Vec<2>{0.0, w};
    std::vector<Vec<2>> force(bed.x.size());
    const double solid_fraction =
        total_volume(bed) / (coupling.grid().cross_section() * rows * cell);
    const int period = static_cast<int>(std::lround(1.2e-3 / (w * dt))); // one lattice layer
    double mid_flux = 0.0, below_flux = 0.0, max_pressure = 0.0;
    int samples = 0; // over two lattice layers' passage: the plane's mean solid fraction
    for (int s = 0; s < 3 * period; ++s) {
        for (auto& x : bed.x)
            x.y() += w * dt;
        const auto report = coupling.step(bed.x, bed.v, bed.r, 0.0, dt, force);
        REQUIRE(report.converged);
        if (s < period)
            continue; // the first gas step has no old voidage
        const auto& solver = coupling.solver();
        const auto& g = solver.grid();
        const int face_row = 4 + rows / 2; // inside the bed all along: it rises 2.4 mm
        for (int i = 0; i < nx; ++i) {
            const std::size_t f = g.face(1, {i, face_row});
            const double eps_f = 0.5 * (solver.voidage()[g.cell({i, face_row - 1})] +
                                        solver.voidage()[g.cell({i, face_row})]);
            mid_flux += eps_f * solver.velocity(1)[f] / nx;
            below_flux +=
                solver.voidage()[g.cell({i, 2})] * solver.velocity(1)[g.face(1, {i, 2})] / nx;
        }
        for (double p : solver.pressure())
            max_pressure = std::max(max_pressure, std::abs(p));
        ++samples;
    }
    mid_flux /= samples;
    below_flux /= samples;
    CHECK(below_flux == Approx(u0).epsilon(1e-3));
    // Without the d(eps)/dt term the flux inside would be U: the displacement is 9 % of it.
    CHECK(mid_flux == Approx(u0 - solid_fraction * w).epsilon(2e-3));
    // Stable: the pressure stays of the order of the bed's drag drop (~ 30 Pa here).
    CHECK(max_pressure < 100.0);
}
