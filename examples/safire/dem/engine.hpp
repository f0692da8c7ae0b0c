#pragma once
// The DEM engine of safire: spheres in structure-of-arrays storage, 2D (a one-particle-thick
// bed moving in a plane, Mikami 1998, 3.2.1 assumption 5) or 3D, one contact law fixed at
// compile time.
//
// A step (velocity Verlet with rotation, the scheme of LAMMPS's fix nve/sphere):
//   1. v += dt/2 a, w += dt/2 alpha; x += dt v  (a from contacts, gravity, external force);
//   2. rebuild the neighbor lists when a particle moved more than half the skin since the last
//      rebuild (cell lists; cutoff = contact + law reach + skin), carrying every contact's
//      history over (both lists stay sorted by key, so the carry-over is one merge); every
//      EngineConfig::sort_every steps, renumber the particles along the cells first;
//   3. every pair and wall contact computes its force into its own slot (in parallel);
//   4. every particle gathers its slots in a fixed order, then v += dt/2 a, w += dt/2 alpha.
// Nothing depends on the order threads finish in: a run is bit-identical for any thread count.
// Steps 3 and 4 split their slots and particles into contiguous ranges whose times the threads
// measure and even out (balanced_ranges.hpp); which thread computes a slot changes no bit.
//
// Bridges (a law with a LiquidBridge or SolidBridge part, bridge_parts.hpp):
//   - liquid: the engine holds the particles' films (LiquidFilms, filled by wet()); every pair
//     and wall slot that may form (surfaces touching) or rupture (gap >= h_c) a bridge is set
//     aside by step 3's pass and updated after it, serially, in slot order, so which bridge draws
//     a shared film first never depends on the threads, each followed by its force; a slot dropped
//     at a rebuild is updated once more (its gap is beyond reach >= h_c: its bridge ruptures and
//     the liquid returns);
//   - solid: while a temperature is set (set_temperature), each pair's necks are updated right
//     after its force in step 3 (each slot touches only its own history). Walls sinter only
//     when EngineConfig::sintering_walls says so: the thesis' necks form "between any
//     contacting particles" (Mikami 1998, 3.5.1, item 2), and says nothing of its walls; and
//     not over the walls' openings (the plate's orifices: EngineConfig::wall_openings).
//
// Coupling: external_forces() (drag + pressure gradient, N per particle) is added to every
// particle at both half kicks of each step until it is overwritten.
//
// This header holds the configuration and the class. The members defined out of the class are
// grouped by job, in headers included at its end:
//   engine_energy.hpp     the energy balance of tracked steps;
//   engine_forces.hpp     the step, the force pass over the slots and the gather (1, 3, 4);
//   engine_neighbors.hpp  the lists: the search, the rebuild and its merge of the histories,
//                         the renumbering along the cells, the slots' indices per particle (2);
//   engine_liquid.hpp     liquid laws: wetting, the serial bridge pass, a loaded state's films;
//   engine_sintering.hpp  solid laws: the temperature, the step's sintering, the necks;
//   engine_state.hpp      save, load and the checks a loaded state passes.

#include "balanced_ranges.hpp"
#include "bridge_parts.hpp"
#include "energy_balance.hpp"
#include "errors.hpp"

#include <cohesive/core/contact.hpp>
#include <cohesive/core/inline.hpp>
#include <cohesive/core/material.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <omp.h>

namespace safire {

// The calling thread's share [begin, end) of n items in one contiguous range per thread of the
// team, in thread order: what a loop whose per-thread results are later joined in order needs.
struct ThreadRange {
    std::int64_t begin, end;
};
inline ThreadRange thread_range(std::int64_t n) {
    const std::int64_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    return {n * t / nt, n * (t + 1) / nt};
}

// A hole in a wall: a slot (2D) or square (3D) of side `width` (m) centred at `center`, a point
// on the wall's plane; the distributor's gas orifices. Particles still rest on it (the thesis'
// plate is flat where its nozzles open), but a sintering wall grows no neck where a particle's
// centre lies over it: there is no plate metal there.
template <int Dim>
struct WallOpening {
    std::size_t wall = 0; // index into EngineConfig::walls
    cohesive::Vec<Dim> center = cohesive::Vec<Dim>::Zero();
    double width = 0.0;

