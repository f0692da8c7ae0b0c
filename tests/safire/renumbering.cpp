// Renumbering the particles along the cells (EngineConfig::sort_every) moves their indices, not
// them: a bed renumbered every few steps follows the bed that never is, particle by particle
// (matched by id), to rounding (the gather adds a particle's forces in another order), with the
// same contacts, bridges and liquid; and messages name a particle by its id.

#include "by_id.hpp"
#include "dem/bed.hpp"
#include "dem/engine_variant.hpp"
#include "io/scene.hpp"
#include "thesis_beads.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numeric>
#include <vector>

namespace {

// The settled-bed insertion of the scene, stirred by its insertion speed, for `steps` steps.
template <class E>
E run(safire::Scene scene, int sort_every, int steps) {
    scene.sort_every = sort_every;
    auto e = std::get<E>(safire::make_engine(scene));
    safire::insert_particles(e, scene);
    for (int s = 0; s < steps; ++s)
        e.step();
    return e;
}

// The largest distance (m) between the positions of the same particle in a and b.
template <class E>
double largest_displacement(const E& a, const E& b) {
    std::vector<std::size_t> index_in_b(b.size());
    for (std::size_t q = 0; q < b.size(); ++q)
        index_in_b[b.ids()[q]] = q;
    double largest = 0.0;
    for (std::size_t p = 0; p < a.size(); ++p)
        largest =
            std::max(largest, (a.positions()[p] - b.positions()[index_in_b[a.ids()[p]]]).norm());
    return largest;
}

template <class E>
bool renumbered(const E& e) {
    std::vector<std::uint32_t> identity(e.size());
    std::iota(identity.begin(), identity.end(), 0u);
    return !std::equal(identity.begin(), identity.end(), e.ids().begin());
}

template <class E>
bool ids_are_a_permutation(const E& e) {
    std::vector<std::uint32_t> ids(e.ids().begin(), e.ids().end());
    std::sort(ids.begin(), ids.end());
    for (std::uint32_t p = 0; p < ids.size(); ++p)
        if (ids[p] != p)
            return false;
    return true;
}

} // namespace

TEST_CASE("a bed renumbered every few steps moves as the bed that never is, to rounding") {
    // 3D, with friction: a pair whose order flips must take its tangential spring's mirror (a
    // renumbering that kept the spring as it was moved particles by ~1e-4 m here).
    const safire::Scene scene = safire::parse_scene(safire_test::small_3d_bed());
    using E = safire::Engine<3, safire::DryLinearLaw>;
    const E plain = run<E>(scene, 0, 600);
    const E sorted = run<E>(scene, 7, 600);
    REQUIRE(renumbered(sorted));
    CHECK(ids_are_a_permutation(sorted));
    CHECK_FALSE(renumbered(plain));
    CHECK(sorted.pair_slots() == plain.pair_slots());
    CHECK(largest_displacement(plain, sorted) < 1e-12);
}

TEST_CASE("a wet bed renumbered every few steps keeps its bridges and its liquid") {
    // examples/safire/scenes/short_wet.toml, wetted after settling: the films and the bridges'
    // shares of them (from_i, from_j) follow their particles. Compared 200 steps after the
    // wetting: bridges forming at a threshold gap make this bed chaotic enough to grow a
    // difference of rounding a million times in 100 steps (2e-16 m after 200 steps, 3e-12 m
    // after 300, 1e-6 m after 400, with equal bridge counts throughout).
    const safire::Scene scene = safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                                                   "examples/safire/scenes/short_wet.toml");
    using E = safire::Engine<2, safire::WetLaw<cohesive::TabulatedExact>>;
    const auto wet_run = [&](int sort_every) {
        E e = run<E>(scene, sort_every, 300);
        e.wet(scene.liquid.half_bridges);
        for (std::size_t p = 0; p < e.size(); ++p) // stir by id: both beds get the same push
            e.set_velocity(p, {e.ids()[p] % 2 ? 0.1 : -0.1, e.ids()[p] % 3 ? 0.05 : -0.05});
        for (int s = 0; s < 200; ++s)
            e.step();
        return e;
    };
    const E plain = wet_run(0);
    const E sorted = wet_run(9);
    REQUIRE(renumbered(sorted));
    REQUIRE(plain.bridge_count() > 150);
    CHECK(sorted.bridge_count() == plain.bridge_count());
    CHECK(sorted.liquid_units() == plain.liquid_units());
    CHECK(sorted.films().assigned_units() == plain.films().assigned_units());
    // Each particle's film, matched by id.
    const auto films_by_id = [](const E& e) {
        std::vector<cohesive::LiquidFilms::Units> by_index(e.size());
        for (std::size_t p = 0; p < e.size(); ++p)
            by_index[p] = e.films().units(p);
        return safire_test::by_id(e, by_index);
    };
    CHECK(films_by_id(sorted) == films_by_id(plain));
    CHECK(largest_displacement(plain, sorted) < 1e-12);
}

TEST_CASE("a renumbered particle is named by its id") {
    const safire::Scene scene = safire::parse_scene(safire_test::small_3d_bed());
    using E = safire::Engine<3, safire::DryLinearLaw>;
    E e = run<E>(scene, 7, 50);
    REQUIRE(renumbered(e));
    std::size_t q = 0; // a particle at an index other than its id
    while (e.ids()[q] == q)
        ++q;
    e.external_forces()[q] = cohesive::Vec<3>::Constant(std::numeric_limits<double>::quiet_NaN());
    CHECK_THROWS_WITH(
        e.step(), Catch::Contains("particle " + std::to_string(e.ids()[q]) + " has a non-finite"));
}

TEST_CASE("an engine without particles steps through its renumbering") {
    // No particles: no cell edge to sort along (the cell grid refuses an edge of 0).
    safire::Scene scene = safire::parse_scene(safire_test::small_3d_bed());
    scene.sort_every = 3;
    auto e = std::get<safire::Engine<3, safire::DryLinearLaw>>(safire::make_engine(scene));
    for (int s = 0; s < 10; ++s)
        e.step();
    CHECK(e.steps() == 10);
    CHECK(e.size() == 0);
}
