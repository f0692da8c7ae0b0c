// `safire run SCENE.toml [--threads T] [--duration D] [--restart] [--energy-balance] [--json]`:
// a fluidized-bed
// run (Mikami 1998, 3.3-3.5): the scene's settled bed (`safire settle`) fluidized by the gas of
// its [gas] table for [run] duration. Leaves in the output directory the bed pressure drop
// (pressure_drop.csv, pressure_drop.png), gas maps (gas_NNNN.vtk every output.vtk_every;
// voidage_NNNN.png and the particles' snapshot bed_NNNN.png, the centre slice of a 3D bed, every
// output.png_every), the bed's time series (series.csv, every output.csv_every: bridges, necks,
// liquid; driver.hpp) and summary.txt; with [gas.averages], the time averages per gas cell at
// the end (averages.vtk, averages.csv; io/average_output.hpp); prints the summary (--json: as
// JSON). Every output.checkpoint_every it saves the particles (checkpoint.state) and the gas
// (with the averages' sums: gas_checkpoint.state, gas_state.hpp); --restart continues the last
// checkpoint to --duration as if the run had not stopped: the same outputs, to the bit, and the
// summary of the whole run (its wall time and gas share are the restarted part's).
// --energy-balance books the particles' energy over the run (Engine::track_energy; from the
// restart, for a restarted run) and adds it to the summary.

#include "../dem/engine_variant.hpp"
#include "../gas/fluidized_bed.hpp"
#include "../io/average_output.hpp"
#include "../io/gas_output.hpp"
#include "../io/gas_state.hpp"
#include "../io/progress.hpp"
#include "driver.hpp"
#include "resources.hpp"
#include "scene_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <type_traits>