    // Whether the point x lies over the opening of the wall with the given unit normal.
    bool covers(const cohesive::Vec<Dim>& x, const cohesive::Vec<Dim>& normal) const {
        const cohesive::Vec<Dim> d = x - center;
        return (d - d.dot(normal) * normal).cwiseAbs().maxCoeff() <= 0.5 * width;
    }
};

// The box, its walls and the integration settings of an engine.
template <int Dim>
struct EngineConfig {
    using Vec = cohesive::Vec<Dim>;
    Vec lo = Vec::Zero(), hi = Vec::Ones(); // the box (m); particles must stay inside
    std::vector<cohesive::Wall<Dim>> walls; // sphere-wall contacts (side walls, distributor, top)
    Vec gravity = Vec::Zero();              // (m/s^2)
    double step = 1e-5;                     // dt (s)
    double skin = 1e-4;                     // Verlet skin (m)
    // Beds of fewer particles run on one thread: a parallel region costs more than their work
    // (and far more on a loaded machine, where OpenMP's waiting threads spin).
    std::int64_t parallel_threshold = 4096;
    // Every sort_every steps the particles are renumbered in the order of a grid of cells one
    // interaction distance wide (as LAMMPS's atom_modify sort), with a rebuild of the lists, so
    // that a pair's two particles lie near each other in memory however the bed has mixed
    // (0 = never). The schedule and the grid do not depend on the skin, so neither does a run.
    // Renumbering changes a particle's index, not its motion: ids() keeps the index it was
    // added with.
    int sort_every = 0;
    // Solid laws: necks grow at sphere-wall contacts too (a hot steel plate and steel shot),
    // with the wall law's necks (Kuczynski's sphere-plate geometry); false: only between
    // particles, as the thesis names them (Mikami 1998, 3.5.1, item 2).
    bool sintering_walls = false;
    // With sintering_walls: the holes in the walls, where no neck grows (a neck carried over
    // one still breaks when overloaded). A fluidized bed sets its plate's orifices.
    std::vector<WallOpening<Dim>> wall_openings;
};

// The box [lo, hi] with a wall on every face: x is the width, the last axis points up; the
// bottom face (wall distributor_wall<Dim>) is the distributor plate. A 2D bed's frictionless front
// and back walls only push along the axis the particles never move on, so they are left out.
template <int Dim>
std::vector<cohesive::Wall<Dim>> box_walls(const cohesive::Vec<Dim>& lo,
                                           const cohesive::Vec<Dim>& hi) {
    std::vector<cohesive::Wall<Dim>> walls;
    for (int d = 0; d < Dim; ++d) {
        cohesive::Wall<Dim> low, high;
        low.point = lo;
        low.normal = cohesive::Vec<Dim>::Unit(d);
        high.point = hi;
        high.normal = -cohesive::Vec<Dim>::Unit(d);
        walls.push_back(low);
        walls.push_back(high);
    }
    return walls;
}
// The index of box_walls' distributor plate (the low face of the vertical axis).
template <int Dim>
inline constexpr std::size_t distributor_wall = 2 * (Dim - 1);

template <int Dim, class Law>
class Engine {
public:
    using Vec = cohesive::Vec<Dim>;
    using Spin = cohesive::Spin<Dim>;
    using History = typename Law::template History<Dim>;
    using law_type = Law;
    using Units = cohesive::LiquidFilms::Units;
    static constexpr int dimension = Dim;
    static constexpr bool liquid = BridgeParts<Law>::liquid;
    static constexpr bool solid = BridgeParts<Law>::solid;

    Engine(Law particle_law, Law wall_law, EngineConfig<Dim> config)
        : particle_law_(std::move(particle_law)), wall_law_(std::move(wall_law)),
          config_(std::move(config)) {}

