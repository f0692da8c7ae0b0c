// The [gas] table: every key validated, errors name the key, the value and what is allowed.

#include <io/gas_scene.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

using namespace safire;

namespace {
Scene scene_with_gas(const std::string& gas) {
    return parse_scene(
        "[bed]\ndimension = 2\nwidth = 0.154\nheight = 0.3825\n"
        "[particles]\ncount = 10\ndiameter = 1.0e-3\ndensity = 2650.0\n"
        "[contact]\nlaw = \"linear\"\nstiffness = 800.0\nrestitution = 0.9\nfriction = 0.3\n"
        "[time]\nstep = 1e-5\n" +
        gas);
}
} // namespace

TEST_CASE("[gas]: the thesis' 2D bed reads as Table 3.1 says") {
    const auto g = gas::read_gas_scene(scene_with_gas(
        "[gas]\ncells = [41, 105]\ninlet = \"nozzles\"\nnozzle_count = 6\n"
        "nozzle_width = 3.7e-3\nsuperficial_velocity = 1.2\n[gas.umf]\nramp = 13.0\n"));
    CHECK(g.cells[0] == 41);
    CHECK(g.cells[1] == 105);
    CHECK(g.nozzles);
    CHECK(g.gas.density == 1.15);
    CHECK(g.gas.viscosity == 1.75e-5);
    CHECK(g.umf);
    CHECK(g.umf_ramp == 13.0);
    CHECK(g.coupling == gas::CouplingOrder::sequential); // the thesis' order unless asked
    CHECK(gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41, 105]\ncoupling = \"lagged\"\n"))
              .coupling == gas::CouplingOrder::lagged);
    const auto s = scene_with_gas("[gas]\ncells = [41, 105]\ninlet = \"nozzles\"\n"
                                  "nozzle_count = 6\nsuperficial_velocity = 1.2\n");
    const auto plan = gas::read_gas_scene(s).inflow_plan<2>(s, {1.2});
    REQUIRE(plan.nozzles.size() == 6);
    CHECK(plan.nozzles[0].center[0] == Approx(0.154 / 12));
}

TEST_CASE("[gas]: nozzle_placement = \"cells\" moves each nozzle onto the cell it falls in") {
    // Table 3.1's 41 cells and six nozzles of 3.7 mm: evenly spaced, a nozzle's centre lies at
    // (k + 1/2) 41/6 cells, between two cells' centres, and it feeds both; on cells, each feeds
    // the one cell that holds its centre (the thesis' cell flags, 3.2.3), all of u0 together.
    const std::string table = "[gas]\ncells = [41, 105]\ninlet = \"nozzles\"\nnozzle_count = 6\n"
                              "nozzle_width = 3.7e-3\nsuperficial_velocity = 1.2\n";
    const auto even = scene_with_gas(table);
    const auto cells = scene_with_gas(table + "nozzle_placement = \"cells\"\n");
    const double dx = 0.154 / 41;
    const auto fed_cells = [](const Scene& s) {
        const auto g = gas::read_gas_scene(s);
        const gas::Inflow<2> inflow(g.grid<2>(s), g.inflow_plan<2>(s, {1.2}));
        std::vector<double> flux;
        inflow.fill(0.0, flux);
        std::vector<std::size_t> fed;
        for (std::size_t k = 0; k < flux.size(); ++k)
            if (flux[k] > 0.0)
                fed.push_back(k);
        CHECK(inflow.superficial_velocity(0.0) == Approx(1.2));
        return std::pair{g.inflow_plan<2>(s, {1.2}), fed};
    };
    const auto [even_plan, even_fed] = fed_cells(even);
    const auto [plan, fed] = fed_cells(cells);
    CHECK(even_fed.size() == 12);
    REQUIRE(plan.nozzles.size() == 6);
    const std::vector<std::size_t> expected{3, 10, 17, 23, 30, 37};
    CHECK(fed == expected);
    for (std::size_t k = 0; k < 6; ++k) {
        CHECK(plan.nozzles[k].center[0] == Approx((expected[k] + 0.5) * dx));
        CHECK(std::floor(even_plan.nozzles[k].center[0] / dx) == expected[k]);
    }
    CHECK_THROWS_WITH(gas::read_gas_scene(scene_with_gas(table + "nozzle_placement = \"odd\"\n")),
                      Catch::Contains("gas.nozzle_placement = \"odd\""));
    CHECK_THROWS_WITH(gas::read_gas_scene(scene_with_gas(
                          "[gas]\ncells = [41, 105]\nnozzle_placement = \"cells\"\n")),
                      Catch::Contains("gas.nozzle_placement"));
}

