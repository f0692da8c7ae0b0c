#pragma once
// Gas entering through the bottom plate (Mikami 1998, 3.2.3, boundary conditions 2-3): a porous
// distributor (uniform inflow), nozzles of a given opening (the thesis' 6-nozzle and
// single-nozzle beds: Table 3.1, openings one cell wide), and a periodic pulse through a nozzle
// that injects single bubbles (Fig. 3.4: "an additional gas was injected through the nozzle").
// What the plate delivers is written as the superficial velocity (volume flux per area, m/s)
// through each bottom face of the gas grid.

#include "grid.hpp"

#include <cohesive/core/errors.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace safire::gas {

// A superficial velocity held at `initial` (m/s) until `hold_time` (s), then, if `ramp_time` is
// positive, decreased linearly to zero over `ramp_time`: the thesis' u_mf experiment ("u0 was
// decreased gradually from 1.2 m/s to zero in about 13 s", 3.3.1). If `rise_time` is positive,
// the velocity first rises linearly from zero to `initial` over it (s, inside the hold), so a
// packed bed is not struck by the full flow at once.
struct VelocitySchedule {
    double initial = 0.0;
    double hold_time = 0.0;
    double ramp_time = 0.0;
    double rise_time = 0.0;

    double at(double t) const {
        if (t < rise_time)
            return initial * std::max(0.0, t / rise_time);
        if (ramp_time <= 0.0 || t <= hold_time)
            return initial;
        return initial * std::max(0.0, 1.0 - (t - hold_time) / ramp_time);
    }
};

// A square (3D) or slot (2D) opening in the plate, centred at `center` on the horizontal axes.
template <int Dim>
struct Opening {
    std::array<double, Dim - 1> center{};
    double width = 0.0;
};

template <int Dim>
struct InflowPlan {
    // Through the whole plate (porous distributor), superficial (m/s).
    VelocitySchedule distributor{};
    // Through the nozzles: the bed-average superficial velocity they carry together (m/s), so
    // each opening's own velocity is this times plate area over total opening area.
    VelocitySchedule nozzle_superficial{};
    std::vector<Opening<Dim>> nozzles{};
    // A jet of `pulse_velocity` (m/s, the velocity in the opening) for `pulse_duration` (s) at
    // the start of every `pulse_period` (s), through the `pulse` openings.
    std::vector<Opening<Dim>> pulse{};
    double pulse_velocity = 0.0;
    double pulse_period = 0.0;
    double pulse_duration = 0.0;
};

namespace detail {
// Fraction of bottom face `f` of `grid` covered by `o` (area overlap / face area).
template <int Dim>
double covered_fraction(const StaggeredGrid<Dim>& grid, const typename StaggeredGrid<Dim>::Index& f,
                        const Opening<Dim>& o) {
    double fraction = 1.0;
    for (int a = 0; a < Dim - 1; ++a) {
        const double lo = grid.face_position(a, f[a]);
        const double hi = lo + grid.spacing(a);
        const double olo = o.center[a] - 0.5 * o.width;
        const double ohi = o.center[a] + 0.5 * o.width;
        fraction *= std::max(0.0, std::min(hi, ohi) - std::max(lo, olo)) / grid.spacing(a);
    }
    return fraction;
}

template <int Dim>
double open_area(const StaggeredGrid<Dim>& grid, const std::vector<Opening<Dim>>& openings) {
    double area = 0.0;
    const int v = StaggeredGrid<Dim>::vertical;
    for (std::size_t id = 0; id < grid.face_count(v); ++id) {
        const auto f = grid.face_index(v, id);
        if (f[v] != 0)
            continue;
        for (const auto& o : openings)
            area += covered_fraction(grid, f, o) * grid.face_area(v);
    }
    return area;
}
} // namespace detail

// Throws invalid_parameter for openings outside the plate, overlapping nothing, or a pulse
// without period.
template <int Dim>
void validate(const InflowPlan<Dim>& plan, const StaggeredGrid<Dim>& grid) {
    for (const auto* list : {&plan.nozzles, &plan.pulse})
        for (const auto& o : *list) {
            cohesive::require_positive("gas nozzle opening", o.width);
            for (int a = 0; a < Dim - 1; ++a)
                cohesive::require_in_closed("gas nozzle centre", o.center[a], grid.origin(a),
                                            grid.origin(a) + grid.extent(a));
        }
    if (!plan.nozzles.empty() && !(detail::open_area(grid, plan.nozzles) > 0.0))
        throw cohesive::invalid_parameter("gas nozzle open area", 0.0, "> 0");
    if (!plan.pulse.empty()) {
        cohesive::require_positive("gas.pulse.period", plan.pulse_period);
        cohesive::require_in_left_open("gas.pulse.duration", plan.pulse_duration, 0.0,
                                       plan.pulse_period);
        cohesive::require_non_negative("gas.pulse.velocity", plan.pulse_velocity);
    }
}

// Superficial velocity (m/s) through each bottom face at time t, written into `flux`, indexed
// like the bottom faces (the faces normal to the vertical with index 0, in grid order).
template <int Dim>
class Inflow {
public:
    Inflow(const StaggeredGrid<Dim>& grid, InflowPlan<Dim> plan)
        : grid_(grid), plan_(std::move(plan)) {
        validate(plan_, grid_);
        const int v = StaggeredGrid<Dim>::vertical;
        const double plate = grid_.cross_section();
        const double nozzle_area = detail::open_area(grid_, plan_.nozzles);
        for (std::size_t id = 0; id < grid_.face_count(v); ++id) {
            const auto f = grid_.face_index(v, id);
            if (f[v] != 0)
                continue;
            double nozzle = 0.0, pulse = 0.0;
            for (const auto& o : plan_.nozzles)
                nozzle += detail::covered_fraction(grid_, f, o);
            for (const auto& o : plan_.pulse)
                pulse += detail::covered_fraction(grid_, f, o);
            faces_.push_back(id);
            nozzle_weight_.push_back(nozzle_area > 0.0 ? std::min(nozzle, 1.0) * plate / nozzle_area
                                                       : 0.0);
            pulse_weight_.push_back(std::min(pulse, 1.0));
        }
    }

    // Ids of the bottom faces (in the grid's face numbering for the vertical axis).
    const std::vector<std::size_t>& faces() const { return faces_; }

    void fill(double t, std::vector<double>& flux) const {
        flux.resize(faces_.size());
        const double uniform = plan_.distributor.at(t);
        const double nozzle = plan_.nozzles.empty() ? 0.0 : plan_.nozzle_superficial.at(t);
        const bool pulsing =
            !plan_.pulse.empty() && std::fmod(t, plan_.pulse_period) < plan_.pulse_duration;
        for (std::size_t k = 0; k < faces_.size(); ++k)
            flux[k] = uniform + nozzle * nozzle_weight_[k] +
                      (pulsing ? plan_.pulse_velocity * pulse_weight_[k] : 0.0);
    }

    // Bed-average superficial velocity at time t (m/s): total inflow / plate area.
    double superficial_velocity(double t) const {
        std::vector<double> flux;
        fill(t, flux);
        double sum = 0.0;
        for (double q : flux)
            sum += q;
        return sum / static_cast<double>(flux.size());
    }

    const InflowPlan<Dim>& plan() const { return plan_; }

private:
    StaggeredGrid<Dim> grid_;
    InflowPlan<Dim> plan_;
    std::vector<std::size_t> faces_;
    std::vector<double> nozzle_weight_;
    std::vector<double> pulse_weight_;
};

} // namespace safire::gas