    // ---- set-up -------------------------------------------------------------------------
    // Adds a sphere at rest or moving; throws run_error if it lies outside the box.
    void add_particle(const Vec& position, const Vec& velocity, double radius, double density) {
        const std::size_t p = x_.size();
        check_inside(p, position, radius, Inside::whole);
        x_.push_back(position);
        v_.push_back(velocity);
        w_.push_back(cohesive::zero_spin<Dim>());
        r_.push_back(radius);
        const double m = cohesive::sphere_mass(radius, density);
        m_.push_back(m);
        inverse_inertia_.push_back(1.0 / cohesive::sphere_inertia(radius, m));
        f_.push_back(Vec::Zero());
        t_.push_back(cohesive::zero_spin<Dim>());
        external_.push_back(Vec::Zero());
        id_.push_back(static_cast<std::uint32_t>(p));
        if constexpr (liquid)
            films_.resize(x_.size());
        lists_valid_ = false;
    }

    // ---- the step -----------------------------------------------------------------------
    void step();

    // ---- what a coupling code reads and writes --------------------------------------------
    std::size_t size() const { return x_.size(); }
    std::span<const Vec> positions() const { return x_; }
    std::span<const Vec> velocities() const { return v_; }
    std::span<const Spin> spins() const { return w_; }
    std::span<const double> radii() const { return r_; }
    std::span<const double> masses() const { return m_; }
    // Each particle's index when it was added (EngineConfig::sort_every renumbers them).
    std::span<const std::uint32_t> ids() const { return id_; }
    // Contact forces on each particle at the end of the last step (N).
    std::span<const Vec> contact_forces() const { return f_; }
    // Added to each particle's force every step until overwritten (N): drag + pressure gradient.
    std::span<Vec> external_forces() { return external_; }

    double time() const { return time_; }
    std::int64_t steps() const { return steps_; }
    std::int64_t rebuilds() const { return rebuilds_; }
    double time_step() const { return config_.step; }
    const EngineConfig<Dim>& config() const { return config_; }
    const Law& particle_law() const { return particle_law_; }
    const Law& wall_law() const { return wall_law_; }
    // Restarts the clock (a settled bed becomes the t = 0 of the runs that start from it).
    void reset_clock() {
        time_ = 0.0;
        steps_ = 0;
    }
    void set_time_step(double dt) { config_.step = dt; }
    // From how many particles on the loops run on all threads (EngineConfig).
    void set_parallel_threshold(std::int64_t particles) { config_.parallel_threshold = particles; }
    void set_gravity(const Vec& g) { config_.gravity = g; }
    // EngineConfig::wall_openings; throws run_error for a wall it does not have or a width that
    // is not positive.
    void set_wall_openings(std::vector<WallOpening<Dim>> openings) {
        for (const auto& o : openings)
            if (o.wall >= config_.walls.size() || !(o.width > 0.0 && std::isfinite(o.width)))
                throw run_error("a wall opening needs one of the engine's walls and a finite "
                                "width > 0");
        config_.wall_openings = std::move(openings);
    }
    void set_velocity(std::size_t p, const Vec& v) { v_[p] = v; }

    // ---- contacts -----------------------------------------------------------------------
    // Pair slots of the neighbor list (interacting or within reach + skin).
    std::size_t pair_slots() const { return pair_key_.size(); }
    std::size_t wall_slots() const { return wall_key_.size(); }
    std::uint32_t pair_i(std::size_t k) const {
        return static_cast<std::uint32_t>(pair_key_[k] >> 32);
    }
    std::uint32_t pair_j(std::size_t k) const { return static_cast<std::uint32_t>(pair_key_[k]); }
    const History& pair_history(std::size_t k) const { return pair_history_[k]; }
    std::uint32_t wall_particle(std::size_t k) const {
        return static_cast<std::uint32_t>(wall_key_[k] >> 32);
    }
    std::uint32_t wall_index(std::size_t k) const {
        return static_cast<std::uint32_t>(wall_key_[k]);
    }
    const History& wall_history(std::size_t k) const { return wall_history_[k]; }
    // The force the slot put on its particle i in the last step (N).
    const Vec& pair_force(std::size_t k) const { return pair_out_[k].force; }
    const Vec& wall_force(std::size_t k) const { return wall_out_[k].force; }

