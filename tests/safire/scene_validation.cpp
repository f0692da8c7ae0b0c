// Scene files: every bad, missing or unknown key is an error naming the key, the value and
// what is allowed; the [gas] table is handed on unread; bad particle states name the particle.

#include "dem/engine_variant.hpp"
#include "io/scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <string>

namespace {

const std::string good = R"(
[bed]
dimension = 2
width = 0.02
height = 0.04
[particles]
count = 100
diameter = 1.0e-3
density = 2650.0
[contact]
law = "linear"
stiffness = 800.0
restitution = 0.9
friction = 0.3
)";

safire::Scene with(const std::string& text) {
    return safire::parse_scene(text, "bad.toml");
}

std::string replaced(std::string text, const std::string& what, const std::string& by) {
    const auto at = text.find(what);
    REQUIRE(at != std::string::npos);
    return text.replace(at, what.size(), by);
}

} // namespace

TEST_CASE("a valid scene loads with its defaults and the stable step") {
    const safire::Scene s = with(good);
    CHECK(s.dimension == 2);
    CHECK(s.count == 100);
    // 1/5 of pi sqrt(m* / k), m* = m / 2 (Mikami 1998, Eq. 3.19 with the reduced mass).
    const double m = 2650.0 * 4.0 / 3.0 * M_PI * std::pow(5e-4, 3);
    CHECK(s.stable_step == Approx(0.2 * M_PI * std::sqrt(0.5 * m / 800.0)));
    CHECK(s.step == s.stable_step);
    CHECK(s.warnings.empty());
    CHECK_FALSE(s.gas.has_value());
}

TEST_CASE("the shipped thesis scenes load") {
    const auto dir = std::filesystem::path(COHESIVE_SOURCE_DIR) / "examples/safire/scenes";
    for (const char* name :
         {"thesis_2d_dry.toml", "thesis_3d_bed_a.toml", "thesis_3d_bed_b.toml"}) {
        INFO(name);
        const safire::Scene s = safire::load_scene(dir / name);
        CHECK(s.step == 2.58e-5);      // Tables 3.1, 3.3, 3.6
        CHECK(s.stable_step < s.step); // the thesis' step, accepted with a warning
        CHECK(s.warnings.size() == 1);
        CHECK(s.stiffness == 800.0);
        CHECK(s.restitution == 0.9);
        CHECK(s.friction == 0.3);
    }
}

TEST_CASE("bad values name the key, the value and what is allowed") {
    CHECK_THROWS_WITH(with(replaced(good, "restitution = 0.9", "restitution = 1.5")),
                      Catch::Contains("contact.restitution = 1.5") && Catch::Contains("(0, 1]"));
    CHECK_THROWS_WITH(with(replaced(good, "count = 100", "count = 2.5")),
                      Catch::Contains("particles.count = 2.5") && Catch::Contains("integer"));
    CHECK_THROWS_WITH(with(replaced(good, "law = \"linear\"", "law = \"jkr\"")),
                      Catch::Contains("contact.law = \"jkr\"") && Catch::Contains("\"hertz\""));
    CHECK_THROWS_WITH(with(replaced(good, "diameter = 1.0e-3", "diameter = \"1 mm\"")),
                      Catch::Contains("particles.diameter = \"1 mm\""));
    CHECK_THROWS_WITH(with(replaced(good, "dimension = 2", "dimension = 4")),
                      Catch::Contains("bed.dimension = 4") && Catch::Contains("[2, 3]"));
}

TEST_CASE("missing and unknown keys are errors naming them") {
    CHECK_THROWS_WITH(with(replaced(good, "stiffness = 800.0\n", "")),
                      Catch::Contains("missing key contact.stiffness"));
    CHECK_THROWS_WITH(with(replaced(good, "density = 2650.0", "densty = 2650.0")),
                      Catch::Contains("unknown key 'particles.densty'") &&
                          Catch::Contains("density"));
    CHECK_THROWS_WITH(with(good + "[particle]\ncount = 3\n"),
                      Catch::Contains("unknown table or key 'particle'"));
    CHECK_THROWS_WITH(with(replaced(good, "height = 0.04", "height = 0.04\ndepth = 0.01")),
                      Catch::Contains("bed.depth") && Catch::Contains("one particle thick"));
    CHECK_THROWS_WITH(
        with(replaced(good, "stiffness = 800.0", "stiffness = 800.0\npoisson_ratio = 0.3")),
        Catch::Contains("contact.poisson_ratio") && Catch::Contains("hertz"));
    CHECK_THROWS_WITH(with("[bed\n"), Catch::Contains("bad.toml:1"));
}

