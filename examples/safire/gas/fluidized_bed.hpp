#pragma once
// A CFD-DEM fluidized bed: the particle engine and the gas coupled two ways (Mikami 1998,
// Fig. 3.2: voidage, drag, gas, particle motion). Every step_ratio particle steps the gas takes
// one step of step_ratio * dt from the particles' state, and the fluid forces act on the
// particles, unchanged, during the next step_ratio particle steps. Records the bed pressure
// drop at every gas step and, when asked, the time averages per cell (time_averages.hpp) of
// the cell fields each gas step starts from. Two orders (GasScene::coupling):
//   - sequential (the thesis'): the gas steps first, the particles then take the forces of the
//     gas it leaves;
//   - lagged: the particles take the forces of the gas as the step before left it (its drag
//     evaluated with their own velocities now), so the new gas step needs nothing from them and
//     runs on a second thread while they move; they get both threads once it is done. The gas
//     answers the particles one gas step later: an explicit coupling error of the same order,
//     step_ratio * dt, as holding the forces over the step already is (docs/validation.md,
//     "Step ratio and coupling order", compares the orders). The results do not depend on the
//     thread count.

#include "../dem/engine.hpp"
#include "../io/gas_scene.hpp"
#include "../io/scene.hpp"
#include "coupling.hpp"
#include "time_averages.hpp"

#include <cohesive/fluidization/drag_di_felice.hpp>
#include <cohesive/fluidization/drag_ergun_wen_yu.hpp>

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <utility>
#include <vector>

namespace safire::gas {

// Calls f(closure) with the scene's drag closure (chosen once: the loops inside are static).
template <class F>
decltype(auto) with_drag(const GasScene& g, F&& f) {
    const cohesive::fluidization::Gas gas{g.gas.density, g.gas.viscosity};
    if (g.drag == DragKind::di_felice)
        return f(cohesive::fluidization::DiFeliceDrag(gas));
    return f(cohesive::fluidization::ErgunWenYuDrag(gas));
}

struct PressureSample {
    double time;                 // (s)
    double superficial_velocity; // u0 through the plate (m/s)
    double pressure_drop;        // (Pa)
};

// Bed weight less buoyancy per plate area (Pa): what a fluidized bed's pressure drop carries.
template <class E>
double bed_weight_per_area(const E& engine, double gas_density, double gravity, double plate_area) {
    double w = 0.0;
    const auto m = engine.masses();
    const auto r = engine.radii();
    for (std::size_t p = 0; p < engine.size(); ++p)
        w += m[p] - gas_density * cohesive::sphere_volume(r[p]);
    return w * gravity / plate_area;
}

// The plate's orifices (its nozzles and pulse openings) as openings of the engine's distributor
// wall (box_walls): a sintering plate grows no neck over them (EngineConfig::wall_openings).
template <int Dim>
std::vector<WallOpening<Dim>> plate_openings(const InflowPlan<Dim>& plan,
                                             const cohesive::Wall<Dim>& plate) {
    std::vector<WallOpening<Dim>> openings;
    for (const auto* list : {&plan.nozzles, &plan.pulse})
        for (const auto& o : *list) {
            WallOpening<Dim> hole{distributor_wall<Dim>, plate.point, o.width};
            for (int a = 0; a < Dim - 1; ++a)
                hole.center[a] = o.center[static_cast<std::size_t>(a)];
            openings.push_back(hole);
        }
    return openings;
}

template <class E, class Drag>
class FluidizedBed {
public:
    static constexpr int Dim = E::dimension;
    using clock = std::chrono::steady_clock;

    // `inlet`: the superficial velocity through the scene's inlet against time; `averages`:
    // the time averages to take (none by default).
    FluidizedBed(E& engine, const Scene& scene, const GasScene& g, const VelocitySchedule& inlet,
                 Drag drag, AverageSettings averages = {})
        : engine_(engine), step_ratio_(g.step_ratio), order_(g.coupling),
          coupling_(SimpleSolver<Dim>(g.grid<Dim>(scene), g.gas, g.solver),
                    Inflow<Dim>(g.grid<Dim>(scene), g.inflow_plan<Dim>(scene, inlet)),
                    std::move(drag), CouplingSettings{g.min_voidage, scene.gravity}),
          averages_(averages, coupling_.grid().cell_count()) {
        coupling_.check_particles(engine_.radii());
        engine_.set_wall_openings(plate_openings<Dim>(
            coupling_.inflow().plan(), engine_.config().walls.at(distributor_wall<Dim>)));
    }

    // One gas step and step_ratio particle steps.
    StepReport step() {
        const double dt_gas = step_ratio_ * engine_.time_step();
        const double t_start = engine_.time(), t_end = t_start + dt_gas;
        // A lagged bed's first step has no gas before it to take forces from.
        const StepReport r = order_ == CouplingOrder::lagged && !samples_.empty()
                                 ? lagged_step(t_end, dt_gas)
                                 : sequential_step(t_end, dt_gas);
        if (!r.converged)
            ++unconverged_;
        iterations_ += r.iterations;
        max_residual_ = std::max(max_residual_, r.mass_residual);
        samples_.push_back({engine_.time(), coupling_.inflow().superficial_velocity(engine_.time()),
                            coupling_.solver().pressure_drop()});
        // The cell fields of the step's prepare(), from the particles at t_start.
        averages_.offer(t_start, 0.5 * engine_.time_step(), coupling_);
        return r;
    }