    cohesive::Contact<Dim> pair_contact(std::size_t k) const {
        return contact_between(pair_i(k), pair_j(k));
    }
    cohesive::Contact<Dim> wall_contact(std::size_t k) const {
        return contact_with_wall(wall_particle(k), wall_index(k));
    }

    // Surfaces touching (gap < 0) per particle, particle-particle contacts only.
    std::vector<int> coordination() const {
        std::vector<int> z(size(), 0);
        for (std::size_t k = 0; k < pair_slots(); ++k) {
            const std::uint32_t i = pair_i(k), j = pair_j(k);
            const double reach = r_[i] + r_[j];
            if ((x_[j] - x_[i]).squaredNorm() < reach * reach) {
                ++z[i];
                ++z[j];
            }
        }
        return z;
    }

    double kinetic_energy() const {
        double e = 0.0;
        for (std::size_t p = 0; p < size(); ++p) {
            e += 0.5 * m_[p] * v_[p].squaredNorm();
            if constexpr (Dim == 2)
                e += 0.5 * w_[p] * w_[p] / inverse_inertia_[p];
            else
                e += 0.5 * w_[p].squaredNorm() / inverse_inertia_[p];
        }
        return e;
    }
    // Gravity's potential energy of the particles, -sum m g.x (J).
    double potential_energy() const;

    // ---- energy bookkeeping -------------------------------------------------------------
    // Books the energy balance (energy_balance.hpp) of the steps after the next one, whose end
    // is the balance's start. Every slot of the lists is booked, touching or not, so that the
    // energy a contact frees as it ends (a bridge's rupture, a neck's fracture) counts. Tracking
    // changes no bit of the run and costs a second evaluation of the contact law per slot. Not
    // saved in checkpoints: a restarted run balances from its restart.
    void track_energy() {
        tracking_ = true;
        baseline_due_ = true;
    }
    // The balance so far, ending at the present state.
    EnergyBalance energy_balance() const;

    // ---- bridges ------------------------------------------------------------------------
    // Live bridges (liquid) or bonds (solid), pair and wall slots; 0 for a dry law.
    std::size_t bridge_count() const {
        std::size_t n = 0;
        for (const History& h : pair_history_)
            n += bridged(h);
        for (const History& h : wall_history_)
            n += bridged(h);
        return n;
    }
    // Solid laws: the mean radius x of one neck over the bonded contacts, pair and wall slots
    // (m); 0 while none is bonded. Each contact holds the law's n equal necks (Mikami 1998,
    // 3.5.1, assumption 5).
    double mean_neck_radius() const requires solid {
        double sum = 0.0;
        std::size_t bonds = 0;
        for (const auto* slots : {&pair_history_, &wall_history_})
            for (const History& h : *slots) {
                const auto& neck = std::get<BridgeParts<Law>::solid_index>(h.parts);
                if (neck.bonded()) {
                    sum += neck.neck_radius;
                    ++bonds;
                }
            }
        return bonds ? sum / static_cast<double>(bonds) : 0.0;
    }
    // Live bridges per particle, a wall bridge counted for its particle.
    std::vector<int> bridges_per_particle() const {
        std::vector<int> b(size(), 0);
        for (std::size_t k = 0; k < pair_slots(); ++k)
            if (bridged(pair_history_[k])) {
                ++b[pair_i(k)];
                ++b[pair_j(k)];
            }
        for (std::size_t k = 0; k < wall_slots(); ++k)
            b[wall_particle(k)] += bridged(wall_history_[k]);
        return b;
    }

