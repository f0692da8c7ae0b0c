// Time averages per gas cell (gas/time_averages.hpp) of fixed particles in prescribed states
// (lattice_bed.hpp), with the cell fields the coupling computes: known means and granular
// temperatures, and samples taken only from `from` on, every `every`-th gas step.

#include "lattice_bed.hpp"

#include <gas/time_averages.hpp>

#include <catch2/catch.hpp>

#include <cstddef>

using namespace safire::gas;
using namespace safire::gas::testing;

namespace {
constexpr int nx = 4, ny = 10, rows = 5; // the lattice fills the lower five rows of cells

// The lattice bed (jittered, so that spheres straddle cell borders) moving at v.
Bed moving_bed(const Vec<2>& v) {
    Bed b = lattice_bed(nx, rows, 0.15e-3);
    for (auto& vp : b.v)
        vp = v;
    return b;
}

// Sets the coupling's cell fields from the bed and offers them to `avg` as the gas step of t.
void offer(TimeAverages<2>& avg, Coupling& c, const Bed& b, double t) {
    c.update_cells(b.x, b.v, b.r);
    avg.offer(t, 1e-9, c);
}
} // namespace

TEST_CASE("time averages: particles at one velocity average to it, with no granular temperature") {
    const Vec<2> v{0.3, -0.2};
    auto coupling = make_coupling(nx, ny, 0.0);
    TimeAverages<2> avg({true, 0.0, 1}, coupling.grid().cell_count());
    const Bed bed = moving_bed(v);
    for (int s = 0; s < 3; ++s)
        offer(avg, coupling, bed, s * 1e-3);
    REQUIRE(avg.samples() == 3);
    int filled = 0;
    for (std::size_t k = 0; k < coupling.grid().cell_count(); ++k) {
        CHECK(avg.voidage(k) == Approx(coupling.voidage()[k]).epsilon(1e-15));
        CHECK(avg.solid_volume(k) == Approx(3.0 * coupling.solid_volume()[k]).epsilon(1e-15));
        if (coupling.solid_volume()[k] == 0.0) {
            CHECK(avg.velocity(0, k) == 0.0);
            CHECK(avg.granular_temperature(k) == 0.0);
            continue;
        }
        ++filled;
        CHECK(avg.velocity(0, k) == Approx(v.x()).epsilon(1e-14));
        CHECK(avg.velocity(1, k) == Approx(v.y()).epsilon(1e-14));
        CHECK(avg.granular_temperature(k) < 1e-28 * v.squaredNorm());
    }
    CHECK(filled >= nx * rows); // and some of the sixth row, where jittered spheres poke in
}

TEST_CASE("time averages: a cell alternating between known states gives their weighted moments") {
    // The lower rows move at +u, +u, then -u (equal solid volume each time): the mean is u / 3
    // and T = (|C|^2 averaged) / 2 in 2D = (u^2 - u^2 / 9) / 2 = 4 u^2 / 9.
    const double u = 0.25;
    auto coupling = make_coupling(nx, ny, 0.0);
    TimeAverages<2> avg({true, 0.0, 1}, coupling.grid().cell_count());
    const Bed up = moving_bed({u, 0.0}), down = moving_bed({-u, 0.0});
    offer(avg, coupling, up, 0.0);
    offer(avg, coupling, up, 1e-3);
    offer(avg, coupling, down, 2e-3);
    const std::size_t low = coupling.grid().cell({1, 1});
    CHECK(avg.velocity(0, low) == Approx(u / 3.0).epsilon(1e-13));
    CHECK(avg.velocity(1, low) == Approx(0.0).margin(1e-16));
    CHECK(avg.granular_temperature(low) == Approx(4.0 * u * u / 9.0).epsilon(1e-13));

    // Filled, then empty, then filled again: the voidage averages the three, the velocity
    // only the filled samples.
    auto second = make_coupling(nx, ny, 0.0);
    TimeAverages<2> half({true, 0.0, 1}, second.grid().cell_count());
    offer(half, second, up, 0.0);
    const double filled = second.voidage()[low];
    REQUIRE(filled < 0.7);
    offer(half, second, Bed{}, 1e-3);
    offer(half, second, up, 2e-3);
    CHECK(half.voidage(low) == Approx((2.0 * filled + 1.0) / 3.0).epsilon(1e-15));
    CHECK(half.velocity(0, low) == Approx(u).epsilon(1e-14));
    CHECK(half.granular_temperature(low) < 1e-28 * u * u);
}

