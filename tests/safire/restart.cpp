// Checkpoint and restart: a run restarted from a state file continues bit for bit as the
// uninterrupted run (dry, wet and sintering: the liquid films and the necks are part of the
// state); and the result does not depend on the number of threads.

#include "by_id.hpp"
#include "dem/bed.hpp"
#include "dem/engine_variant.hpp"
#include "io/scene.hpp"
#include "io/state_io.hpp"
#include "same_bits.hpp"
#include "thesis_beads.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <omp.h>

namespace {
using safire_test::same_bits;

// Renumbered on both sides of a checkpoint.
const std::string small_bed = safire_test::small_3d_bed() + "[run]\nsort_every = 50\n";

// The scene's engine loaded from a state file and stepped `steps` times.
template <class E>
E restarted_run(const safire::Scene& scene, const std::filesystem::path& file, int steps) {
    auto e = std::get<E>(safire::make_engine(scene));
    safire::load_state(e, safire::law_name_of(e), file);
    for (int s = 0; s < steps; ++s)
        e.step();
    return e;
}

} // namespace

TEST_CASE("a restarted run reproduces the uninterrupted one bit for bit, also with a larger skin") {
    // A run's result does not depend on the Verlet skin. The state's lists cover its own skin:
    // restarted with a skin five times larger, the engine must rebuild them at once, or it
    // misses the contacts that form before its first rebuild.
    const double skin_factor = GENERATE(1.0, 5.0);
    const safire::Scene scene = safire::parse_scene(small_bed);
    const auto file = std::filesystem::temp_directory_path() / "safire_test_restart.state";
    safire::with_engine(scene, [&](auto& run) {
        safire::insert_particles(run, scene);
        for (int s = 0; s < 400; ++s)
            run.step();
        safire::save_state(run, safire::law_name_of(run), file);
        for (int s = 0; s < 400; ++s)
            run.step();
        REQUIRE(run.rebuilds() > 2);

        safire::Scene restart_scene = scene;
        restart_scene.skin_fraction *= skin_factor;
        const auto restarted = restarted_run<std::decay_t<decltype(run)>>(restart_scene, file, 400);
        CHECK(restarted.steps() == run.steps());
        CHECK(restarted.time() == run.time());
        CHECK(same_bits(run, restarted));
        if (skin_factor > 1.0)
            CHECK(restarted.rebuilds() < run.rebuilds()); // the wider skin rebuilt less often
    });
    std::filesystem::remove(file);
}

TEST_CASE("a state saved before the first step restarts as the uninterrupted run") {
    // Such a state has no neighbor lists yet: the restarted engine builds them as a new one does.
    const safire::Scene scene = safire::parse_scene(small_bed);
    const auto file =
        std::filesystem::temp_directory_path() / "safire_test_restart_unstepped.state";
    safire::with_engine(scene, [&](auto& run) {
        safire::insert_particles(run, scene);
        safire::save_state(run, safire::law_name_of(run), file);
        for (int s = 0; s < 400; ++s)
            run.step();
        const auto restarted = restarted_run<std::decay_t<decltype(run)>>(scene, file, 400);
        CHECK(restarted.steps() == run.steps());
        CHECK(same_bits(run, restarted));
    });
    std::filesystem::remove(file);
}

TEST_CASE("one and two threads give bit-identical runs") {
    // Enough particles and contacts for the loops to run in parallel.
    const safire::Scene scene =
        safire::parse_scene("[bed]\ndimension = 3\nwidth = 0.02\ndepth = 0.02\nheight = 0.03\n" +
                            safire_test::thesis_particles(4500) +
                            "[settle]\nspacing = 1.05\nspeed = 0.5\n[run]\nsort_every = 50\n");
    const int threads = omp_get_max_threads();
    auto run_with = [&](int t) {
        omp_set_num_threads(t);
        auto e = std::get<safire::Engine<3, safire::DryLinearLaw>>(safire::make_engine(scene));
        safire::insert_particles(e, scene);
        for (int s = 0; s < 200; ++s)
            e.step();
        return e;
    };
    const auto one = run_with(1);
    const auto two = run_with(2);
    omp_set_num_threads(threads);
    CHECK(same_bits(one, two));
}