    void advance_to(double t_end) {
        while (engine_.time() < t_end - 0.5 * engine_.time_step())
            step();
    }

    const std::vector<PressureSample>& samples() const { return samples_; }
    const GasCoupling<Dim, Drag>& coupling() const { return coupling_; }
    const TimeAverages<Dim>& averages() const { return averages_; }
    E& engine() { return engine_; }
    const E& engine() const { return engine_; }
    // Wall time of the gas steps (s); a lagged bed's run beside the particles.
    double gas_seconds() const { return gas_seconds_; }
    long unconverged_steps() const { return unconverged_; }
    double mean_iterations() const {
        return samples_.empty() ? 0.0 : static_cast<double>(iterations_) / samples_.size();
    }
    double max_mass_residual() const { return max_residual_; }

    // The gas, the pressure record and the time averages' sums, for a checkpoint between two
    // step()s (the engine's state is saved apart). The wall time of the gas is not saved: it
    // is this process's.
    template <class Archive>
    void save(Archive& a) const {
        coupling_.solver().save(a);
        a(samples_, unconverged_, iterations_, max_residual_);
        averages_.save(a);
    }
    // Returns false, with the bed unchanged, if the archive's gas is of another grid; throws
    // run_error if its averages are not the ones this bed takes.
    template <class Archive>
    bool load(Archive& a) {
        if (!coupling_.solver().load(a))
            return false;
        a(samples_, unconverged_, iterations_, max_residual_);
        averages_.load(a);
        return true;
    }
    double weight_per_area() const {
        return bed_weight_per_area(engine_, coupling_.solver().gas().density, scene_gravity(),
                                   coupling_.grid().cross_section());
    }

private:
    StepReport sequential_step(double t_end, double dt_gas) {
        const auto t0 = clock::now();
        const StepReport r =
            coupling_.step(engine_.positions(), engine_.velocities(), engine_.radii(), t_end,
                           dt_gas, engine_.external_forces());
        const auto t1 = clock::now();
        for (int s = 0; s < step_ratio_; ++s)
            engine_.step();
        gas_seconds_ += std::chrono::duration<double>(t1 - t0).count();
        return r;
    }

    // The last thread of a team of two solves the gas while the first steps the particles on
    // its own (the parallel regions either opens inside get one thread); the remaining steps
    // get both. On one thread the gas simply goes first. Either way the particles never read
    // the gas being solved, so the result is the same. An error thrown on either thread (a gas
    // input out of range, a particle's state gone non-finite) is thrown on once both are done.
    StepReport lagged_step(double t_end, double dt_gas) {
        coupling_.prepare(engine_.positions(), engine_.velocities(), engine_.radii(), t_end);
        coupling_.particle_forces(engine_.velocities(), engine_.radii(), engine_.external_forces());
        StepReport r;
        double gas_seconds = 0.0;
        std::atomic<bool> gas_done{false};
        std::exception_ptr gas_error, particle_error;
        int done = 0;
        // Two threads at most, and one if the caller asked for one (a num_threads clause
        // would override omp_set_num_threads).
#pragma omp parallel num_threads(std::min(2, omp_get_max_threads()))
        {
            omp_set_num_threads(1);
            if (omp_get_thread_num() == omp_get_num_threads() - 1) {
                const auto g0 = clock::now();
                try {
                    r = coupling_.solve(dt_gas);
                } catch (...) {
                    gas_error = std::current_exception();
                }
                gas_seconds = std::chrono::duration<double>(clock::now() - g0).count();
                gas_done.store(true, std::memory_order_release);
            }
            if (omp_get_num_threads() > 1 && omp_get_thread_num() == 0) {
                try {
                    while (done < step_ratio_ && !gas_done.load(std::memory_order_acquire)) {
                        engine_.step();
                        ++done;
                    }
                } catch (...) {
                    particle_error = std::current_exception();
                }
            }
        }
        for (const auto& error : {gas_error, particle_error})
            if (error)
                std::rethrow_exception(error);
        for (; done < step_ratio_; ++done)
            engine_.step();
        gas_seconds_ += gas_seconds;
        return r;
    }

    double scene_gravity() const {
        return -engine_.config().gravity[Dim - 1];
    }

    E& engine_;
    int step_ratio_;
    CouplingOrder order_;
    GasCoupling<Dim, Drag> coupling_;
    TimeAverages<Dim> averages_;
    std::vector<PressureSample> samples_;
    double gas_seconds_ = 0.0, max_residual_ = 0.0;
    long unconverged_ = 0, iterations_ = 0;
};

// Mean and RMS fluctuation of the pressure drop over samples with time in [t0, t1].
struct PressureStatistics {
    double mean = 0.0, rms = 0.0;
    long count = 0;
};
inline PressureStatistics pressure_statistics(const std::vector<PressureSample>& s, double t0,
                                              double t1) {
    PressureStatistics st;
    double sum = 0.0, sum2 = 0.0;
    for (const auto& x : s)
        if (x.time >= t0 && x.time <= t1) {
            sum += x.pressure_drop;
            sum2 += x.pressure_drop * x.pressure_drop;
            ++st.count;
        }
    if (st.count > 0) {
        st.mean = sum / st.count;
        st.rms = std::sqrt(std::max(0.0, sum2 / st.count - st.mean * st.mean));
    }
    return st;
}

} // namespace safire::gas
