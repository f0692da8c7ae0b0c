// A safire state file records the layout of each part's contact history before the histories
// (cohesive/core/history_fields.hpp): a file of another format, or whose histories differ in a
// part's version or a field's name or type, must be refused naming the part and the remedy,
// never read as histories.

#include "dem/bed.hpp"
#include "dem/engine_variant.hpp"
#include "io/scene.hpp"
#include "io/state_io.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace {
safire::Scene short_wet() {
    return safire::load_scene(std::filesystem::path(COHESIVE_SOURCE_DIR) /
                              "examples/safire/scenes/short_wet.toml");
}

// The image of engine's state with `from` replaced by `to` (once) in it, sealed again (its size
// and checksum made to match), as a build of other histories would have written it.
template <class E>
std::vector<char> edited_image(const E& engine, const std::string& from, const std::string& to) {
    std::vector<char> bytes = safire::state_image(engine, safire::law_name_of(engine));
    const auto at = std::search(bytes.begin(), bytes.end(), from.begin(), from.end());
    REQUIRE(at != bytes.end());
    REQUIRE(from.size() == to.size());
    std::copy(to.begin(), to.end(), at);
    const std::size_t body = bytes.size() - safire::detail::trailer_size;
    const std::uint64_t sum = safire::detail::fnv1a(std::span<const char>(bytes).first(body));
    std::memcpy(bytes.data() + body + sizeof(std::uint64_t), &sum, sizeof sum);
    return bytes;
}

// engine reading `bytes` refuses them with an error containing `what` and the remedy.
template <class E>
void check_refused(E& engine, const std::vector<char>& bytes, const std::string& what) {
    const auto file = std::filesystem::temp_directory_path() / "safire_test_layout.state";
    safire::detail::write_state_file(file, bytes);
    CHECK_THROWS_WITH(safire::load_state(engine, safire::law_name_of(engine), file),
                      Catch::Contains(what) && Catch::Contains("another version") &&
                          Catch::Contains("safire settle"));
    std::filesystem::remove(file);
}
} // namespace

TEST_CASE("a state file whose contact histories differ in a part is refused, naming the part") {
    // The wet law's parts: the linear spring, Coulomb's spring (one double in 2D), the bridge.
    using TableEngine = safire::Engine<2, safire::WetLaw<cohesive::TabulatedExact>>;
    const safire::Scene scene = short_wet();
    auto engine = std::get<TableEngine>(safire::make_engine(scene));
    safire::insert_particles(engine, scene);
    // Another version of a part: refused, naming it.
    check_refused(engine, edited_image(engine, "coulomb/1(", "coulomb/7("),
                  "part 2 of the state file's contact histories is 'coulomb/7(spring:f64)', "
                  "this build's is 'coulomb/1(spring:f64)'");
    // A field of another name, or type, in the same bytes.
    check_refused(engine, edited_image(engine, "rupture_gap:f64", "rupture_gap:i64"),
                  "part 3 of the state file's contact histories is 'liquid-bridge/1(");
    check_refused(engine, edited_image(engine, "from_i:", "from_x:"), "from_x:i64");
    // The unedited image loads (the test edits nothing else).
    const auto file = std::filesystem::temp_directory_path() / "safire_test_layout.state";
    safire::detail::write_state_file(file, edited_image(engine, "coulomb/1(", "coulomb/1("));
    auto copy = engine;
    CHECK_NOTHROW(safire::load_state(copy, safire::law_name_of(copy), file));
    std::filesystem::remove(file);
}

TEST_CASE("a state file of another law's histories is refused at its first differing part") {
    // A dry linear bed (parts: the linear spring, none; Coulomb's spring) read as a Hertz one
    // (Hertz-Mindlin keeps k_t): both 2D histories are one or two doubles of the same names.
    safire::Scene scene = short_wet();
    scene.bridge = safire::BridgeKind::none;
    auto linear = std::get<safire::Engine<2, safire::DryLinearLaw>>(safire::make_engine(scene));
    safire::insert_particles(linear, scene);
    scene.law = safire::LawKind::hertz;
    scene.youngs_modulus = 7.0e10;
    scene.poisson_ratio = 0.25;
    auto hertz = std::get<safire::Engine<2, safire::DryHertzLaw>>(safire::make_engine(scene));
    check_refused(hertz, safire::state_image(linear, safire::law_name_of(hertz)),
                  "part 1 of the state file's contact histories is 'linear-spring-dashpot/1()', "
                  "this build's is 'hertz-mindlin/1(tangential_stiffness:f64)'");
}

TEST_CASE("a state file of an older format is refused, naming the fix") {
    const safire::Scene scene = short_wet();
    auto engine = safire::make_engine(scene);
    const auto file = std::filesystem::temp_directory_path() / "safire_test_format.state";
    std::visit([&](auto& e) { safire::save_state(e, safire::law_name_of(e), file); }, engine);
    { // format 02: the same bytes but for the version digits
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(6);
        f.write("02", 2);
    }
    std::visit(
        [&](auto& e) {
            CHECK_THROWS_WITH(safire::load_state(e, safire::law_name_of(e), file),
                              Catch::Contains("format 02") && Catch::Contains("safire settle"));
        },
        engine);
    std::filesystem::remove(file);
}
