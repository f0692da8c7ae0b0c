#pragma once
// The loop of a DEM-only run (`safire dem`) and its outputs: before every step a coupling
// callback may set the external forces; after it the outputs fall due on the simulated clock
// (so a restarted run writes the same files at the same times):
//   - VTK particle files <dir>/particles_NNNNNN.vtk   (output.vtk_every)
//   - PNG snapshots      <dir>/bed_NNNNNN.png         (output.png_every)
//   - a CSV time series  <dir>/series.csv             (output.csv_every, SeriesCsv; the
//     fluidized-bed run `safire run` writes it too)
//   - a checkpoint       <dir>/checkpoint.state       (output.checkpoint_every, atomic)
// and a progress line on stderr.
//
//   safire::RunOutputs outputs(scene, engine);
//   safire::run_until(engine, t_end, [&](auto& e) { /* e.external_forces()[p] = ... */ },
//                     outputs);

#include "../dem/engine_variant.hpp"
#include "../io/checkpoint_files.hpp"
#include "../io/png_output.hpp"
#include "../io/progress.hpp"
#include "../io/scene.hpp"
#include "../io/state_io.hpp"
#include "../io/vtk_output.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

namespace safire {

// One row of the CSV time series.
struct BedSummary {
    double kinetic_energy = 0.0;       // (J)
    double mean_coordination = 0.0;    // touching neighbours per particle
    double bed_height = 0.0;           // highest particle top above the distributor (m)
    double distributor_force = 0.0;    // particles' push on the distributor plate (N)
    double distributor_pressure = 0.0; // that force per plate area (Pa); 2D: per d_p depth
    std::size_t bridges = 0;           // live liquid bridges or necked contacts (walls included)
    double mean_neck_radius = 0.0; // solid: one neck's radius, mean over the necked contacts (m)
    double liquid_volume = 0.0;    // wet: films + bridges (m^3), constant over a run
    std::int64_t liquid_units = 0; // wet: the same in the engine's integer units
    double bridge_liquid_volume = 0.0; // wet: the particle liquid held by bridges (m^3)
};

// A wet engine's liquid, films and bridges together (m^3): constant over a run.
template <class E>
double liquid_volume(const E& e) requires E::liquid {
    return e.films().to_volume(e.liquid_units());
}

template <class E>
BedSummary summarize(const E& e) {
    constexpr int Dim = E::dimension;
    BedSummary s;
    s.kinetic_energy = e.kinetic_energy();
    double z = 0.0;
    for (const int c : e.coordination())
        z += c;
    s.mean_coordination = e.size() ? z / static_cast<double>(e.size()) : 0.0;
    const auto& box = e.config();
    for (std::size_t p = 0; p < e.size(); ++p)
        s.bed_height =
            std::max(s.bed_height, e.positions()[p][Dim - 1] + e.radii()[p] - box.lo[Dim - 1]);
    const std::uint32_t distributor = 2 * (Dim - 1); // box_walls: the low face of the last axis
    for (std::size_t k = 0; k < e.wall_slots(); ++k)
        if (e.wall_index(k) == distributor)
            s.distributor_force += e.wall_force(k)[Dim - 1]; // the plate pushes up
    double area = box.hi[0] - box.lo[0];
    if constexpr (Dim == 3)
        area *= box.hi[1] - box.lo[1];
    else
        area *= e.size() ? 2.0 * e.radii()[0] : 1.0;
    s.distributor_pressure = s.distributor_force / area;
    s.bridges = e.bridge_count();
    if constexpr (E::solid)
        s.mean_neck_radius = e.mean_neck_radius();
    if constexpr (E::liquid) {
        s.liquid_volume = liquid_volume(e);
        s.liquid_units = e.liquid_units();
        s.bridge_liquid_volume = e.films().to_volume(e.bridge_units());
    }
    return s;
}

// The summary's lines on cohesion: the bridges at the end, solid, their mean neck radius, and,
// wet, the liquid at the start and at the end of a run (equal: the engine counts liquid in
// integer units).
template <class E, class Report>
void report_cohesion(Report& r, const E& e, const BedSummary& at_start) {
    if constexpr (E::law_type::has_cohesion)
        r.add("bridges_at_end", static_cast<double>(e.bridge_count()));
    if constexpr (E::solid)
        r.add("mean_neck_radius_at_end", e.mean_neck_radius(), "m");
    if constexpr (E::liquid) {
        r.add("liquid_volume_at_start", at_start.liquid_volume, "m^3");
        r.add("liquid_volume_at_end", liquid_volume(e), "m^3");
        r.add_integer("liquid_units_at_start", at_start.liquid_units);
        r.add_integer("liquid_units_at_end", e.liquid_units());
    }
}

// The energy balance of the tracked steps (Engine::track_energy, dem/energy_balance.hpp): the
// bed's energy at both ends, the external work (gas drag and pressure gradient), what the
// contacts dissipated, and the residual E_end - E_start - W + D, also over D.
template <class E, class Report>
void report_energy_balance(Report& r, const E& e) {
    const EnergyBalance b = e.energy_balance();
    r.add_integer("energy_balance_steps", b.steps);
    r.add("kinetic_energy_at_start", b.kinetic_at_start, "J");
    r.add("kinetic_energy_at_end", b.kinetic, "J");
    r.add("potential_energy_at_start", b.potential_at_start, "J");
    r.add("potential_energy_at_end", b.potential, "J");
    r.add("stored_energy_at_start", b.stored_at_start, "J");
    r.add("stored_energy_at_end", b.stored, "J");
    r.add("external_work", b.external_work, "J");
    r.add("dissipated_energy", b.dissipated, "J");
    r.add("energy_residual", b.residual(), "J");
    r.add("energy_residual_over_dissipated", b.residual() / b.dissipated);
}

namespace detail {
// Outputs every `every` s of simulated time (0 = never): the index of the first one after t,
// and whether one fell due at t (advancing `next` past it).
inline long next_index(double t, double every) {
    return every > 0.0 ? static_cast<long>(std::floor(t / every + 1e-9)) + 1 : 0;
}
// The time outputs fall due at: the engine's, past the rounding of its summed steps.
template <class E>
double output_time(const E& e) {
    return e.time() + 1e-9 * e.time_step();
}
inline bool due(double t, double every, long& next) {
    if (every <= 0.0 || t < static_cast<double>(next) * every)
        return false;
    next = static_cast<long>(std::floor(t / every)) + 1;
    return true;
}
} // namespace detail

// <dir>/series.csv, a row every output.csv_every s: the bed's summary (BedSummary) and, with
// bridges, their number; solid, the mean neck radius; wet, the liquid in all and in bridges
// (the first is constant over a run). A run that starts from a checkpoint continues it: the
// rows after the checkpoint's time, which the run it restarts may have written before it
// stopped, are dropped, so the file reads as one run's.
template <class E>
class SeriesCsv {
public:
    SeriesCsv(const Scene& s, const E& e) : every_(s.csv_every) {
        std::filesystem::create_directories(s.output_directory);
        const auto series = s.output_directory / "series.csv";
        const bool fresh = !std::filesystem::exists(series) || e.time() == 0.0;
        if (!fresh) // a row is printed to 10 digits: half a step tells its time from the next's
            keep_rows_until(series, e.time() + 0.5 * e.time_step());
        csv_.open(series, fresh ? std::ios::trunc : std::ios::app);
        if (!csv_)
            throw run_error("cannot write '" + series.string() + "'");
        csv_.precision(10);
        if (fresh) {
            csv_ << "time_s,kinetic_energy_J,mean_coordination,bed_height_m,"
                    "distributor_force_N,distributor_pressure_Pa";
            if constexpr (E::law_type::has_cohesion)
                csv_ << ",bridges";
            if constexpr (E::solid)
                csv_ << ",mean_neck_radius_m";
            if constexpr (E::liquid)
                csv_ << ",liquid_volume_m3,bridge_liquid_volume_m3";
            csv_ << "\n";
        }
        next_ = detail::next_index(e.time(), every_);
    }