TEST_CASE("[gas]: bad tables are refused with the key named") {
    CHECK_THROWS_WITH(gas::read_gas_scene(scene_with_gas("")), Catch::Contains("[gas]"));
    CHECK_THROWS_WITH(gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41]\n")),
                      Catch::Contains("gas.cells"));
    // Cells narrower than a particle: Eq. 3.1's split needs at least one diameter.
    CHECK_THROWS_WITH(gas::read_gas_scene(scene_with_gas("[gas]\ncells = [400, 105]\n")),
                      Catch::Contains("one particle diameter"));
    CHECK_THROWS_WITH(
        gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41, 105]\nvelocity = 1\n")),
        Catch::Contains("unknown key 'gas.velocity'"));
    CHECK_THROWS_WITH(
        gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41, 105]\ndrag = \"stokes\"\n")),
        Catch::Contains("gas.drag = \"stokes\""));
    CHECK_THROWS_WITH(
        gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41, 105]\ncoupling = \"early\"\n")),
        Catch::Contains("gas.coupling = \"early\""));
    CHECK_THROWS_WITH(gas::read_gas_scene(scene_with_gas(
                          "[gas]\ncells = [41, 105]\nsuperficial_velocity = -1.0\n")),
                      Catch::Contains("gas.superficial_velocity"));
    CHECK_THROWS_WITH(gas::read_gas_scene(
                          scene_with_gas("[gas]\ncells = [41, 105]\n[gas.pulse]\nperiod = 1.0\n")),
                      Catch::Contains("gas.pulse.velocity"));
    // A voidage floor of 1 would empty every cell of its particles: the scene refuses it, as
    // the coupling would.
    CHECK_THROWS_WITH(
        gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41, 105]\nmin_voidage = 1.0\n")),
        Catch::Contains("gas.min_voidage") && Catch::Contains("(0, 1)"));
    CHECK(gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41, 105]\nmin_voidage = 0.99\n"))
              .min_voidage == 0.99);
}

TEST_CASE("[gas.averages]: off unless given, from required, every gas step sampled by default") {
    const std::string cells = "[gas]\ncells = [41, 105]\n";
    CHECK_FALSE(gas::read_gas_scene(scene_with_gas(cells)).averages.enabled);
    const auto a =
        gas::read_gas_scene(scene_with_gas(cells + "[gas.averages]\nfrom = 0.5\n")).averages;
    CHECK(a.enabled);
    CHECK(a.from == 0.5);
    CHECK(a.every == 1);
    CHECK(gas::read_gas_scene(scene_with_gas(cells + "[gas.averages]\nfrom = 0\nevery = 20\n"))
              .averages.every == 20);
    for (const auto& [table, key] : std::vector<std::pair<std::string, std::string>>{
             {"every = 2\n", "missing key gas.averages.from"},
             {"from = -0.1\n", "gas.averages.from = -0.1"},
             {"from = 0.5\nevery = 0\n", "gas.averages.every = 0"},
             {"from = 0.5\nevery = 2.5\n", "gas.averages.every = 2.5"},
             {"from = 0.5\nstart = 1\n", "unknown key 'gas.averages.start'"}})
        CHECK_THROWS_WITH(gas::read_gas_scene(scene_with_gas(cells + "[gas.averages]\n" + table)),
                          Catch::Contains(key));
}

