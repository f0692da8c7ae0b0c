// The gas coupled to the DEM engine: a small 2D bed of the thesis' particles (small_bed.hpp),
// settled without gas, then fluidized. A fluidized bed's time-averaged pressure drop carries its
// weight less buoyancy per area; below u_mf a settled bed's drop is Ergun's for its own voidage.

#include "small_bed.hpp"

#include <gas/fluidized_bed.hpp>
#include <io/average_output.hpp>
#include <io/gas_state.hpp>

#include <cohesive/fluidization/ergun.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

using namespace safire;
using namespace safire::gas;

namespace {
using testing::small_bed;
using testing::with_settled_bed;

std::string file_bytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Height of the settled bed: the mean of the highest particles' tops in each gas column.
template <class E>
double bed_height(const E& engine, double width, int columns) {
    std::vector<double> top(static_cast<std::size_t>(columns), 0.0);
    for (std::size_t p = 0; p < engine.size(); ++p) {
        const auto x = engine.positions()[p];
        const auto c = std::min(columns - 1, static_cast<int>(x.x() / width * columns));
        top[static_cast<std::size_t>(c)] =
            std::max(top[static_cast<std::size_t>(c)], x.y() + engine.radii()[p]);
    }
    double sum = 0.0;
    for (double t : top)
        sum += t;
    return sum / columns;
}
} // namespace

TEST_CASE("fluidized bed: the mean pressure drop equals the bed's weight less buoyancy") {
    // u0 = 0.9 m/s: 1.3 times the thesis' computed u_mf (0.68 m/s), 1.6 times Wen-Yu's. The
    // gas steps every 10 or every 40 particle steps (2.6e-4 or 1e-3 s), and the particles take
    // the forces of the gas it leaves or, lagged, of the one before (1e-3 s older): the result
    // must depend on neither.
    const auto [ratio, coupling] =
        GENERATE(table<int, std::string>({{10, "sequential"}, {40, "sequential"}, {40, "lagged"}}));
    const Scene scene = parse_scene(
        small_bed(1000, "superficial_velocity = 0.9\nstep_ratio = " + std::to_string(ratio) +
                            "\ncoupling = \"" + coupling + "\"\n"));
    const GasScene g = read_gas_scene(scene);
    with_settled_bed(scene, [&](auto& engine, double t0) {
        with_drag(g, [&](auto drag) {
            FluidizedBed bed(engine, scene, g, VelocitySchedule{g.superficial_velocity}, drag);
            const double area = bed.coupling().grid().cross_section();
            double fluid_force = 0.0; // on all particles, less their buoyancy, time-averaged
            long n = 0;
            while (engine.time() < t0 + 0.6) {
                bed.step();
                if (engine.time() < t0 + 0.15)
                    continue;
                for (std::size_t p = 0; p < engine.size(); ++p)
                    fluid_force +=
                        engine.external_forces()[p].y() -
                        g.gas.density * cohesive::sphere_volume(engine.radii()[p]) * scene.gravity;
                ++n;
            }
            fluid_force /= n * area;
            const auto st = pressure_statistics(bed.samples(), t0 + 0.15, t0 + 0.6);
            INFO("step ratio " << ratio << ", " << coupling << ": mean " << st.mean << " Pa, rms "
                               << st.rms << " Pa, weight " << bed.weight_per_area()
                               << " Pa, fluid force " << fluid_force << " Pa");
            CHECK(st.mean == Approx(bed.weight_per_area()).epsilon(0.05));
            // What the gas loses the particles gain, in a moving bed too.
            CHECK(fluid_force == Approx(st.mean).epsilon(0.02));
            CHECK(bed.unconverged_steps() == 0);
            // A fluidized bed fluctuates: bubbles (the thesis' Fig. 3.6).
            CHECK(st.rms > 0.01 * st.mean);
        });
    });
}

TEST_CASE("packed bed below u_mf: the settled bed's drop is Ergun's for its own voidage") {
    const double u0 = 0.25; // Wen-Yu's u_mf is 0.56 m/s
    const int ratio = GENERATE(10, 40);
    const Scene scene = parse_scene(small_bed(
        500, "superficial_velocity = 0.25\nstep_ratio = " + std::to_string(ratio) + "\n"));
    const GasScene g = read_gas_scene(scene);
    with_settled_bed(scene, [&](auto& engine, double t0) {
        with_drag(g, [&](auto drag) {
            FluidizedBed bed(engine, scene, g, VelocitySchedule{u0}, drag);
            bed.advance_to(t0 + 0.1);
            const double height = bed_height(engine, scene.width, 7);
            double solid = 0.0;
            for (double r : engine.radii())
                solid += cohesive::sphere_volume(r);
            const double eps = 1.0 - solid / (scene.width * scene.diameter * height);
            const double ergun = cohesive::fluidization::ergun_pressure_gradient(
                                     u0, eps, scene.diameter, {g.gas.density, g.gas.viscosity}) *
                                 height;
            const auto st = pressure_statistics(bed.samples(), t0 + 0.05, t0 + 0.1);
            INFO("step ratio " << ratio << ": bed height " << height << " m, voidage " << eps
                               << ", Ergun " << ergun << " Pa, computed " << st.mean << " Pa");
            CHECK(st.mean == Approx(ergun).epsilon(0.05));
            CHECK(st.mean < 0.9 * bed.weight_per_area()); // not fluidized
        });
    });
}

