// A sintering bed (examples/safire/scenes/short_solid.toml: 150 steel shot particles of 200 um
// at 1273 K, Table 3.8): settled cold, then sintered while stirred. A neck exists only at a
// pair that has touched since sintering began, never shrinks while it lasts, and at a pair that
// touched at every step it matches Kuczynski's closed form for the contact time
// (Eq. 2.15 integrated at constant T: x^7 = C(T) a^3 t, neck_growth.hpp) within the collision
// clock's correction of the first soft collision duration.

#include "bed.hpp"
#include "engine_variant.hpp"
#include "scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <unordered_map>

namespace {

using SolidEngine = safire::Engine<2, safire::SolidLaw>;

struct PairRecord {
    bool touched = false;    // touched at some step since sintering began
    long touching_steps = 0; // steps it was touching
    double neck = 0.0;       // neck radius after the last step (m)
};

} // namespace

TEST_CASE("necks grow only at contacts that touched, monotonically, as Kuczynski's law") {
    safire::Scene s = safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                                         "examples/safire/scenes/short_solid.toml");
    s.sort_every = 100; // the particles are renumbered 40 times: pairs are followed by their ids
    auto e = std::get<SolidEngine>(safire::make_engine(s));
    safire::insert_particles(e, s);
    while (e.time() < s.settle_duration)
        e.step();
    REQUIRE(e.bridge_count() == 0); // settled cold
    e.set_temperature(s.sintering.temperature, e.time());

    // Pairs touching at every step until the stir: x^7 between C a^3 (t - t_soft) and C a^3 t.
    const cohesive::SurfaceDiffusion growth{cohesive::iron()};
    const double m = s.particle_mass();
    const double t_soft = M_PI * std::sqrt(0.5 * m / s.stiffness); // pi sqrt(m*/k)
    const double a = s.sintering.asperity_radius;
    long enduring = 0, enduring_ok = 0;

    std::unordered_map<std::uint64_t, PairRecord> pairs;
    std::mt19937_64 rng(3);
    const long steps = 4000;
    long shrunk = 0, untouched_necks = 0, max_necks = 0;
    for (long step = 0; step < steps; ++step) {
        if (step == steps / 2) { // the closed form, then stir: contacts part, new ones form
            const double t = static_cast<double>(step) * e.time_step();
            const double x_hi = cohesive::neck_radius(growth, a, s.sintering.temperature, t);
            const double x_lo =
                cohesive::neck_radius(growth, a, s.sintering.temperature, t - t_soft);
            for (const auto& [key, r] : pairs)
                if (r.touching_steps == step && r.neck > 0.0) {
                    ++enduring;
                    enduring_ok += r.neck <= x_hi * (1.0 + 1e-9) && r.neck >= x_lo * (1.0 - 1e-9);
                }
            for (std::size_t p = 0; p < e.size(); ++p) // the upper part of the bed
                if (e.positions()[p].y() > 0.5 * s.height * 0.4)
                    e.set_velocity(p, {0.05 * safire::symmetric_unit(rng),
                                       0.05 * safire::symmetric_unit(rng)});
        }
        e.step();
        long necks = 0;
        for (std::size_t k = 0; k < e.pair_slots(); ++k) {
            const std::uint32_t a = e.ids()[e.pair_i(k)], b = e.ids()[e.pair_j(k)];
            const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
            PairRecord& r = pairs[key];
            // The gap the step's forces and necks saw: positions do not move after them.
            const auto& x = e.positions();
            const double gap = (x[e.pair_j(k)] - x[e.pair_i(k)]).norm() - e.radii()[e.pair_i(k)] -
                               e.radii()[e.pair_j(k)];
            if (gap < 0.0) {
                r.touched = true;
                ++r.touching_steps;
            }
            const double neck = std::get<2>(e.pair_history(k).parts).neck_radius;
            if (neck > 0.0) {
                ++necks;
                untouched_necks += !r.touched;
                shrunk += r.neck > 0.0 && neck < r.neck;
            }
            r.neck = neck;
        }
        max_necks = std::max(max_necks, necks);
    }
    CHECK(max_necks > 100); // a packed bed of 150 sinters at most of its contacts
    CHECK(untouched_necks == 0);
    CHECK(shrunk == 0);
    for (std::size_t k = 0; k < e.wall_slots(); ++k)
        CHECK(std::get<2>(e.wall_history(k).parts).neck_radius == 0.0); // walls do not sinter

    CHECK(enduring > 20);
    CHECK(enduring_ok == enduring);
}