    // Liquid laws: every film gets n_k half-bridge drops of V^ r^3 / 2 (Mikami 1998, 3.4.1,
    // assumption 1), V^ the particle law's, in units of a quantum 2^-20 of the smallest drop.
    // Throws run_error while bridges are live (their liquid would be counted twice).
    void wet(int half_bridges) requires BridgeParts<Law>::liquid;
    // The particles' films (liquid not in bridges).
    const cohesive::LiquidFilms& films() const requires liquid { return films_; }
    // Particle liquid held by the live bridges (units).
    Units bridge_units() const requires BridgeParts<Law>::liquid;
    // Films plus bridges (units): what wet() gave, exactly, at every step.
    Units liquid_units() const requires liquid { return films_.total_units() + bridge_units(); }

    // Solid laws: necks grow at the temperature T (K) in the steps from the simulated time
    // from_time (s) on; T = 0 stops sintering (a bed settles without it, and Mikami 1998, 3.5.2
    // sinters only after the first 0.5 s of fluidization).
    void set_temperature(double temperature,
                         double from_time = 0.0) requires BridgeParts<Law>::solid;
    double temperature() const requires solid { return temperature_; }
    // The largest neck radius at each particle's contacts (m); 0 without a neck.
    std::vector<double> largest_neck_radius() const requires BridgeParts<Law>::solid;

    // The largest gap (m) the pair lists cover beyond touching (the skin aside).
    double reach() const { return reach_; }

    // Builds the lists and the forces of the present state (step() does it when needed).
    void start();

    // ---- state for checkpoints ----------------------------------------------------------
    // Everything the next step reads, so that a restart continues bit for bit. Archive is
    // called with each member in turn (state_io.hpp).
    // The layout of each part's contact history goes ahead of the histories, so that a file of
    // another layout is refused by naming the part; a liquid law adds the films (units per particle
    // and the quantum), a solid law the temperature.
    template <class Archive>
    void save(Archive& a) const;
    template <class Archive>
    void load(Archive& a);

private:
    // A loaded state's arrays fit together before anything indexes them: at least one particle
    // (a scene has one; the law's reach of no particle is NaN), every per-particle array as
    // long as the positions, a history per slot, the slots' keys strictly increasing, each
    // naming existing particles (a pair with i < j) or an existing wall, the positions the
    // lists were built at (the cell grid's input) inside the box, and radii whose cube is > 0.
    void check_loaded_arrays() const;
    template <class Archive>
    void check_history_layouts(Archive& a);

    struct NoFilms {};
    using Films = std::conditional_t<liquid, cohesive::LiquidFilms, NoFilms>;
    static Films dry_films() {
        if constexpr (liquid)
            return cohesive::LiquidFilms(0, 1.0); // holds nothing: no bridge forms
        else
            return NoFilms{};
    }

    // The largest gap (m) of a wall contact the law acts at: a sphere-wall bridge (rj = +inf)
    // reaches farther than a pair's.
    double wall_reach() const {
        return wall_law_.reach(largest_radius(), std::numeric_limits<double>::infinity());
    }

    // Inlined into the force loop like the core's sphere_sphere (core/inline.hpp): out of line
    // the Contact goes through memory and the law's unused work is not removed (-7 % measured).
    COHESIVE_HOT_INLINE cohesive::Contact<Dim> contact_between(std::uint32_t i,
                                                               std::uint32_t j) const {
        return cohesive::sphere_sphere<Dim>(x_[i], x_[j], v_[i], v_[j], w_[i], w_[j], r_[i], r_[j],
                                            m_[i], m_[j]);
    }
    COHESIVE_HOT_INLINE cohesive::Contact<Dim> contact_with_wall(std::uint32_t p,
                                                                 std::uint32_t wall) const {
        return cohesive::sphere_wall<Dim>(x_[p], v_[p], w_[p], r_[p], m_[p], config_.walls[wall]);
    }

    double largest_radius() const {
        return r_.empty() ? 0.0 : *std::max_element(r_.begin(), r_.end());
    }

    bool parallel() const {
        return static_cast<std::int64_t>(size()) >= config_.parallel_threshold;
    }

    static bool bridged(const History& h) {
        if constexpr (liquid)
            return std::get<BridgeParts<Law>::liquid_index>(h.parts).bridged();
        else if constexpr (solid)
            return std::get<BridgeParts<Law>::solid_index>(h.parts).bonded();
        else
            return false;
    }

