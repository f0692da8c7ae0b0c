// A wet bed (examples/safire/scenes/short_wet.toml: 300 of the thesis' particles, V^ = 1e-2,
// six half bridges; Mikami 1998, 3.4.1): settled dry, wetted, stirred so that bridges form and
// rupture by the thousand. Its liquid is conserved exactly (films + bridges, integer units, the
// total the films were given computed here from n_k drops of V^ r^3 / 2), every live bridge
// holds at a gap below its rupture gap, and the run is bit-identical on 1 and 2 threads.

#include "by_id.hpp"
#include "dem/bed.hpp"
#include "dem/engine_variant.hpp"
#include "io/scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <vector>

#include <omp.h>

namespace {

using Law = safire::WetLaw<cohesive::TabulatedExact>;
using WetEngine = safire::Engine<2, Law>;
using Units = cohesive::LiquidFilms::Units;

safire::Scene short_wet() {
    return safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                              "examples/safire/scenes/short_wet.toml");
}

// The scene's engine with every loop parallel (a bed this small would otherwise run serially),
// renumbering its particles every 50 steps: the bridges and films move with them.
WetEngine parallel_engine(const safire::Scene& s) {
    const auto laws = std::get<safire::LawPair<Law>>(safire::make_laws(s));
    auto config = safire::make_config<2>(s);
    config.parallel_threshold = 0;
    config.sort_every = 50;
    return WetEngine(laws.particle, laws.wall, config);
}

struct StirredRun {
    std::vector<cohesive::Vec<2>> x, v;
    std::vector<Units> films;
    long events = 0;          // bridge formations + ruptures seen, at least
    long steps_conserved = 0; // steps after which films + bridges == what wetting gave
    long steps_gap_ok = 0;    // steps after which every live bridge's gap < its h_c
    long steps = 0;
};

// The settled bed, wetted: settled on one thread (a parallel region per loop costs a loaded
// machine more than this bed's work), and the liquid wetting gave it (units).
WetEngine wetted_bed(const safire::Scene& s, Units& given) {
    omp_set_num_threads(1);
    WetEngine e = parallel_engine(s);
    safire::insert_particles(e, s);
    while (e.time() < s.settle_duration)
        e.step();
    REQUIRE(e.bridge_count() == 0); // settled dry: the films are empty
    e.wet(s.liquid.half_bridges);
    // n_k whole-unit drops of V^ r^3 / 2 per particle (Mikami 1998, 3.4.1, assumption 1).
    const double quantum = e.films().quantum();
    given = 0;
    for (const double r : e.radii())
        given += s.liquid.half_bridges *
                 static_cast<Units>(std::floor(0.5 * s.liquid.volume_hat * r * r * r / quantum));
    REQUIRE(e.liquid_units() == given);
    return e;
}

// Live bridges per particle, by the particles' ids (renumbering moves their indices).
std::vector<int> bridges_by_id(const WetEngine& e) {
    return safire_test::by_id(e, e.bridges_per_particle());
}

StirredRun stirred_run(WetEngine e, Units given, int threads) {
    omp_set_num_threads(threads);
    StirredRun out;
    std::mt19937_64 rng(7);
    std::vector<int> before = bridges_by_id(e);
    const int steps = 1200;
    for (int step = 0; step < steps; ++step) {
        if (step % 200 == 0) // stir: new random velocities of up to 0.3 m/s per axis
            for (std::size_t p = 0; p < e.size(); ++p)
                e.set_velocity(
                    p, {0.3 * safire::symmetric_unit(rng), 0.3 * safire::symmetric_unit(rng)});
        e.step();
        const std::vector<int> now = bridges_by_id(e);
        for (std::size_t p = 0; p < now.size(); ++p)
            out.events += std::abs(now[p] - before[p]);
        before = now;
        Units films = 0;
        bool non_negative = true;
        for (std::size_t p = 0; p < e.size(); ++p) {
            films += e.films().units(p);
            non_negative = non_negative && e.films().units(p) >= 0;
        }
        out.steps_conserved += non_negative && films + e.bridge_units() == given &&
                               e.films().assigned_units() == given;
        bool gaps = true;
        for (std::size_t k = 0; k < e.pair_slots(); ++k) {
            const auto& bridge = std::get<2>(e.pair_history(k).parts);
            if (bridge.bridged())
                gaps = gaps && e.pair_contact(k).gap < bridge.rupture_gap;
        }
        out.steps_gap_ok += gaps;
        ++out.steps;
    }
    out.events /= 2; // a pair bridge changes two particles' counts (a wall bridge one)
    out.x.assign(e.positions().begin(), e.positions().end());
    out.v.assign(e.velocities().begin(), e.velocities().end());
    out.films.assign(e.films().data(), e.films().data() + e.size());
    return out;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

} // namespace