TEST_CASE("a step above the stable one is an error unless the scene accepts it") {
    CHECK_THROWS_WITH(with(good + "[time]\nstep = 1e-4\n"),
                      Catch::Contains("time.step = 0.0001") &&
                          Catch::Contains("accept_unstable_step"));
    const safire::Scene s = with(good + "[time]\nstep = 1e-4\naccept_unstable_step = true\n");
    CHECK(s.step == 1e-4);
    REQUIRE(s.warnings.size() == 1);
    CHECK_THAT(s.warnings[0], Catch::Contains("above the stable step"));
}

TEST_CASE("too many particles for the box is an error naming the key") {
    CHECK_THROWS_WITH(with(replaced(good, "count = 100", "count = 100000")),
                      Catch::Contains("particles.count = 100000") && Catch::Contains("at most"));
}

TEST_CASE("the gas table is handed on unread") {
    const safire::Scene s = with(good + "[gas]\nanything = 1\n[gas.inlet]\nvelocity = 1.2\n");
    REQUIRE(s.gas.has_value());
    CHECK(s.gas->contains("anything"));
    CHECK((*s.gas)["inlet"]["velocity"].value<double>() == 1.2);
}

TEST_CASE("a particle outside the box and a NaN in a run name the particle") {
    const safire::Scene s = with(good);
    auto e = std::get<safire::Engine<2, safire::DryLinearLaw>>(safire::make_engine(s));
    e.add_particle({0.01, 0.01}, {0.0, 0.0}, 5e-4, 2650.0);
    CHECK_THROWS_WITH(e.add_particle({0.0199, 0.01}, {0.0, 0.0}, 5e-4, 2650.0),
                      Catch::Contains("particle 1 at (0.0199, 0.01)") &&
                          Catch::Contains("outside the box"));
    e.add_particle({0.005, 0.01}, {0.0, 0.0}, 5e-4, 2650.0);
    e.step();
    e.external_forces()[1] = {std::numeric_limits<double>::quiet_NaN(), 0.0};
    CHECK_THROWS_WITH(e.step(), Catch::Contains("particle 1 has a non-finite"));
}

TEST_CASE("a particle thrown out of the box during a run is an error naming it and the step") {
    const safire::Scene s = with(good);
    auto e = std::get<safire::Engine<2, safire::DryLinearLaw>>(safire::make_engine(s));
    e.add_particle({0.01, 0.01}, {0.0, 0.0}, 5e-4, 2650.0);
    e.add_particle({0.005, 0.01}, {0.0, 0.0}, 5e-4, 2650.0);
    e.step();
    // 1e4 m/s crosses the 2 cm box in about one step: past the wall before it pushes back.
    e.set_velocity(1, {-1e4, 0.0});
    CHECK_THROWS_WITH(e.step(), Catch::Contains("particle 1 at (") &&
                                    Catch::Contains("outside the box") &&
                                    Catch::Contains("at step 2"));
}

namespace {
const std::string wet = good + "[contact.liquid]\nvolume_hat = 1.0e-2\n";
const std::string hot = good + "[contact.sintering]\ntemperature = 1273.0\n";
} // namespace

