// The gas solver alone (prescribed voidage and drag): mass conservation, the analytic pressure
// gradient of a uniform drag, and d(eps)/dt.

#include <gas/inflow.hpp>
#include <gas/simple_solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace safire::gas;

namespace {
constexpr GasProperties air{1.15, 1.75e-5}; // Mikami 1998, Table 3.1

StaggeredGrid<2> bed_grid(int nx, int ny) {
    return StaggeredGrid<2>({nx, ny}, {nx * 3.6e-3, ny * 3.6e-3}, {0.0, 0.0}, 1e-3);
}
} // namespace

TEST_CASE("uniform flow through an empty box: outflow equals inflow, no pressure gradient") {
    SimpleSolver<2> solver(bed_grid(8, 20), air);
    std::fill(solver.inflow().begin(), solver.inflow().end(), 0.5);
    for (int s = 0; s < 20; ++s) {
        const auto r = solver.step(1e-3);
        REQUIRE(r.converged);
    }
    CHECK(solver.outflow() == Approx(solver.inflow_rate()).epsilon(1e-6));
    for (std::size_t f = 0; f < solver.velocity(1).size(); ++f)
        CHECK(solver.velocity(1)[f] == Approx(0.5).epsilon(1e-6));
    for (double p : solver.pressure())
        CHECK(std::abs(p) < 1e-6);
}

TEST_CASE("nozzles: every step conserves the gas volume in a box of fixed voidage") {
    const auto grid = bed_grid(12, 30);
    InflowPlan<2> plan;
    plan.nozzle_superficial.initial = 0.6;
    for (int k = 0; k < 3; ++k)
        plan.nozzles.push_back({{(2 + 4 * k + 0.5) * 3.6e-3}, 3.6e-3});
    const Inflow<2> inflow(grid, plan);
    SimpleSolver<2> solver(grid, air);
    std::fill(solver.voidage().begin(), solver.voidage().end(), 0.6);
    inflow.fill(0.0, solver.inflow());
    // Three jets of 0.6 * 12 / 3 = 2.4 m/s superficial carry the bed's 0.6 m/s.
    CHECK(inflow.superficial_velocity(0.0) == Approx(0.6));
    CHECK(solver.inflow()[2] == Approx(2.4));
    CHECK(solver.inflow()[3] == 0.0);
    for (int s = 0; s < 30; ++s) {
        const auto r = solver.step(5e-4);
        REQUIRE(r.converged);
        REQUIRE(r.mass_residual < 1e-4);
        CHECK(solver.outflow() == Approx(solver.inflow_rate()).epsilon(1e-4));
    }
}

TEST_CASE("a uniform drag gives the analytic pressure drop beta U / eps^2 * H") {
    // Momentum at steady state: 0 = -eps dp/dz - beta u with u = U / eps (interstitial).
    const int nx = 6, ny = 24, bed_rows = 10;
    SimpleSolver<2> solver(bed_grid(nx, ny), air);
    const double eps = 0.45, beta = 4.0e4, superficial = 0.3;
    std::fill(solver.voidage().begin(), solver.voidage().end(), eps);
    for (std::size_t c = 0; c < solver.grid().cell_count(); ++c)
        solver.drag_coefficient()[c] = solver.grid().cell_index(c)[1] < bed_rows ? beta : 0.0;
    std::fill(solver.inflow().begin(), solver.inflow().end(), superficial);
    for (int s = 0; s < 40; ++s)
        solver.step(2e-3);
    const double expected = beta * superficial / (eps * eps) * bed_rows * 3.6e-3;
    CHECK(solver.pressure_drop() == Approx(expected).epsilon(1e-3));
    CHECK(solver.outflow() == Approx(solver.inflow_rate()).epsilon(1e-5));
}

TEST_CASE("bad solver settings are rejected with the key named") {
    SimpleSettings s;
    s.pressure_relaxation = 1.5;
    CHECK_THROWS_WITH(SimpleSolver<2>(bed_grid(4, 4), air, s),
                      Catch::Contains("gas.pressure_relaxation"));
    CHECK_THROWS_WITH(SimpleSolver<2>(bed_grid(4, 1), air), Catch::Contains("vertical"));
    SimpleSettings no_sweeps;
    no_sweeps.momentum_sweeps = 0;
    CHECK_THROWS_WITH(SimpleSolver<2>(bed_grid(4, 4), air, no_sweeps),
                      Catch::Contains("gas.momentum_sweeps"));
    CHECK_THROWS_WITH((SimpleSolver<2>(bed_grid(4, 4), GasProperties{-1.0, 1e-5})),
                      Catch::Contains("gas.density"));
}