namespace safire {
namespace {

std::string numbered(const char* stem, long k, const char* ext) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%04ld.%s", stem, k, ext);
    return name;
}

// Writes the time averages, if any gas step was sampled, and names the files in the summary.
template <class Bed>
void report_averages(Report& r, const Bed& bed, const std::filesystem::path& out) {
    const auto& avg = bed.averages();
    r.add_integer("averaged_gas_steps", avg.samples());
    if (avg.samples() == 0) {
        const std::string why = "not written: no gas step began at or after gas.averages.from";
        r.add_text("averages_csv", why);
        r.add_text("averages_vtk", why);
        return;
    }
    gas::write_average_csv(out / "averages.csv", bed.coupling().grid(), avg);
    gas::write_average_vtk(out / "averages.vtk", bed.coupling().grid(), avg);
    r.add_text("averages_csv", (out / "averages.csv").string());
    r.add_text("averages_vtk", (out / "averages.vtk").string());
}

std::string run_bed(const std::vector<std::string>& args) {
    auto [scene, options] = scene_command_line("run", args, {"threads", "duration"},
                                               {"json", "restart", "energy-balance"});
    const int threads = apply_threads(options);
    const double duration = options.number("duration", scene.duration);
    if (!(duration > 0.0))
        throw usage_error("option --duration: must be > 0 s");
    const gas::GasScene g = gas::read_gas_scene(scene);
    // The statistics start after the rise of u0: a run that ends inside it would have none.
    if (!(duration > g.start_up_time)) {
        std::ostringstream why;
        why << "option --duration: must be longer than gas.start_up_time (" << g.start_up_time
            << " s)";
        throw usage_error(why.str());
    }
    if (g.averages.enabled && !(duration > g.averages.from)) {
        std::ostringstream why;
        why << "option --duration: must be longer than gas.averages.from (" << g.averages.from
            << " s)";
        throw usage_error(why.str());
    }
    const auto out = scene.output_directory;
    std::filesystem::create_directories(out);
    const bool restart = options.flag("restart");
    return with_engine(scene, [&](auto& engine) {
        const auto checkpoint =
            start_or_restart(engine, scene, restart,
                             {particle_checkpoint(scene.checkpoint_file()),
                              gas::gas_checkpoint(scene.gas_checkpoint_file())});
        const double t0 = engine.time();
        if (restart && !(duration > t0 + 0.5 * engine.time_step()))
            throw usage_error("option --duration: the checkpoint is at " + std::to_string(t0) +
                              " s already");
        const BedSummary at_start = summarize(engine);
        const std::size_t particles_at_start = engine.size();
        const bool energy_balance = options.flag("energy-balance");
        if (energy_balance)
            engine.track_energy();
        return gas::with_drag(g, [&](auto drag) {
            gas::FluidizedBed bed(engine, scene, g, g.run_schedule(), drag, g.averages);
            if (restart)
                gas::load_gas_state(bed, checkpoint[1]);
            std::optional<SeriesCsv<std::decay_t<decltype(engine)>>> series;
            if (scene.csv_every > 0.0)
                series.emplace(scene, engine);
            const auto wall0 = std::chrono::steady_clock::now();
            Progress progress("run", t0, duration, engine.steps());
            // The gas maps and snapshots after the first gas step, then every vtk_every and
            // png_every s of simulated time, numbered by that time, so that a restarted run
            // numbers on from its checkpoint's.
            const auto first_due = [&](double every) {
                return restart ? detail::next_index(t0, every) : 0L;
            };
            long next_vtk = first_due(scene.vtk_every), next_png = first_due(scene.png_every);
            Checkpoints checkpoints(scene, engine, scene.checkpoint_file());
            while (engine.time() < duration - 0.5 * engine.time_step()) {
                bed.step();
                if (series)
                    series->after_step(engine);
                progress.update(engine.time(), engine.steps());
                const double t = detail::output_time(engine);
                if (detail::due(t, scene.vtk_every, next_vtk))
                    gas::write_gas_vtk(out / numbered("gas", next_vtk - 1, "vtk"), bed.coupling());
                if (detail::due(t, scene.png_every, next_png)) {
                    write_png(engine, out / numbered("bed", next_png - 1, "png"));
                    gas::write_cell_png(out / numbered("voidage", next_png - 1, "png"),
                                        bed.coupling().voidage(), g.cells, scene.dimension, 0.3,
                                        1.0);
                }
                checkpoints.after_step(engine, [&] {
                    return std::vector{gas::gas_state_image(bed, scene.gas_checkpoint_file())};
                });
            }
            progress.finish(engine.time(), engine.steps());
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            gas::write_pressure_csv(out / "pressure_drop.csv", bed.samples());
            const double weight = bed.weight_per_area();
            const bool plotted = gas::plot_csv(
                out / "pressure_drop.csv", out / "pressure_drop.png", 1, 3, "time (s)",
                "bed pressure drop (Pa)", scene.file.filename().string() + ": bed pressure drop",
                weight, "bed weight less buoyancy per area");
            // Statistics over the second half, and never inside the rise of u0: past the
            // start-up from the settled bed.
            const double statistics_from = std::max(0.5 * duration, g.start_up_time);
            const auto st = gas::pressure_statistics(bed.samples(), statistics_from, duration);
            Report r;
            r.add_integer("particles_at_start", static_cast<std::int64_t>(particles_at_start));
            r.add_integer("particles", static_cast<std::int64_t>(engine.size()));
            r.add_text("contact_law", law_name_of(engine));
            report_cohesion(r, engine, at_start);
            if (energy_balance)
                report_energy_balance(r, engine);
            r.add("simulated_time", engine.time(), "s");
            r.add("superficial_velocity", g.superficial_velocity, "m/s");
            r.add("statistics_from", statistics_from, "s");
            r.add("mean_pressure_drop", st.mean, "Pa");
            r.add("pressure_drop_rms", st.rms, "Pa");
            r.add("bed_weight_per_area", weight, "Pa");
            r.add("pressure_drop_over_weight", st.mean / weight);
            r.add("gas_steps", static_cast<double>(bed.samples().size()));
            r.add("simple_iterations_per_gas_step", bed.mean_iterations());
            r.add("unconverged_gas_steps", static_cast<double>(bed.unconverged_steps()));
            r.add("wall_time", wall, "s");
            r.add("wall_seconds_per_simulated_second", wall / (engine.time() - t0));
            // Lagged: the gas's own thread's time, beside the particles' (fluidized_bed.hpp).
            r.add("gas_share_of_wall_time", bed.gas_seconds() / wall);
            r.add_text("coupling",
                       g.coupling == gas::CouplingOrder::lagged ? "lagged" : "sequential");
            r.add("threads", threads);
            r.add("peak_memory_bytes", static_cast<double>(peak_memory_bytes()));
            r.add_text("pressure_drop_csv", (out / "pressure_drop.csv").string());
            if (series)
                r.add_text("series_csv", (out / "series.csv").string());
            if (g.averages.enabled)
                report_averages(r, bed, out);
            r.add_text("pressure_drop_png", plotted ? (out / "pressure_drop.png").string()
                                                    : "not drawn: gnuplot not found");
            std::ofstream(out / "summary.txt") << r.str(false);
            return r.str(options.flag("json"));
        });
    });
}

const bool registered = register_command(
    "run", {"fluidize the settled bed with the scene's [gas]; pressure drop, gas maps, checkpoints "
            "(--restart continues the last)",
            run_bed});

} // namespace
} // namespace safire
