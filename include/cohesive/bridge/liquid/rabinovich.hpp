#pragma once
// Closed form of Rabinovich, Esayanur & Moudgil (2005), Langmuir 21:10992, for a sphere and a
// plate at separation H with a liquid bridge of volume V, extended to two spheres by the
// Derjaguin radius (equal spheres R* = R; sphere and wall R* = 2R, the plate result):
//   F = 2 pi R* gamma cos(theta) / (1 + H / (2 d)) + 2 pi R* gamma sin(alpha) sin(theta + alpha),
//   d = (H/2) (-1 + sqrt(1 + 2 V / (pi R* H^2))),  alpha^2 = (H / R*)(-1 + sqrt(1 + 2 V/(pi R*
//   H^2)))
// (d the immersion depth, alpha the filling angle; the form as checked by Lambert et al. 2008).
// In the thesis' scale F^ = F / (pi R gamma). No rupture criterion of its own: Lian et al.
// (1993), lian_rupture.hpp. Validity: V^ in [1e-5, 0.1], theta in [0, 50 deg] (as Willett's).

#include <cohesive/bridge/liquid/closed_form_model.hpp>
#include <cohesive/bridge/liquid/lian_rupture.hpp>

#include <cmath>
#include <numbers>

namespace cohesive {

class Rabinovich : public ClosedFormModel<Rabinovich> {
public:
    using ClosedFormModel::ClosedFormModel;

    static constexpr const char* name() { return "rabinovich"; }
    static ValidityRange validity() { return {1e-5, 0.1, 0.0, 50.0 * std::numbers::pi / 180.0}; }

    double force_hat(BridgeGeometry g, double volume_hat, double contact_angle,
                     double gap_hat) const {
        if (gap_hat >= rupture_gap_hat(g, volume_hat, contact_angle))
            return 0.0;
        const double r = g == BridgeGeometry::sphere_wall ? 2.0 : 1.0; // R* / R
        const double h = gap_hat > 0.0 ? gap_hat : 0.0;
        const double q = 2.0 * volume_hat / (std::numbers::pi * r); // 2 V / (pi R*), in R^2
        // root - 1 = q / h^2 / (root + 1), so that H / (2 d) = (root + 1) h^2 / q and
        // alpha^2 = (q / h) / ((root + 1) r) stay finite as h -> 0 (alpha -> (q / r^2)^(1/4)).
        const double root_plus_1 = std::sqrt(h * h + q) + h; // h (root + 1)
        const double h_over_2d = root_plus_1 * h / q;
        const double alpha = std::sqrt(q / (root_plus_1 * r));
        return 2.0 * r * std::cos(contact_angle) / (1.0 + h_over_2d) +
               2.0 * r * std::sin(alpha) * std::sin(contact_angle + alpha);
    }

    double rupture_gap_hat(BridgeGeometry, double volume_hat, double contact_angle) const {
        return lian_rupture_gap_hat(volume_hat, contact_angle);
    }
};

} // namespace cohesive