TEST_CASE("a stirred wet bed conserves its liquid exactly, bit-identically on 1 and 2 threads") {
    const safire::Scene s = short_wet();
    const int threads = omp_get_max_threads();
    Units given = 0;
    const WetEngine bed = wetted_bed(s, given);
    const StirredRun one = stirred_run(bed, given, 1);
    const StirredRun two = stirred_run(bed, given, 2);
    omp_set_num_threads(threads);
    INFO("bridge events " << one.events);
    CHECK(one.events > 1000);
    CHECK(one.steps_conserved == one.steps);
    CHECK(two.steps_conserved == two.steps);
    CHECK(one.steps_gap_ok == one.steps);
    CHECK(one.events == two.events);
    CHECK(same_bits(one.x, two.x));
    CHECK(same_bits(one.v, two.v));
    CHECK(same_bits(one.films, two.films));
}

TEST_CASE("wetting a bed whose contacts hold bridges is refused") {
    const safire::Scene s = short_wet();
    WetEngine e = parallel_engine(s);
    e.add_particle({0.010, 0.0005}, {0.0, 0.0}, 5e-4, 2650.0);
    e.add_particle({0.011, 0.0005}, {0.0, 0.0}, 5e-4, 2650.0); // touching: a bridge forms
    e.wet(s.liquid.half_bridges);
    e.step();
    REQUIRE(e.bridge_count() == 3); // the pair and both particles on the distributor
    CHECK_THROWS_WITH(e.wet(s.liquid.half_bridges), Catch::Contains("already hold liquid bridges"));
}

TEST_CASE("a film that a rupture refills feeds a touching pair later in the same step") {
    // The bridges' serial pass skips a candidate whose films were empty at the step's start
    // until some bridge ruptures (engine.hpp, forces_and_liquid_bridges); from then on it must
    // see the liquid given back, as updating every slot in order does. Four particles in a row,
    // one drop per film (half_bridges = 1), indices chosen so that the slots run AB (0, 2),
    // DC (1, 3), AC (2, 3): at the first step AB and DC take every drop, so AC stays dry. B
    // then flies off; the step its bridge ruptures gives A its drop back, and AC (after AB in
    // slot order) forms in that same step. A, C and D are heavy enough not to move.
    const safire::Scene s = short_wet();
    const auto laws = std::get<safire::LawPair<Law>>(safire::make_laws(s));
    safire::EngineConfig<2> config;
    config.lo = {0.0, 0.0};
    config.hi = {0.02, 0.01};
    config.step = s.step;
    WetEngine e(laws.particle, laws.wall, config);
    const double r = 5e-4, overlap = 1e-8, heavy = 1e9;
    e.add_particle({0.004 + overlap, 0.005}, {0.0, 0.0}, r, 2650.0);    // 0: B
    e.add_particle({0.007 - 2 * overlap, 0.005}, {0.0, 0.0}, r, heavy); // 1: D
    e.add_particle({0.005, 0.005}, {0.0, 0.0}, r, heavy);               // 2: A
    e.add_particle({0.006 - overlap, 0.005}, {0.0, 0.0}, r, heavy);     // 3: C
    e.wet(1);
    e.step();
    const auto slot_of = [&](std::uint32_t i, std::uint32_t j) {
        for (std::size_t k = 0; k < e.pair_slots(); ++k)
            if (e.pair_i(k) == i && e.pair_j(k) == j)
                return k;
        FAIL("no slot for (" << i << ", " << j << ")");
        return std::size_t{0};
    };
    const auto bridged = [&](std::uint32_t i, std::uint32_t j) {
        return std::get<2>(e.pair_history(slot_of(i, j)).parts).bridged();
    };
    REQUIRE(slot_of(0, 2) < slot_of(1, 3));
    REQUIRE(slot_of(1, 3) < slot_of(2, 3));
    REQUIRE(bridged(0, 2));
    REQUIRE(bridged(1, 3));
    REQUIRE_FALSE(bridged(2, 3));
    for (std::size_t p = 0; p < e.size(); ++p)
        REQUIRE(e.films().units(p) == 0);
    e.set_velocity(0, {-0.5, 0.0}); // B leaves A
    int steps = 0;
    while (bridged(0, 2) && steps < 1000) {
        e.step();
        ++steps;
        if (bridged(0, 2))
            CHECK_FALSE(bridged(2, 3));
    }
    INFO("B's bridge ruptured after " << steps << " steps");
    REQUIRE_FALSE(bridged(0, 2));
    CHECK(bridged(2, 3));
    CHECK(e.films().units(2) == 0); // A's returned drop went into the new bridge
}