    Vec acceleration(std::int64_t p) const {
        return (f_[p] + external_[p]) / m_[p] + config_.gravity;
    }

    // How far a particle may reach out of the box: one being set up, not at all; one already
    // running (a loaded bed), into a wall by up to the law's overlap guard; one that moved
    // during a run (a fast impact may press deeper), until its centre leaves the box.
    enum class Inside { whole, pressing, centre };
    bool inside(const Vec& x, double radius, Inside how) const {
        const double allowed = how == Inside::whole ? radius
                               : how == Inside::pressing
                                   ? radius * (1.0 - 2.0 * wall_law_.overlap_guard())
                                   : 0.0;
        bool in = std::isfinite(x.squaredNorm()) && std::isfinite(radius) && radius > 0.0;
        for (int d = 0; d < Dim && in; ++d)
            in = x[d] - allowed >= config_.lo[d] && x[d] + allowed <= config_.hi[d];
        return in;
    }
    void check_inside(std::size_t p, const Vec& x, double radius, Inside how) const {
        if (inside(x, radius, how))
            return;
        std::ostringstream m;
        m.precision(6);
        m << "particle " << id_of(p) << " at (";
        for (int d = 0; d < Dim; ++d)
            m << (d ? ", " : "") << x[d];
        m << ") m with radius " << radius << " m lies outside the box ";
        for (int d = 0; d < Dim; ++d)
            m << (d ? " x " : "") << "[" << config_.lo[d] << ", " << config_.hi[d] << "]";
        if (how == Inside::centre)
            m << " at step " << steps_ << " (t = " << time_ << " s): the step " << config_.step
              << " s may be too long for its speed, a force input too large, or the contact too "
                 "soft for the load";
        throw run_error(m.str());
    }

    // A runaway overlap: a sphere's centre inside its partner, where soft-sphere contact means
    // nothing (Mikami 1998, 3.3.2: it breaks down beyond ~10 % of d_p) and a bed has blown up.
    // Checked over the new lists once per rebuild; the first pair is reported.
    void check_overlaps() const;

    // A particle's number for messages: its index when added (one being added has none yet).
    std::size_t id_of(std::size_t p) const { return p < id_.size() ? id_[p] : p; }

    [[noreturn]] void fail_non_finite(std::int64_t p) const {
        std::ostringstream m;
        m.precision(6);
        m << "particle " << id_of(static_cast<std::size_t>(p))
          << " has a non-finite position or velocity at step " << steps_ << " (t = " << time_
          << " s): the step " << config_.step
          << " s is probably too long for the contact law, or a force input is NaN";
        throw run_error(m.str());
    }

    static std::uint64_t key(std::uint32_t a, std::uint32_t b) {
        return (static_cast<std::uint64_t>(a) << 32) | b;
    }
    // The threads' keys, each thread's sorted and the threads' ranges in order: all of them in
    // order.
    static std::vector<std::uint64_t> concatenated(std::vector<std::vector<std::uint64_t>> found) {
        std::vector<std::uint64_t> keys;
        for (auto& f : found) {
            keys.insert(keys.end(), f.begin(), f.end());
            f = {}; // freed before the merge allocates (peak memory)
        }
        return keys;
    }

    // New sorted keys; the histories of the keys both lists hold are carried over (the new
    // ones start empty). A liquid law's drop(key, history) is called first, serially and in
    // order, for each old key that is not held (its bridge ruptures: the films change). The
    // carrying over runs on all threads, into `spare`, the array swapped out at the last merge
    // (so that it is not zeroed whole on one thread).
    template <class Drop>
    void merge(std::vector<std::uint64_t> keys, std::vector<std::uint64_t>& old_keys,
               std::vector<History>& histories, std::vector<History>& spare, Drop&& drop);