TEST_CASE("lagged coupling: the gas steps beside the particles, bit for bit as on one thread") {
    // The loops go parallel at any size, so that the particles step on one thread beside the
    // gas and on two once it is done; on one thread the gas simply goes first.
    const Scene scene = parse_scene(
        small_bed(1000, "superficial_velocity = 0.9\nstep_ratio = 20\ncoupling = \"lagged\"\n"));
    const GasScene g = read_gas_scene(scene);
    const auto run_with = [&](int threads) {
        std::vector<double> trace; // every pressure sample, then every coordinate
        with_settled_bed(scene, [&](auto& engine, double t0) {
            engine.set_parallel_threshold(0);
            omp_set_num_threads(threads);
            with_drag(g, [&](auto drag) {
                FluidizedBed bed(engine, scene, g, VelocitySchedule{g.superficial_velocity}, drag);
                bed.advance_to(t0 + 0.05);
                for (const auto& s : bed.samples())
                    trace.push_back(s.pressure_drop);
                for (const auto& x : engine.positions())
                    trace.insert(trace.end(), x.data(), x.data() + x.size());
            });
        });
        return trace;
    };
    const auto one = run_with(1);
    const auto two = run_with(2);
    REQUIRE(one.size() == two.size());
    long differ = 0;
    for (std::size_t k = 0; k < one.size(); ++k)
        differ += one[k] != two[k];
    CHECK(differ == 0);
}

TEST_CASE("lagged coupling: an error on the particles' thread reaches the caller") {
    const Scene scene = parse_scene(
        small_bed(1000, "superficial_velocity = 0.9\nstep_ratio = 20\ncoupling = \"lagged\"\n"));
    const GasScene g = read_gas_scene(scene);
    with_settled_bed(scene, [&](auto& engine, double) {
        omp_set_num_threads(2);
        with_drag(g, [&](auto drag) {
            FluidizedBed bed(engine, scene, g, VelocitySchedule{g.superficial_velocity}, drag);
            bed.step(); // the first step is sequential; the next runs the gas beside the particles
            engine.set_velocity(0, {0.0, std::nan("")}); // the particles' step must refuse it
            CHECK_THROWS_WITH(bed.step(), Catch::Contains("particle 0 has a non-finite"));
        });
    });
}