    // Writes a row if one fell due by the engine's time.
    void after_step(const E& e) {
        if (!detail::due(detail::output_time(e), every_, next_))
            return;
        const auto s = summarize(e);
        csv_ << e.time() << "," << s.kinetic_energy << "," << s.mean_coordination << ","
             << s.bed_height << "," << s.distributor_force << "," << s.distributor_pressure;
        if constexpr (E::law_type::has_cohesion)
            csv_ << "," << s.bridges;
        if constexpr (E::solid)
            csv_ << "," << s.mean_neck_radius;
        if constexpr (E::liquid)
            csv_ << "," << s.liquid_volume << "," << s.bridge_liquid_volume;
        csv_ << "\n";
        csv_.flush();
    }

private:
    // Rewrites the file with its header and the rows of time <= t.
    static void keep_rows_until(const std::filesystem::path& file, double t) {
        std::ifstream in(file);
        std::string line, kept;
        for (bool header = true; std::getline(in, line); header = false)
            if (header || std::strtod(line.c_str(), nullptr) <= t)
                kept += line + "\n";
        in.close();
        std::ofstream(file, std::ios::trunc) << kept;
    }

    double every_;
    std::ofstream csv_;
    long next_ = 0;
};

// The engine's state saved to `file` every output.checkpoint_every s of simulated time, with
// the files a coupled code adds (commit_checkpoint: a run killed at any moment leaves a complete
// checkpoint).
template <class E>
class Checkpoints {
public:
    Checkpoints(const Scene& s, const E& e, std::filesystem::path file)
        : every_(s.checkpoint_every), next_(detail::next_index(e.time(), every_)),
          file_(std::move(file)) {}

