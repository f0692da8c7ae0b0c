// A safire state file holds the contacts' histories as raw bytes: a file of another format or
// history layout (an older safire's, before the table's bridges kept their look-up in the
// history) must be refused with the remedy, never read as histories.

#include "bed.hpp"
#include "engine_variant.hpp"
#include "scene.hpp"
#include "state_io.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

TEST_CASE("a wet state file of another contact-history layout is refused, naming the fix") {
    // A bed of a model without a look-up (a smaller history) saved under the table law's name.
    const safire::Scene scene = safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                                                   "examples/safire/scenes/short_wet.toml");
    const auto file = std::filesystem::temp_directory_path() / "safire_test_layout.state";
    const cohesive::LinearSpringDashpot spring{scene.stiffness, scene.restitution,
                                               scene.tangential_stiffness};
    const auto laws = safire::detail::wet_laws(spring, cohesive::Coulomb{scene.friction},
                                               cohesive::Toroidal{}, scene);
    safire::Engine<2, safire::WetLaw<cohesive::Toroidal>> other(laws.particle, laws.wall,
                                                                safire::make_config<2>(scene));
    safire::insert_particles(other, scene);
    using TableEngine = safire::Engine<2, safire::WetLaw<cohesive::TabulatedExact>>;
    static_assert(sizeof(TableEngine::History) != sizeof(decltype(other)::History));
    auto table = std::get<TableEngine>(safire::make_engine(scene));
    safire::save_state(other, safire::law_name_of(table), file);
    CHECK_THROWS_WITH(safire::load_state(table, safire::law_name_of(table), file),
                      Catch::Contains("another version") && Catch::Contains("safire settle"));
    std::filesystem::remove(file);
}

TEST_CASE("a state file of an older format is refused, naming the fix") {
    const safire::Scene scene = safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                                                   "examples/safire/scenes/short_wet.toml");
    auto engine = safire::make_engine(scene);
    const auto file = std::filesystem::temp_directory_path() / "safire_test_format.state";
    std::visit([&](auto& e) { safire::save_state(e, safire::law_name_of(e), file); }, engine);
    { // format 01: the same bytes but for the version digits
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(6);
        f.write("01", 2);
    }
    std::visit(
        [&](auto& e) {
            CHECK_THROWS_WITH(safire::load_state(e, safire::law_name_of(e), file),
                              Catch::Contains("format 01") && Catch::Contains("safire settle"));
        },
        engine);
    std::filesystem::remove(file);
}