    // New lists (after renumbering the particles first, if asked).
    void rebuild(bool renumber = false);
    // The reach of the lists about to be built (reach_, wall_reach_): the law's, or for a solid
    // law that of the largest bonds that can grow before the lists must be rebuilt.
    void size_reach();
    // Solid laws: whether a neck may outgrow what the lists reach for in this step.
    bool necks_outgrow_lists(const cohesive::SinteringStep& sintering) const;
    // The step's sintering conditions (Mikami 1998, 3.5.1), the same for the whole bed: a zero
    // temperature and growth unless a solid law is sintering at this time.
    cohesive::SinteringStep sintering_step() const;
    // Renumbers the particles in the order of cells of edge contact + reach (EngineConfig::
    // sort_every), with their slots, histories and films.
    void sort_along_cells();
    // Sorted keys of the pair and wall slots within the cutoff (contact + reach + skin) at x.
    std::vector<std::uint64_t> pairs_within_cutoff(std::span<const Vec> x) const;
    std::vector<std::uint64_t> walls_within_cutoff(std::span<const Vec> x) const;

    // Every slot's record is rewritten by the next force pass, so a record array that must grow
    // is freed before it is reallocated: a vector's own growth would hold the old and the new
    // array at once (12-24 MiB more peak memory at 150 000 particles). The headroom spares the
    // rebuilds of a bed whose slot count creeps up a reallocation each.
    template <class Record>
    static void resize_records(std::vector<Record>& records, std::size_t n) {
        if (n > records.capacity()) {
            records = {};
            records.reserve(n + n / 16);
        }
        records.resize(n);
    }
    void resize_slots() {
        resize_records(pair_out_, pair_key_.size());
        resize_records(wall_out_, wall_key_.size());
    }

    // CSR indices: each particle's pair slots as i (a contiguous range, the list is sorted by
    // i), as j (in increasing slot order), and its wall slots. Built on all threads: a
    // slugging bed rebuilds its lists every few steps.
    void rebuild_indices();
    // first[p] = the first of the sorted keys whose upper half (the particle) is >= p, for
    // p = 0..n: particle p's slots are [first[p], first[p + 1]).
    void first_slots(const std::vector<std::uint64_t>& keys, std::uint32_t n,
                     std::vector<std::uint32_t>& first) const;

    void compute_forces(const cohesive::SinteringStep& sintering);
    // One slot's force, torques and history (and a solid law's necks): the force loop's body,
    // flattened so that everything it calls is inlined (core/inline.hpp).
    COHESIVE_FLATTEN void pair_slot_force(std::int64_t k, double dt,
                                          const cohesive::SinteringStep& sintering);
    // The liquid laws' parallel pass over a slot: true if its bridge may form or rupture in
    // this step (a candidate, left for the serial pass); otherwise its force, from the same
    // loads of positions and history.
    COHESIVE_FLATTEN bool pair_force_unless_candidate(
        std::int64_t k, double dt,
        const cohesive::SinteringStep& sintering) requires BridgeParts<Law>::liquid;
    COHESIVE_FLATTEN void wall_slot_force(std::int64_t k, double dt,
                                          const cohesive::SinteringStep& sintering);
    // Liquid laws: every slot's force, with the bridges that form or rupture updated first,
    // serially in slot order (see the top).
    void forces_and_liquid_bridges(double dt, const cohesive::SinteringStep& sintering) requires
        BridgeParts<Law>::liquid;
    void clear_pair_slot(std::int64_t k) {
        pair_history_[k] = History{};
        pair_out_[k] = PairOut{};
    }
    void pair_interaction(std::int64_t k, std::uint32_t i, std::uint32_t j, double dt,
                          const cohesive::SinteringStep& sintering);
    // Loaded bridges: each history's look-up made again from its V^ (LiquidBridge::restore).
    void restore_bridges() requires BridgeParts<Law>::liquid;
    void restore_films(const std::vector<Units>& units,
                       double quantum) requires BridgeParts<Law>::liquid;

    void gather(std::int64_t p);

    // Energy tracking. The histories are copied before the force pass (a liquid law's
    // candidates again after their update); after it every slot's interaction is evaluated once
    // more from its copy, for its energies alone. The force pass itself never reads them, so
    // the compiler drops their arithmetic there (reading them in the pass cost every run 15 %
    // more instructions, tracked or not).
    struct SlotEnergy {
        double stored = 0.0, dissipated = 0.0; // (J)
    };
    void book_external_work(double dt);
    void book_slot_energies();
    void book_step_energy();

