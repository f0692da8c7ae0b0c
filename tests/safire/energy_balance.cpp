// The engine's energy balance (Engine::track_energy, energy_balance.hpp): tracking changes no
// bit of a run, and over a stirred bed, with gravity and an external force, the bed's energy
// change equals the external work less what the contacts dissipated, up to the integrator's
// error in the contact work, which falls with the step. Dry, wet (bridges forming and
// rupturing by the thousand) and sintering (necks that grow and break).

#include "dem/bed.hpp"
#include "dem/engine_variant.hpp"
#include "io/scene.hpp"
#include "same_bits.hpp"
#include "thesis_beads.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

namespace {

safire::Scene shipped(const std::string& name) {
    return safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                              "examples/safire/scenes" / name);
}

// The scene's bed settled (and wetted, or set sintering, as the scene says).
template <class E>
E settled(const safire::Scene& s) {
    auto e = std::get<E>(safire::make_engine(s));
    safire::insert_particles(e, s);
    while (e.time() < s.settle_duration)
        e.step();
    if constexpr (E::liquid)
        e.wet(s.liquid.half_bridges);
    if constexpr (E::solid)
        e.set_temperature(s.sintering.temperature, e.time());
    return e;
}

// `steps` steps of dt from the bed, stirred at the start (random velocities of up to `speed`
// per axis), with a constant upward external force of a fifth of each particle's
// weight.
template <class E>
E stirred(E e, double dt, long steps, double speed, bool track) {
    constexpr int Dim = E::dimension;
    e.set_time_step(dt);
    std::mt19937_64 rng(11);
    for (std::size_t p = 0; p < e.size(); ++p) {
        cohesive::Vec<Dim> v;
        for (int d = 0; d < Dim; ++d)
            v[d] = speed * safire::symmetric_unit(rng);
        e.set_velocity(p, v);
    }
    for (std::size_t p = 0; p < e.size(); ++p)
        e.external_forces()[p] = -0.2 * e.masses()[p] * e.config().gravity;
    if (track)
        e.track_energy();
    for (long k = 0; k < steps; ++k)
        e.step();
    return e;
}

// |residual| over the energy dissipated.
double relative_residual(const safire::EnergyBalance& b) {
    return std::abs(b.residual()) / b.dissipated;
}

template <class E>
void check_balance(const safire::Scene& s, double speed, long steps) {
    const E bed = settled<E>(s);
    const E plain = stirred(bed, s.step, steps, speed, false);
    const E tracked = stirred(bed, s.step, steps, speed, true);
    CHECK(safire_test::same_bits(plain, tracked));
    const safire::EnergyBalance coarse = tracked.energy_balance();
    const safire::EnergyBalance fine =
        stirred(bed, 0.25 * s.step, 4 * steps, speed, true).energy_balance();
    INFO("dissipated " << coarse.dissipated << " J, external work " << coarse.external_work
                       << " J, kinetic " << coarse.kinetic_at_start << " -> " << coarse.kinetic
                       << " J, potential " << coarse.potential_at_start << " -> "
                       << coarse.potential << " J, stored " << coarse.stored_at_start << " -> "
                       << coarse.stored << " J");
    INFO("residual " << coarse.residual() << " J at dt, " << fine.residual() << " J at dt/4");
    CHECK(coarse.steps == steps - 1);
    CHECK(coarse.dissipated > 0.0);
    CHECK(coarse.external_work != 0.0);
    // First order or better in the step: within 1 % of the energy dissipated at a quarter of
    // the scene's step (the thesis' steps resolve a contact in 4 to 20 steps), and closer than
    // at the scene's step.
    CHECK(relative_residual(fine) < 0.01);
    CHECK(relative_residual(fine) < relative_residual(coarse));
}

} // namespace

TEST_CASE("a stirred dry 2D bed's energy balance closes") {
    const safire::Scene s = safire::parse_scene(
        "[bed]\ndimension = 2\nwidth = 0.02\nheight = 0.04\n" + safire_test::thesis_particles(300) +
        "[time]\nstep = 2.58e-5\naccept_unstable_step = true\n[settle]\nduration = 0.15\n");
    check_balance<safire::Engine<2, safire::DryLinearLaw>>(s, 0.3, 2000);
}

TEST_CASE("a stirred dry 3D bed's energy balance closes") {
    const safire::Scene s = safire::parse_scene(safire_test::small_3d_bed());
    check_balance<safire::Engine<3, safire::DryLinearLaw>>(s, 0.3, 1000);
}

TEST_CASE("a stirred wet bed's energy balance closes") {
    check_balance<safire::Engine<2, safire::WetLaw<cohesive::TabulatedExact>>>(
        shipped("short_wet.toml"), 0.3, 2000);
}

TEST_CASE("a stirred sintering bed's energy balance closes") {
    check_balance<safire::Engine<2, safire::SolidLaw>>(shipped("short_solid.toml"), 0.05, 2000);
}
