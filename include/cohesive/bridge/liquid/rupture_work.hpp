#pragma once
// The work a static liquid bridge does against its two particles as they are pulled from
// contact to rupture, in the thesis' dimensionless variables (Mikami 1998, 2.2):
//   W = integral_0^{h_c} F dh,  W^ = W / (pi R^2 gamma) = integral_0^{h_c^} F^ dh^.
// It is the kinetic energy of relative motion a bridged pair loses before it escapes (the
// contact law reports the same as dissipated when its bridge ruptures: tests/bridge/liquid/
// energy.cpp), so a collision that rebounds with less stays bridged: the capture criterion
// of wet agglomeration. Two bridges of equal contact force can differ in it through their
// rupture gaps (a larger contact angle weakens the force but stretches the bridge further).

#include <cohesive/bridge/liquid/force_model.hpp>
#include <cohesive/core/errors.hpp>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <concepts>

namespace cohesive {

// W^ of the force curve force_hat(h^) of a bridge that ruptures at h_c^ (adaptive
// Gauss-Kronrod, relative tolerance `tolerance`). A bridge ruptures at the fold of its family,
// where F^ - F^(h_c^) ~ sqrt(h_c^ - h^): integrated in u = sqrt(h_c^ - h^),
//   W^ = integral_0^{sqrt(h_c^)} 2 u F^(h_c^ - u^2) du,
// whose integrand is smooth, instead of subdividing towards the fold's infinite slope.
template <std::invocable<double> ForceHat>
double rupture_work_hat(const ForceHat& force_hat, double rupture_gap_hat,
                        double tolerance = 1e-10) {
    require_non_negative("rupture_gap_hat", rupture_gap_hat);
    require_positive("tolerance", tolerance);
    if (rupture_gap_hat == 0.0)
        return 0.0;
    return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
        [&](double u) { return 2.0 * u * force_hat(rupture_gap_hat - u * u); }, 0.0,
        std::sqrt(rupture_gap_hat), 15, tolerance);
}

// W^ of a model's bridge of volume V^ and contact angle theta (rad).
template <LiquidBridgeForceModel M>
double rupture_work_hat(const M& model, BridgeGeometry g, double volume_hat, double contact_angle,
                        double tolerance = 1e-10) {
    return rupture_work_hat(
        [&](double h) { return model.force_hat(g, volume_hat, contact_angle, h); },
        model.rupture_gap_hat(g, volume_hat, contact_angle), tolerance);
}

// W^ of one bridge family of fixed V^ and theta that knows its own force curve and rupture gap
// (LaplaceYoungSolver: at_gap(h^).force_hat up to rupture_gap_hat()).
template <class Family>
    requires requires(const Family& f, double h) {
        { f.at_gap(h).force_hat } -> std::convertible_to<double>;
        { f.rupture_gap_hat() } -> std::convertible_to<double>;
    }
double rupture_work_hat(const Family& family, double tolerance = 1e-10) {
    return rupture_work_hat([&](double h) { return family.at_gap(h).force_hat; },
                            family.rupture_gap_hat(), tolerance);
}

} // namespace cohesive