    Law particle_law_, wall_law_;
    EngineConfig<Dim> config_;

    // particles
    std::vector<Vec> x_, v_, f_, external_, x_reference_;
    std::vector<Spin> w_, t_;
    std::vector<double> r_, m_, inverse_inertia_;
    std::vector<std::uint32_t> id_;

    // contact slots, sorted by key = (i << 32) | j, and (particle << 32) | wall
    std::vector<std::uint64_t> pair_key_, wall_key_;
    std::vector<History> pair_history_, wall_history_;
    // The history arrays the last merge swapped out: the next merge fills them (merge()).
    std::vector<History> pair_spare_, wall_spare_;
    // What each slot put on its particles in the last step. One record per slot: the gather
    // reads a pair's force with i's or j's torque from one place (0.97x at 14 000 particles,
    // 1.05x at 150 000, where the reads by j miss the cache; docs/performance.md, "Engine design
    // choices, measured").
    struct PairOut {
        Vec force = Vec::Zero(); // on i; j gets -force
        Spin torque_i = cohesive::zero_spin<Dim>(), torque_j = cohesive::zero_spin<Dim>();
    };
    struct WallOut {
        Vec force = Vec::Zero();
        Spin torque = cohesive::zero_spin<Dim>();
    };
    std::vector<PairOut> pair_out_;
    std::vector<WallOut> wall_out_;
    std::vector<std::uint32_t> pair_first_, j_first_, j_slots_, wall_first_;
    // The threads' shares of the pair slots in the force pass and of the particles in the
    // gather, timed and moved so that they take equal times (balanced_ranges.hpp).
    BalancedRanges pair_ranges_, gather_ranges_;
    // Liquid laws: per thread, the pair and wall slots whose bridge may form or rupture this step
    // (the top bit flags a candidate whose films are empty: forces_and_liquid_bridges).
    std::vector<std::vector<std::uint32_t>> pair_candidates_, wall_candidates_;

    [[no_unique_address]] Films films_ = dry_films();
    double temperature_ = 0.0;    // solid laws: 0 = not sintering
    double sintering_from_ = 0.0; // (s) of simulated time

    double time_ = 0.0, reach_ = 0.0, wall_reach_ = 0.0;
    std::int64_t steps_ = 0, rebuilds_ = 0;
    bool lists_valid_ = false;

    // Solid laws: the lists reach only as far as the bonds that can exist before they are
    // rebuilt (SolidBridge::neck_radius_bound from the necks at the last rebuild and the growth
    // since), not as far as a full-grown neck could stretch (0.79 d for a smooth 200 um shot).
    struct NeckLimits {
        double radius = 0.0;                       // largest particle radius then (m)
        double pair_built = 0.0, wall_built = 0.0; // largest necks at the last rebuild (m)
        double pair = 0.0, wall = 0.0;             // the necks the lists reach for (m)
        double growth_time = 0.0;                  // sum of C(T) dt since the last rebuild
    };
    NeckLimits necks_;

    bool tracking_ = false, baseline_due_ = false;
    std::vector<History> pair_before_, wall_before_; // histories before this step's pass
    std::vector<SlotEnergy> pair_energy_, wall_energy_;
    SlotEnergy step_energy_;          // the slots' sums in this step (J)
    double dropped_dissipated_ = 0.0; // by the slots a rebuild dropped in this step (J)
    EnergyBalance balance_;
};

} // namespace safire

// The members defined out of the class, by job (see the top). Out of the class, the inner loops
// are compiled once per law, where engine_instances.hpp instantiates the engines; the members
// marked inline there are those any caller may compile. Each header includes this one first.
#include "engine_energy.hpp"
#include "engine_forces.hpp"
#include "engine_liquid.hpp"
#include "engine_neighbors.hpp"
#include "engine_sintering.hpp"
#include "engine_state.hpp"