TEST_CASE("a wet scene's defaults: the exact table, theta = 0, water, n_k = 6 in 2D, wet walls") {
    const safire::Scene s = with(wet);
    CHECK(s.bridge == safire::BridgeKind::liquid);
    CHECK(s.liquid.model == "table");
    CHECK(s.liquid.volume_hat == 1e-2);
    CHECK(s.liquid.contact_angle == 0.0);
    CHECK(s.liquid.surface_tension == 72.75e-3);
    CHECK(s.liquid.half_bridges == 6); // Mikami 1998, 3.4.1: a one-layer 2D bed
    CHECK(s.liquid.wet_walls);
    const safire::Scene three =
        with(replaced(replaced(replaced(wet, "dimension = 2", "dimension = 3"), "height = 0.04",
                               "height = 0.04\ndepth = 0.01"),
                      "count = 100", "count = 10"));
    CHECK(three.liquid.half_bridges == 12);
    const safire::Scene s40 = with(
        wet +
        "contact_angle = 40.0\nmodel = \"mikami-corrected\"\nwalls = \"dry\"\nhalf_bridges = 4\n");
    CHECK(s40.liquid.contact_angle == Approx(40.0 * M_PI / 180.0));
    CHECK(s40.liquid.model == "mikami-corrected");
    CHECK_FALSE(s40.liquid.wet_walls);
    CHECK(s40.liquid.half_bridges == 4);
    std::set<std::string> names;
    for (const char* model : {"table", "mikami-corrected", "willett", "rabinovich", "toroidal"}) {
        INFO(model);
        const safire::Scene m = with(wet + "model = \"" + model + "\"\n");
        const auto engine = safire::make_engine(m);
        names.insert(
            std::visit([](const auto& e) { return std::string(safire::law_name_of(e)); }, engine));
    }
    // One engine per force model type, under the names existing state files record.
    CHECK(names == std::set<std::string>{"wet-linear-table", "wet-linear-mikami",
                                         "wet-linear-willett", "wet-linear-rabinovich",
                                         "wet-linear-toroidal"});
    CHECK(safire::law_name<safire::DryLinearLaw>() == "dry-linear");
    CHECK(safire::law_name<safire::DryHertzLaw>() == "dry-hertz");
    CHECK(safire::law_name<safire::SolidLaw>() == "solid-linear-iron");
    // The thesis' regression as printed breaks the physical bound on a wall everywhere
    // (cohesive::MikamiRegression::check): refused, pointing to the corrected set.
    CHECK_THROWS_WITH(safire::make_engine(with(wet + "model = \"mikami\"\n")),
                      Catch::Contains("mikami-corrected and table"));
}

TEST_CASE("every key of contact.liquid is validated, naming key and value") {
    const auto bad = [&](const std::string& line) {
        return with(wet + line + "\n");
    };
    CHECK_THROWS_WITH(bad("model = \"jkr\""), Catch::Contains("contact.liquid.model = \"jkr\"") &&
                                                  Catch::Contains("\"willett\""));
    CHECK_THROWS_WITH(with(replaced(wet, "volume_hat = 1.0e-2", "volume_hat = -1.0")),
                      Catch::Contains("contact.liquid.volume_hat = -1") &&
                          Catch::Contains("(0, 1]"));
    CHECK_THROWS_WITH(with(replaced(wet, "volume_hat = 1.0e-2\n", "")),
                      Catch::Contains("missing key contact.liquid.volume_hat"));
    CHECK_THROWS_WITH(bad("contact_angle = 95.0"),
                      Catch::Contains("contact.liquid.contact_angle = 95") &&
                          Catch::Contains("deg"));
    CHECK_THROWS_WITH(bad("surface_tension = 0.0"),
                      Catch::Contains("contact.liquid.surface_tension = 0"));
    CHECK_THROWS_WITH(bad("half_bridges = 0"), Catch::Contains("contact.liquid.half_bridges = 0") &&
                                                   Catch::Contains("[1, 64]"));
    CHECK_THROWS_WITH(bad("walls = \"damp\""), Catch::Contains("contact.liquid.walls = \"damp\"") &&
                                                   Catch::Contains("\"dry\""));
    CHECK_THROWS_WITH(bad("volume = 1.0"), Catch::Contains("unknown key 'contact.liquid.volume'"));
    // Outside the force model's fitted range (Mikami's regressions: V^ <= 1e-2).
    CHECK_THROWS_WITH(
        with(replaced(wet, "volume_hat = 1.0e-2", "volume_hat = 0.05") + "model = \"mikami\"\n"),
        Catch::Contains("volume_hat"));
    CHECK_THROWS_WITH(with(replaced(good, "[contact]", "[contact]\nliquid = 3")),
                      Catch::Contains("contact.liquid = 3") && Catch::Contains("a table"));
}