TEST_CASE("time averages: sampled from `from` on, every `every`-th gas step") {
    // Gas steps every 0.5 s; from = 1 s, every 2: the steps at 1 s and 2 s are sampled. The
    // others carry a bed at 5 m/s that must not show in the mean.
    const double u = 0.25;
    auto coupling = make_coupling(nx, ny, 0.0);
    TimeAverages<2> avg({true, 1.0, 2}, coupling.grid().cell_count());
    const Bed up = moving_bed({u, 0.0}), down = moving_bed({-u, 0.0});
    const Bed wrong = moving_bed({5.0, 0.0});
    offer(avg, coupling, wrong, 0.0);
    offer(avg, coupling, wrong, 0.5);
    CHECK(avg.samples() == 0);
    offer(avg, coupling, up, 1.0 - 1e-12); // within the slack of summed steps: at `from`
    offer(avg, coupling, wrong, 1.5);
    offer(avg, coupling, down, 2.0);
    offer(avg, coupling, wrong, 2.5);
    CHECK(avg.samples() == 2);
    const std::size_t low = coupling.grid().cell({2, 0});
    CHECK(avg.velocity(0, low) == Approx(0.0).margin(1e-15));
    CHECK(avg.granular_temperature(low) == Approx(0.5 * u * u).epsilon(1e-13));

    TimeAverages<2> off({}, coupling.grid().cell_count());
    offer(off, coupling, up, 2.0);
    CHECK(off.samples() == 0);
}

TEST_CASE("time averages: in 3D the granular temperature is a third of <|C|^2>") {
    // One sphere wholly inside each cell of a 2 x 2 x 3 grid, moving along x at +u, then at
    // -u, then along y at +u: the mean is (0, u / 3, 0).
    const double u = 0.4;
    StaggeredGrid<3> grid({2, 2, 3}, {2 * cell, 2 * cell, 3 * cell}, {0.0, 0.0, 0.0});
    GasCoupling<3, cohesive::fluidization::ErgunWenYuDrag> c(
        SimpleSolver<3>(grid, air), Inflow<3>(grid, InflowPlan<3>{}),
        cohesive::fluidization::ErgunWenYuDrag(
            cohesive::fluidization::Gas{air.density, air.viscosity}));
    std::vector<Vec<3>> x;
    for (std::size_t k = 0; k < grid.cell_count(); ++k) {
        const auto i = grid.cell_index(k);
        x.push_back(
            {grid.cell_center(0, i[0]), grid.cell_center(1, i[1]), grid.cell_center(2, i[2])});
    }
    const std::vector<double> r(x.size(), 0.5 * dp);
    TimeAverages<3> avg({true, 0.0, 1}, grid.cell_count());
    int step = 0;
    for (const Vec<3>& v : {Vec<3>{u, 0.0, 0.0}, Vec<3>{-u, 0.0, 0.0}, Vec<3>{0.0, u, 0.0}}) {
        const std::vector<Vec<3>> vs(x.size(), v);
        c.update_cells(x, vs, r);
        avg.offer(1e-3 * step++, 1e-9, c);
    }
    // C = v - (0, u/3, 0): |C|^2 = u^2 + u^2/9 twice and (2u/3)^2 once, a mean of 8 u^2 / 9,
    // and T is a third of it.
    for (std::size_t k = 0; k < grid.cell_count(); ++k) {
        CHECK(avg.velocity(0, k) == Approx(0.0).margin(1e-16));
        CHECK(avg.velocity(1, k) == Approx(u / 3.0).epsilon(1e-14));
        CHECK(avg.velocity(2, k) == 0.0);
        CHECK(avg.granular_temperature(k) == Approx(8.0 * u * u / 27.0).epsilon(1e-13));
    }
}