TEST_CASE("a gas checkpoint continues the bed bit for bit and only with its own particles") {
    // Sequential coupling here; the lagged one end to end in cli_tests.cmake (`safire run
    // --restart`). Time averages from 0.16 s (the bed settles to 0.15 s), every fourth gas step:
    // the checkpoint at 0.17 s falls between two samples (39 gas steps after `from`), so the
    // restart must also keep their phase.
    const std::string gas = "superficial_velocity = 0.9\n[gas.averages]\nfrom = 0.16\nevery = 4\n";
    const Scene scene = parse_scene(small_bed(500, gas));
    const GasScene g = read_gas_scene(scene);
    const auto dir = std::filesystem::temp_directory_path() / "safire_gas_checkpoint_test";
    const auto particles_file = dir / "checkpoint.state", gas_file = dir / "gas.state";
    // The averages' files of a bed, as bytes.
    const auto averages = [&](const auto& bed, const std::string& name) {
        const auto csv = dir / (name + ".csv"), vtk = dir / (name + ".vtk");
        write_average_csv(csv, bed.coupling().grid(), bed.averages());
        write_average_vtk(vtk, bed.coupling().grid(), bed.averages());
        return std::pair{file_bytes(csv), file_bytes(vtk)};
    };
    with_settled_bed(scene, [&](auto& engine, double t0) {
        using E = std::decay_t<decltype(engine)>;
        // Every pressure sample, then every coordinate.
        const auto trace = [](const auto& bed) {
            std::vector<double> out;
            for (const auto& s : bed.samples())
                out.push_back(s.pressure_drop);
            for (const auto& x : bed.engine().positions())
                out.insert(out.end(), x.data(), x.data() + x.size());
            return out;
        };
        with_drag(g, [&](auto drag) {
            const VelocitySchedule u0{g.superficial_velocity};
            FluidizedBed bed(engine, scene, g, u0, drag, g.averages);
            bed.advance_to(t0 + 0.02);
            commit_checkpoint({{particles_file, state_image(engine, law_name_of(engine))},
                               gas_state_image(bed, gas_file)});
            REQUIRE(bed.averages().samples() > 0);
            bed.advance_to(t0 + 0.04);

            E restarted = std::get<E>(make_engine(scene));
            load_state(restarted, law_name_of(restarted), particles_file);
            FluidizedBed again(restarted, scene, g, u0, drag, g.averages);
            load_gas_state(again, gas_file);
            again.advance_to(t0 + 0.04);
            CHECK(trace(again) == trace(bed));
            CHECK(again.averages().samples() == bed.averages().samples());
            CHECK(averages(again, "restarted") == averages(bed, "uninterrupted"));

            // The checkpoint under other averages, or none.
            for (const AverageSettings other :
                 {AverageSettings{true, 0.16, 3}, AverageSettings{}}) {
                E fourth = std::get<E>(make_engine(scene));
                load_state(fourth, law_name_of(fourth), particles_file);
                FluidizedBed changed(fourth, scene, g, u0, drag, other);
                CHECK_THROWS_WITH(load_gas_state(changed, gas_file),
                                  Catch::Contains("the checkpoint's gas.averages are from") &&
                                      Catch::Contains("every 4 gas steps"));
            }

            // The particles of another step.
            CHECK_THROWS_WITH(load_gas_state(bed, gas_file),
                              Catch::Contains("the particles' checkpoint is of step"));
            // The particles of the checkpoint in a gas of another grid.
            std::string text = small_bed(500, gas);
            const std::string cells = "cells = [7, 28]";
            text.replace(text.find(cells), cells.size(), "cells = [7, 27]");
            const Scene other = parse_scene(text);
            const GasScene og = read_gas_scene(other);
            E third = std::get<E>(make_engine(other));
            load_state(third, law_name_of(third), particles_file);
            FluidizedBed coarser(third, other, og, VelocitySchedule{og.superficial_velocity}, drag);
            CHECK_THROWS_WITH(load_gas_state(coarser, gas_file), Catch::Contains("another grid"));
            // A gas checkpoint of the format before the averages.
            {
                std::fstream f(gas_file, std::ios::in | std::ios::out | std::ios::binary);
                f.seekp(6);
                f.write("02", 2);
            }
            CHECK_THROWS_WITH(load_gas_state(again, gas_file),
                              Catch::Contains("format 02") && Catch::Contains("reads format 03"));
        });
    });
    std::filesystem::remove_all(dir);
}

TEST_CASE("a fluidized bed gives its engine the plate's orifices, where walls grow no neck") {
    // Two nozzles and the pulse's central jet (EngineConfig::wall_openings): each a slot of its
    // own width in the distributor plate, at the centre the inflow plan gives it.
    const Scene scene =
        parse_scene(small_bed(10, "inlet = \"nozzles\"\nnozzle_count = 2\nnozzle_width = 3.6e-3\n"
                                  "superficial_velocity = 0.9\n[gas.pulse]\nvelocity = 10.0\n"
                                  "period = 0.5\nduration = 0.1\nwidth = 7.2e-3\n"));
    const GasScene g = read_gas_scene(scene);
    with_engine(scene, [&](auto& engine) {
        if constexpr (std::decay_t<decltype(engine)>::dimension == 2) {
            REQUIRE(engine.config().wall_openings.empty());
            with_drag(g, [&](auto drag) {
                FluidizedBed bed(engine, scene, g, VelocitySchedule{g.superficial_velocity}, drag);
                const auto& openings = engine.config().wall_openings;
                REQUIRE(openings.size() == 3);
                const double w = scene.width;
                const std::vector<std::pair<double, double>> expected{
                    {0.25 * w, 3.6e-3}, {0.75 * w, 3.6e-3}, {0.5 * w, 7.2e-3}};
                for (std::size_t k = 0; k < 3; ++k) {
                    CHECK(openings[k].wall == distributor_wall<2>);
                    CHECK(openings[k].center.x() == Approx(expected[k].first));
                    CHECK(openings[k].width == expected[k].second);
                }
                // The plate's normal is the vertical, so an opening covers the column above it.
                const auto& plate = engine.config().walls[distributor_wall<2>];
                CHECK(plate.normal == cohesive::Vec<2>::UnitY());
                CHECK(openings[0].covers({0.25 * w + 1.7e-3, 0.05}, plate.normal));
                CHECK_FALSE(openings[0].covers({0.25 * w + 1.9e-3, 0.0}, plate.normal));
            });
        }
    });
}
