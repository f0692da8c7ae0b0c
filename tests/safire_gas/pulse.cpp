// The periodic pulse inflow that injects single bubbles (Mikami 1998, 3.2.3 and Fig. 3.4: gas
// injected through a nozzle at intervals on top of a porous plate's background flow): the plate
// delivers the jet exactly on its schedule, the gas carries it through the box, and a bed fed
// by it breathes with the pulse's period.

#include "small_bed.hpp"

#include <gas/fluidized_bed.hpp>
#include <gas/inflow.hpp>
#include <gas/simple_solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

using namespace safire;
using namespace safire::gas;

namespace {
constexpr GasProperties air{1.15, 1.75e-5}; // Mikami 1998, Table 3.1
constexpr double cell = 3.6e-3;             // m

// Is t inside a pulse? The schedule written out from its definition: on for `duration` at the
// start of every `period`.
bool pulse_on(double t, double period, double duration) {
    return t - period * std::floor(t / period) < duration;
}

// |sum_k x_k exp(-2 pi i f t_k)| / n: the amplitude of the component of frequency f (Hz).
double amplitude(const std::vector<double>& t, const std::vector<double>& x, double f) {
    std::complex<double> sum = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k)
        sum += x[k] * std::polar(1.0, -2.0 * std::numbers::pi * f * t[k]);
    return std::abs(sum) / static_cast<double>(t.size());
}
} // namespace

TEST_CASE("pulse inflow: the plate delivers the jet on its schedule and the gas carries it") {
    // A 7-cell plate with a uniform background of 0.2 m/s and a jet of 6 m/s through the middle
    // cell's face for 20 ms of every 50 ms.
    const int nx = 7, ny = 20;
    const StaggeredGrid<2> grid({nx, ny}, {nx * cell, ny * cell}, {0.0, 0.0}, 1e-3);
    const double background = 0.2, jet = 6.0, period = 0.05, duration = 0.02;
    InflowPlan<2> plan;
    plan.distributor.initial = background;
    plan.pulse.push_back({{3.5 * cell}, cell});
    plan.pulse_velocity = jet;
    plan.pulse_period = period;
    plan.pulse_duration = duration;
    const Inflow<2> inflow(grid, plan);
    SimpleSolver<2> solver(grid, air);
    std::fill(solver.voidage().begin(), solver.voidage().end(), 0.7);
    const double dt = 1e-3; // steps end 1 ms apart, never on a switching instant
    int on_steps = 0;
    for (int s = 1; s <= 150; ++s) { // three periods
        const double t = (s - 0.5) * dt;
        inflow.fill(t, solver.inflow());
        const bool on = pulse_on(t, period, duration);
        on_steps += on ? 1 : 0;
        for (int k = 0; k < nx; ++k)
            REQUIRE(solver.inflow()[static_cast<std::size_t>(k)] ==
                    Approx(background + (on && k == 3 ? jet : 0.0)).margin(1e-12));
        // The bed-average u0: the jet's volume flow spread over the whole plate.
        REQUIRE(inflow.superficial_velocity(t) ==
                Approx(background + (on ? jet / nx : 0.0)).margin(1e-12));
        const auto r = solver.step(dt);
        REQUIRE(r.converged);
        // Constant voidage: what enters through the plate leaves through the top, step by step,
        // the jet switching on and off included.
        REQUIRE(solver.outflow() == Approx(solver.inflow_rate()).epsilon(1e-4));
        REQUIRE(solver.inflow_rate() ==
                Approx((background * nx + (on ? jet : 0.0)) * cell * 1e-3).epsilon(1e-12));
    }
    CHECK(on_steps == 3 * 20); // 20 of every 50 steps
}

TEST_CASE("pulse inflow: a bed fed by a periodic jet breathes with the jet's period") {
    // 500 particles (a bed of ~19 mm) on a background of 0.3 m/s, below Wen-Yu's u_mf of
    // 0.56 m/s, so the bed alone rests; a jet of 10 m/s through the middle cell for 20 ms every
    // 100 ms adds 10/7 = 1.43 m/s to u0 while it blows: a bubble per pulse.
    const double period = 0.1, duration = 0.02;
    const Scene scene = parse_scene(testing::small_bed(
        500, "superficial_velocity = 0.3\n[gas.pulse]\nvelocity = 10.0\nperiod = 0.1\n"
             "duration = 0.02\n"));
    const GasScene g = read_gas_scene(scene);
    testing::with_settled_bed(scene, [&](auto& engine, double t0) {
        with_drag(g, [&](auto drag) {
            // The inflow's clock is the engine's: the pulses start at multiples of the period.
            FluidizedBed bed(engine, scene, g, VelocitySchedule{g.superficial_velocity}, drag);
            bed.advance_to(t0 + 0.1 + 4 * period);
            std::vector<double> t, drop;
            for (const auto& s : bed.samples()) {
                // u0 recorded beside each sample follows the schedule exactly.
                const bool on = pulse_on(s.time, period, duration);
                REQUIRE(s.superficial_velocity ==
                        Approx(0.3 + (on ? 10.0 / 7.0 : 0.0)).margin(1e-12));
                if (s.time > t0 + 0.1) { // past the first pulse's start-up
                    t.push_back(s.time);
                    drop.push_back(s.pressure_drop);
                }
            }
            double mean = 0.0;
            for (double p : drop)
                mean += p;
            mean /= static_cast<double>(drop.size());
            for (double& p : drop)
                p -= mean;
            // Over four periods the pulse's frequency is bin 4 of the spectrum; a response
            // locked to the pulse has its power at bins 4, 8, 12, ..., noise spreads over all.
            const double at_pulse = amplitude(t, drop, 1.0 / period);
            double off_pulse = 0.0;
            for (int k = 1; k <= 40; ++k)
                if (k % 4 != 0)
                    off_pulse = std::max(off_pulse, amplitude(t, drop, k / (4.0 * period)));
            INFO("mean drop " << mean << " Pa, amplitude at the pulse frequency " << at_pulse
                              << " Pa, largest off it " << off_pulse << " Pa");
            CHECK(at_pulse > 3.0 * off_pulse);
            CHECK(at_pulse > 0.05 * mean); // a swing of more than 5 % of the drop
            CHECK(bed.unconverged_steps() == 0);
        });
    });
}
