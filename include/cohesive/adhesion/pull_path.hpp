#pragma once
// The energy bookkeeping the adhesion parts share: the work done against a pull along the gaps
// a contact visits, trapezoidal in the gap. That is the work velocity-Verlet's kicks do, to
// second order in the step, also across a step where the pull jumps (a JKR contact snaps in
// at zero overlap and tears at delta_c, a DMT contact starts and stops pulling at zero
// overlap): the kinetic energy plus this stored energy is then conserved as the integrator
// conserves a smooth potential. When the pull has fallen to zero the path's work is released
// as dissipated energy and the path starts anew: for JKR it is the tear-off work U_c, for a
// conservative pull (DMT) what the two jumps' steps leave, of order F_c v dt.

#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/interaction.hpp>

namespace cohesive {

struct PullPath {
    double stored_energy = 0.0; // work done against the pull since it started (J)
    double last_gap = 0.0;      // gap (m) and pull (N) at the last evaluation
    double last_pull = 0.0;

    static constexpr auto fields() {
        return std::tuple{field("stored_energy", &PullPath::stored_energy),
                          field("last_gap", &PullPath::last_gap),
                          field("last_pull", &PullPath::last_pull)};
    }

    // Whether the pull acted at the last evaluation.
    bool pulling() const { return last_pull > 0.0; }

    // Moves to `gap`, where the pull (> 0 draws the surfaces together) is `pull`.
    CohesionResponse advance(double gap, double pull) {
        stored_energy += 0.5 * (last_pull + pull) * (gap - last_gap);
        last_gap = gap;
        last_pull = pull;
        CohesionResponse r;
        r.elastic_pull = pull;
        if (pull > 0.0) {
            r.stored_energy = stored_energy;
        } else {
            r.dissipated_energy = stored_energy;
            stored_energy = 0.0;
        }
        return r;
    }
};

} // namespace cohesive
