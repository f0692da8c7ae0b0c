#pragma once
// Closed form of Willett, Adans, Johnson & Seville (2000), Langmuir 16:9396, for equal spheres:
//   F / (2 pi R gamma cos theta) = 1 / (1 + 2.1 S+ + 10 S+^2),  S+ = S (R / V)^(1/2),
// with S the HALF separation (S = h / 2), so in the thesis' scale F^ = F / (pi R gamma):
//   F^ = 2 cos(theta) / (1 + 2.1 s + 10 s^2),   s = (h^ / 2) / sqrt(V^).
// Rupture gap (their closed form, full separation): h_c^ = (1 + theta/2)(V^^(1/3) + 0.1 V^^(2/3)).
// Unequal spheres R1, R2: Willett et al. replace R by the Derjaguin radius
// R* = 2 R1 R2 / (R1 + R2) (use willett_effective_radius, then V^ = V / R*^3, h^ = h / R*).
// A wall is the limit R2 -> infinity, R* = 2R: in the sphere's scale F^ = 4 cos(theta) / (1 +
// 2.1 s + 10 s^2) with s = (h^ / 2) sqrt(2 / V^); the rupture gap keeps the equal-sphere form
// in R (an assumption, measured in docs/bridge-models.md).
// Validity: the fit's range V^ in [1e-5, 0.1], theta in [0, 50 deg].

#include <cohesive/bridge/liquid/closed_form_model.hpp>
#include <cohesive/core/contact.hpp>

#include <cmath>
#include <numbers>

namespace cohesive {

// Derjaguin radius of unequal spheres (Willett et al. 2000).
inline double willett_effective_radius(double r1, double r2) {
    return 2.0 * effective_radius(r1, r2);
}

class Willett : public ClosedFormModel<Willett> {
public:
    using ClosedFormModel::ClosedFormModel;

    static constexpr const char* name() { return "willett"; }
    static ValidityRange validity() { return {1e-5, 0.1, 0.0, 50.0 * std::numbers::pi / 180.0}; }

    double force_hat(BridgeGeometry g, double volume_hat, double contact_angle,
                     double gap_hat) const {
        if (gap_hat >= rupture_gap_hat(g, volume_hat, contact_angle))
            return 0.0;
        const double h = gap_hat > 0.0 ? gap_hat : 0.0;
        const double wall = g == BridgeGeometry::sphere_wall;
        // R* / R = 2 for the wall: F scales with R*, S+ with (R* / V)^(1/2).
        const double s = 0.5 * h * std::sqrt((wall ? 2.0 : 1.0) / volume_hat);
        return (wall ? 4.0 : 2.0) * std::cos(contact_angle) / (1.0 + 2.1 * s + 10.0 * s * s);
    }

    double rupture_gap_hat(BridgeGeometry, double volume_hat, double contact_angle) const {
        const double c = std::cbrt(volume_hat);
        return (1.0 + 0.5 * contact_angle) * (c + 0.1 * c * c);
    }
};

} // namespace cohesive
