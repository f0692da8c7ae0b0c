#pragma once
// The energy balance of a run of the engine (Engine::track_energy): the bed's mechanical energy
// at the start and at the end of the balanced steps, the work the external forces did on it and
// what its contacts dissipated, as the contact law books them (ContactLaw::interact's
// stored_energy and dissipated_energy: damping, friction, a bridge's rupture, a neck's fracture).
//
//   E = kinetic (translation and rotation) + gravity's potential (-sum m g.x) + stored in the
//       contacts (springs, bridges, necks);
//   E_end - E_start = W_external - D + residual.
//
// The external work is exact for the integrator (the force is held over the step, the particle
// moves dt v_half). The residual is what the bookkeeping leaves unexplained: the velocity
// Verlet scheme's error in the contact work (the law books the work of the step's end force,
// the scheme applies the mean of two), which vanishes as the step shrinks; or a defect.

#include <cstdint>

namespace safire {

struct EnergyBalance {
    std::int64_t steps = 0; // steps balanced
    double kinetic_at_start = 0.0, potential_at_start = 0.0, stored_at_start = 0.0; // (J)
    double kinetic = 0.0, potential = 0.0, stored = 0.0;                            // (J)
    double external_work = 0.0; // work of the external forces on the particles (J)
    double dissipated = 0.0;    // by the contacts, pair and wall (J)

    double mechanical_at_start() const {
        return kinetic_at_start + potential_at_start + stored_at_start;
    }
    double mechanical() const { return kinetic + potential + stored; }
    // E_end - E_start - W_external + D (J): zero for a bookkeeping that closes exactly.
    double residual() const {
        return mechanical() - mechanical_at_start() - external_work + dissipated;
    }
};

} // namespace safire