TEST_CASE("a state file of another law or dimension is refused") {
    const safire::Scene scene = safire::parse_scene(small_bed);
    const auto file = std::filesystem::temp_directory_path() / "safire_test_refused.state";
    auto e = std::get<safire::Engine<3, safire::DryLinearLaw>>(safire::make_engine(scene));
    safire::insert_particles(e, scene);
    safire::save_state(e, safire::law_name_of(e), file);
    const safire::DryHertzLaw hertz{cohesive::HertzMindlin{1e9, 4e8, 0.9}, cohesive::Coulomb{0.3}};
    safire::Engine<3, safire::DryHertzLaw> other(hertz, hertz, safire::make_config<3>(scene));
    CHECK_THROWS_WITH(safire::load_state(other, safire::law_name_of(other), file),
                      Catch::Contains("dry-linear"));
    std::filesystem::remove(file);
}

TEST_CASE("a restarted wet bed reproduces the uninterrupted run bit for bit, films included") {
    // examples/safire/scenes/short_wet.toml: settled dry, wetted, stirred so that bridges form
    // and rupture on both sides of the checkpoint.
    const safire::Scene scene = safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                                                   "examples/safire/scenes/short_wet.toml");
    using WetEngine = safire::Engine<2, safire::WetLaw<cohesive::TabulatedExact>>;
    const auto file = std::filesystem::temp_directory_path() / "safire_test_restart_wet.state";
    auto run = std::get<WetEngine>(safire::make_engine(scene));
    safire::insert_particles(run, scene);
    while (run.time() < scene.settle_duration)
        run.step();
    run.wet(scene.liquid.half_bridges);
    for (std::size_t p = 0; p < run.size(); ++p) // stir: bridges stretch, rupture and re-form
        run.set_velocity(p, {p % 2 ? 0.1 : -0.1, p % 3 ? 0.05 : -0.05});
    for (int s = 0; s < 300; ++s)
        run.step();
    REQUIRE(run.bridge_count() > 100);
    safire::save_state(run, safire::law_name_of(run), file);
    // On, until the lists have been rebuilt after the checkpoint too (when is chaos: any change
    // of rounding in the laws moves it).
    const std::int64_t rebuilds = run.rebuilds();
    int after = 0;
    while (after < 300 || (run.rebuilds() == rebuilds && after < 5000)) {
        run.step();
        ++after;
    }
    REQUIRE(run.rebuilds() > rebuilds);

    const auto restarted = restarted_run<WetEngine>(scene, file, after);
    CHECK(restarted.steps() == run.steps());
    CHECK(same_bits(run, restarted));
    CHECK(restarted.bridge_count() == run.bridge_count());
    CHECK(restarted.liquid_units() == run.liquid_units());
    CHECK(restarted.films().assigned_units() == run.films().assigned_units());
    CHECK(std::memcmp(restarted.films().data(), run.films().data(),
                      run.size() * sizeof(cohesive::LiquidFilms::Units)) == 0);
    std::filesystem::remove(file);
}

TEST_CASE(
    "a restarted sintering bed reproduces the uninterrupted run bit for bit, necks included") {
    // examples/safire/scenes/short_solid.toml: settled cold, heated; the necks keep growing
    // across the checkpoint.
    const safire::Scene scene = safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                                                   "examples/safire/scenes/short_solid.toml");
    using SolidEngine = safire::Engine<2, safire::SolidLaw>;
    const auto file = std::filesystem::temp_directory_path() / "safire_test_restart_solid.state";
    auto run = std::get<SolidEngine>(safire::make_engine(scene));
    safire::insert_particles(run, scene);
    while (run.time() < scene.settle_duration)
        run.step();
    run.set_temperature(scene.sintering.temperature, run.time());
    for (int s = 0; s < 500; ++s)
        run.step();
    REQUIRE(run.bridge_count() > 50);
    const std::vector<double> necks_at_checkpoint =
        safire_test::by_id(run, run.largest_neck_radius());
    safire::save_state(run, safire::law_name_of(run), file);
    for (int s = 0; s < 500; ++s)
        run.step();

    const auto restarted = restarted_run<SolidEngine>(scene, file, 500);
    CHECK(restarted.steps() == run.steps());
    CHECK(same_bits(run, restarted));
    CHECK(restarted.bridge_count() == run.bridge_count());
    CHECK(restarted.largest_neck_radius() == run.largest_neck_radius());
    // Necks grew after the checkpoint, so the comparison covers growing necks.
    const std::vector<double> necks = safire_test::by_id(run, run.largest_neck_radius());
    long grown = 0;
    for (std::size_t p = 0; p < necks.size(); ++p)
        grown += necks[p] > necks_at_checkpoint[p];
    CHECK(grown > 20);
    std::filesystem::remove(file);
}
