#pragma once
// The exact solver (laplace_young.hpp) as a LiquidBridgeForceModel: every call solves the
// bridge (milliseconds), so it is the reference of the other models, not a model for a DEM
// loop (use TabulatedExact there). Outside the solver's domain (laplace_young.hpp: e.g. the
// wall's largest V^ beyond 70 deg) it throws invalid_parameter.

#include <cohesive/bridge/liquid/force_model.hpp>
#include <cohesive/bridge/liquid/laplace_young.hpp>

#include <numbers>

namespace cohesive {

class LaplaceYoungModel {
public:
    static constexpr const char* name() { return "exact"; }
    // Where it has been checked (tests/bridge/liquid_models); the solver itself refuses the
    // bridges it cannot represent.
    static ValidityRange validity() { return {1e-9, 0.1, 0.0, 0.5 * std::numbers::pi}; }
    static Extrapolation extrapolation() { return Extrapolation::forbid; }

    double force_hat(BridgeGeometry g, double volume_hat, double contact_angle,
                     double gap_hat) const {
        return LaplaceYoungSolver(g, volume_hat, contact_angle).at_gap(gap_hat).force_hat;
    }
    double rupture_gap_hat(BridgeGeometry g, double volume_hat, double contact_angle) const {
        return LaplaceYoungSolver(g, volume_hat, contact_angle).rupture_gap_hat();
    }
};

} // namespace cohesive