TEST_CASE("every key of contact.sintering is validated, naming key and value") {
    const safire::Scene s = with(hot);
    CHECK(s.bridge == safire::BridgeKind::solid);
    CHECK(s.sintering.temperature == 1273.0);
    CHECK(s.sintering.normal_strength == cohesive::iron_neck_strength);
    CHECK(s.sintering.asperities == 9);
    CHECK_FALSE(s.sintering.walls);
    CHECK(with(hot + "walls = \"sinter\"\n").sintering.walls);
    const auto bad = [&](const std::string& line) {
        return with(hot + line + "\n");
    };
    CHECK_THROWS_WITH(with(replaced(hot, "temperature = 1273.0", "temperature = -5.0")),
                      Catch::Contains("contact.sintering.temperature = -5") &&
                          Catch::Contains("K"));
    CHECK_THROWS_WITH(with(replaced(hot, "temperature = 1273.0\n", "")),
                      Catch::Contains("missing key contact.sintering.temperature"));
    CHECK_THROWS_WITH(bad("material = \"copper\""),
                      Catch::Contains("contact.sintering.material = \"copper\"") &&
                          Catch::Contains("\"iron\""));
    CHECK_THROWS_WITH(bad("start = -1.0"), Catch::Contains("contact.sintering.start = -1"));
    CHECK_THROWS_WITH(bad("normal_strength = 0.0"),
                      Catch::Contains("contact.sintering.normal_strength = 0"));
    CHECK_THROWS_WITH(bad("shear_strength = \"high\""),
                      Catch::Contains("contact.sintering.shear_strength = \"high\""));
    CHECK_THROWS_WITH(bad("asperities = -2"),
                      Catch::Contains("contact.sintering.asperities = -2") &&
                          Catch::Contains("[0, 1000]"));
    CHECK_THROWS_WITH(bad("asperity_radius = 0.0"),
                      Catch::Contains("contact.sintering.asperity_radius = 0"));
    CHECK_THROWS_WITH(bad("collision_time = \"soft\""),
                      Catch::Contains("contact.sintering.collision_time = \"soft\"") &&
                          Catch::Contains("\"dem\""));
    CHECK_THROWS_WITH(bad("bond_friction = -0.1"),
                      Catch::Contains("contact.sintering.bond_friction = -0.1"));
    CHECK_THROWS_WITH(bad("walls = \"wet\""),
                      Catch::Contains("contact.sintering.walls = \"wet\"") &&
                          Catch::Contains("\"sinter\""));
    CHECK_THROWS_WITH(bad("heat = 1"), Catch::Contains("unknown key 'contact.sintering.heat'"));
}

TEST_CASE("bridges need the linear spring and one kind per scene") {
    const std::string hertz =
        replaced(replaced(good, "law = \"linear\"", "law = \"hertz\""), "stiffness = 800.0",
                 "youngs_modulus = 1e9\npoisson_ratio = 0.3");
    CHECK_THROWS_WITH(with(hertz + "[contact.liquid]\nvolume_hat = 1.0e-2\n"),
                      Catch::Contains("contact.law = \"hertz\"") &&
                          Catch::Contains("[contact.liquid]"));
    CHECK_THROWS_WITH(with(wet + "[contact.sintering]\ntemperature = 1273.0\n"),
                      Catch::Contains("contact.sintering") &&
                          Catch::Contains("one bridge kind per scene"));
}

TEST_CASE("the shipped wet and sintering scenes load as the thesis' tables say") {
    const auto dir = std::filesystem::path(COHESIVE_SOURCE_DIR) / "examples/safire/scenes";
    const safire::Scene wet2d = safire::load_scene(dir / "thesis_2d_wet.toml");
    CHECK(wet2d.count == 14000); // Table 3.1
    CHECK(wet2d.liquid.volume_hat == 1e-2);
    CHECK(wet2d.liquid.contact_angle == 0.0);
    CHECK(wet2d.liquid.half_bridges == 6);
    CHECK(wet2d.step == 2.58e-5);
    const safire::Scene hot1273 = safire::load_scene(dir / "thesis_solid_1273k.toml");
    CHECK(hot1273.count == 7000); // Table 3.8
    CHECK(hot1273.diameter == 2e-4);
    CHECK(hot1273.density == 7800.0);
    CHECK(hot1273.sintering.temperature == 1273.0);
    CHECK(hot1273.sintering.normal_strength == 4e6);
    CHECK(hot1273.sintering.shear_strength == 1.6e7);
    CHECK(hot1273.step == 1e-6);
    CHECK(hot1273.sintering.walls);  // the plate sinters: Fig. 3.42's trends (validation.md)
    CHECK(hot1273.warnings.empty()); // 1e-6 s is below the stable step
    for (const char* name : {"short_wet.toml", "short_solid.toml"}) {
        INFO(name);
        CHECK_NOTHROW(safire::load_scene(dir / name));
    }
}