TEST_CASE("[gas]: start_up_time raises u0 linearly from zero, for run and umf alike") {
    const auto s = scene_with_gas("[gas]\ncells = [41, 105]\ninlet = \"nozzles\"\n"
                                  "superficial_velocity = 1.2\nstart_up_time = 0.2\n"
                                  "[gas.umf]\nstart_velocity = 1.0\nhold = 0.5\nramp = 1.0\n");
    const auto g = gas::read_gas_scene(s);
    const auto run = g.run_schedule();
    CHECK(run.at(0.0) == 0.0);
    CHECK(run.at(0.05) == Approx(0.3));
    CHECK(run.at(0.2) == Approx(1.2));
    CHECK(run.at(10.0) == 1.2);
    // What the plate delivers follows the same rise.
    CHECK(g.inflow_plan<2>(s, run).nozzle_superficial.at(0.1) == Approx(0.6));
    const auto umf = g.umf_schedule();
    CHECK(umf.at(0.1) == Approx(0.5));
    CHECK(umf.at(0.4) == 1.0);
    CHECK(umf.at(1.0) == Approx(0.5));
    CHECK(umf.at(2.0) == 0.0);
    // Without the key the run starts at full velocity, as before.
    CHECK(gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41, 105]\n"
                                             "superficial_velocity = 1.2\n"))
              .run_schedule()
              .at(0.0) == 1.2);
    CHECK_THROWS_WITH(
        gas::read_gas_scene(scene_with_gas(
            "[gas]\ncells = [41, 105]\nstart_up_time = 1.0\n[gas.umf]\nhold = 0.5\n")),
        Catch::Contains("gas.umf.hold = 0.5 s") && Catch::Contains("gas.start_up_time = 1 s"));
    CHECK_THROWS_WITH(
        gas::read_gas_scene(scene_with_gas("[gas]\ncells = [41, 105]\nstart_up_time = -1.0\n")),
        Catch::Contains("gas.start_up_time"));
}

TEST_CASE("[gas]: the shipped thesis 2D scenes step the gas every 20 steps, lagged") {
    // docs/validation.md, "Step ratio and coupling order".
    const auto root = std::filesystem::path(COHESIVE_SOURCE_DIR) / "examples/safire";
    for (const auto& file : {root / "scenes/thesis_2d_dry.toml", root / "scenes/thesis_2d_wet.toml",
                             root / "gas/scenes/thesis_2d_porous.toml",
                             root / "gas/scenes/thesis_2d_porous_wet.toml"}) {
        INFO(file);
        const auto g = gas::read_gas_scene(load_scene(file));
        CHECK(g.step_ratio == 20);
        CHECK(g.coupling == gas::CouplingOrder::lagged);
    }
    // The wet porous bed is the wet nozzle bed's particles and bridges on the dry porous bed's
    // plate and ramp (docs/validation.md, "Wet 2D bed: u_mf").
    const Scene wet = load_scene(root / "scenes/thesis_2d_wet.toml");
    const Scene porous = load_scene(root / "gas/scenes/thesis_2d_porous.toml");
    const Scene porous_wet = load_scene(root / "gas/scenes/thesis_2d_porous_wet.toml");
    CHECK(porous_wet.bridge == BridgeKind::liquid);
    CHECK(porous_wet.liquid.model == wet.liquid.model);
    CHECK(porous_wet.liquid.volume_hat == wet.liquid.volume_hat);
    CHECK(porous_wet.liquid.contact_angle == wet.liquid.contact_angle);
    CHECK(porous_wet.liquid.surface_tension == wet.liquid.surface_tension);
    CHECK(porous_wet.liquid.half_bridges == wet.liquid.half_bridges);
    CHECK(porous_wet.liquid.wet_walls == wet.liquid.wet_walls);
    CHECK(porous_wet.count == porous.count);
    const auto g = gas::read_gas_scene(porous), g_wet = gas::read_gas_scene(porous_wet);
    CHECK(g_wet.umf_hold == g.umf_hold);
    CHECK(g_wet.umf_ramp == g.umf_ramp);
    CHECK(!g_wet.nozzles);
    CHECK(!g.nozzles);
}