    // Saves a checkpoint if one fell due by the engine's time, with the images more() returns
    // (a std::vector<CheckpointImage> of the same step).
    template <class More>
    void after_step(const E& e, More&& more) {
        if (!detail::due(detail::output_time(e), every_, next_))
            return;
        std::vector<CheckpointImage> files{{file_, state_image(e, law_name_of(e))}};
        for (auto& f : more())
            files.push_back(std::move(f));
        commit_checkpoint(files);
    }
    void after_step(const E& e) {
        after_step(e, [] { return std::vector<CheckpointImage>{}; });
    }

private:
    double every_;
    long next_;
    std::filesystem::path file_;
};

template <class E>
class RunOutputs {
public:
    RunOutputs(const Scene& s, const E& e)
        : scene_(s), series_(s, e), checkpoints_(s, e, s.checkpoint_file()) {
        next_vtk_ = detail::next_index(e.time(), s.vtk_every);
        next_png_ = detail::next_index(e.time(), s.png_every);
    }

    void after_step(const E& e) {
        const double t = detail::output_time(e);
        const auto& dir = scene_.output_directory;
        char name[64];
        if (detail::due(t, scene_.vtk_every, next_vtk_)) {
            std::snprintf(name, sizeof name, "particles_%06ld.vtk", next_vtk_ - 1);
            write_vtk(e, dir / name);
        }
        if (detail::due(t, scene_.png_every, next_png_)) {
            std::snprintf(name, sizeof name, "bed_%06ld.png", next_png_ - 1);
            write_png(e, dir / name);
        }
        series_.after_step(e);
        checkpoints_.after_step(e);
    }

private:
    const Scene& scene_;
    SeriesCsv<E> series_;
    Checkpoints<E> checkpoints_;
    long next_vtk_ = 0, next_png_ = 0;
};

// Steps the engine to t_end with the outputs and a progress line; before_step(engine) is
// called before every step (the gas coupling sets external_forces() there).
template <class E, class BeforeStep>
void run_until(E& engine, double t_end, BeforeStep&& before_step, RunOutputs<E>& outputs,
               const char* what = "run") {
    Progress progress(what, engine.time(), t_end, engine.steps());
    while (engine.time() < t_end - 0.5 * engine.time_step()) {
        before_step(engine);
        engine.step();
        outputs.after_step(engine);
        progress.update(engine.time(), engine.steps());
    }
    progress.finish(engine.time(), engine.steps());
}

} // namespace safire
