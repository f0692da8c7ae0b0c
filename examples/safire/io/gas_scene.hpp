#pragma once
// The [gas] table of a safire scene, validated: the gas, its grid, the plate's inflow, the
// drag closure, the solver's settings and the u_mf experiment's schedule. Every key is checked
// (scene_error names the key, the value and what is allowed) and unknown keys are rejected.
//
//   [gas]
//   cells = [41, 105]            # per axis (Mikami 1998, Table 3.1)
//   density = 1.15               # kg/m^3
//   viscosity = 1.75e-5          # Pa s
//   drag = "ergun_wen_yu"        # or "di_felice"
//   inlet = "nozzles"            # or "distributor" (porous plate, uniform)
//   superficial_velocity = 1.2   # m/s, bed average, through the inlet
//   nozzle_count = 6             # evenly spaced (per horizontal axis in 3D)
//   nozzle_width = 3.7e-3        # m
//   background_velocity = 0.0    # m/s through the porous plate besides the nozzles
//   nozzle_placement = "even"    # or "cells": each evenly spaced centre moved to the centre of
//                                # the bottom cell it falls in, so that a nozzle one cell wide
//                                # feeds one cell (the thesis' nozzles are cell flags, 3.2.3)
//   step_ratio = 10              # particle steps per gas step
//   coupling = "sequential"      # or "lagged": the gas steps beside the particles, which take
//                                # the forces of the gas step before (fluidized_bed.hpp)
//   start_up_time = 0.0          # s: u0 rises linearly from zero over it (run and umf)
//   [gas.pulse]                  # optional: a jet through the centre for single bubbles
//   velocity = 10.0, period = 0.5, duration = 0.1, width = 3.7e-3
//   [gas.umf]                    # `safire umf`: u0 held, then decreased linearly to zero
//   start_velocity = 1.2, hold = 0.5, ramp = 13.0
//   [gas.averages]               # `safire run`: time averages per cell (time_averages.hpp)
//   from = 0.5, every = 1        # s of the run; gas steps between samples

#include "../dem/errors.hpp"
#include "../gas/inflow.hpp"
#include "../gas/simple_solver.hpp"
#include "../gas/time_averages.hpp"
#include "scene.hpp"

#include <array>
#include <cmath>
#include <string>

namespace safire::gas {

enum class DragKind { ergun_wen_yu, di_felice };
enum class CouplingOrder { sequential, lagged };

struct GasScene {
    std::array<int, 3> cells{1, 1, 1}; // per axis, first `dimension` used
    double depth = 0.0;                // 2D: thickness of the bed (m), default d_p
    GasProperties gas{1.15, 1.75e-5};
    DragKind drag = DragKind::ergun_wen_yu;
    bool nozzles = false; // inlet through nozzles (else the porous plate)
    double superficial_velocity = 0.0;
    int nozzle_count = 0;
    double nozzle_width = 0.0;
    double background_velocity = 0.0;
    bool nozzles_on_cells = false; // nozzle_placement = "cells"
    double pulse_velocity = 0.0, pulse_period = 0.0, pulse_duration = 0.0, pulse_width = 0.0;
    bool pulse = false;
    int step_ratio = 10;
    CouplingOrder coupling = CouplingOrder::sequential;
    double start_up_time = 0.0;
    double min_voidage = 0.25;
    SimpleSettings solver{};
    double umf_start_velocity = 0.0, umf_hold = 0.0, umf_ramp = 0.0;
    bool umf = false;
    AverageSettings averages{}; // [gas.averages]; off when absent

    // The plate's inflow, with the inlet velocity following `inlet` (m/s against time).
    template <int Dim>
    InflowPlan<Dim> inflow_plan(const Scene& s, const VelocitySchedule& inlet) const;
    // The inlet's velocity for `safire run` (u0 held) and `safire umf` (held, then decreased),
    // both after the start-up rise.
    VelocitySchedule run_schedule() const {
        return {superficial_velocity, 0.0, 0.0, start_up_time};
    }
    VelocitySchedule umf_schedule() const {
        return {umf_start_velocity, umf_hold, umf_ramp, start_up_time};
    }
    template <int Dim>
    StaggeredGrid<Dim> grid(const Scene& s) const;
};

// Reads scene.gas; throws scene_error if it is missing or wrong.
GasScene read_gas_scene(const Scene& scene);

template <int Dim>
StaggeredGrid<Dim> GasScene::grid(const Scene& s) const {
    typename StaggeredGrid<Dim>::Index n{};
    typename StaggeredGrid<Dim>::Lengths extent{}, origin{};
    for (int a = 0; a < Dim; ++a)
        n[a] = cells[static_cast<std::size_t>(a)];
    extent[0] = s.width;
    if constexpr (Dim == 3)
        extent[1] = s.depth;
    extent[Dim - 1] = s.height;
    return StaggeredGrid<Dim>(n, extent, origin, depth > 0.0 ? depth : s.diameter);
}

template <int Dim>
InflowPlan<Dim> GasScene::inflow_plan(const Scene& s, const VelocitySchedule& inlet) const {
    InflowPlan<Dim> plan;
    plan.distributor.initial = background_velocity;
    const std::array<double, 2> span{s.width, s.depth};
    if (nozzles) {
        plan.nozzle_superficial = inlet;
        const int per_axis = nozzle_count;
        const int total = Dim == 2 ? per_axis : per_axis * per_axis;
        for (int k = 0; k < total; ++k) {
            Opening<Dim> o;
            o.width = nozzle_width;
            o.center[0] = (k % per_axis + 0.5) * span[0] / per_axis;
            if constexpr (Dim == 3)
                o.center[1] = (k / per_axis + 0.5) * span[1] / per_axis;
            if (nozzles_on_cells)
                for (std::size_t a = 0; a + 1 < Dim; ++a) {
                    const double dx = span[a] / cells[a];
                    o.center[a] = (std::floor(o.center[a] / dx) + 0.5) * dx;
                }
            plan.nozzles.push_back(o);
        }
    } else {
        plan.distributor = inlet; // background_velocity is for nozzle beds only
    }
    if (pulse) {
        Opening<Dim> o;
        o.width = pulse_width;
        for (int a = 0; a < Dim - 1; ++a)
            o.center[static_cast<std::size_t>(a)] = 0.5 * span[static_cast<std::size_t>(a)];
        plan.pulse.push_back(o);
        plan.pulse_velocity = pulse_velocity;
        plan.pulse_period = pulse_period;
        plan.pulse_duration = pulse_duration;
    }
    return plan;
}

} // namespace safire::gas
