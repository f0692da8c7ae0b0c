#pragma once
// The full closed form of Willett, Adans, Johnson & Seville (2000), Langmuir 16:9396 (their
// appendix), for equal spheres: with F* = F / (2 pi R gamma), S+ = S (R / V)^(1/2) (S the HALF
// separation, S = h / 2) and x = ln(V / R^3), theta in radians,
//   ln F* = f1 - f2 exp(f3 ln S+ + f4 (ln S+)^2),
// each f_k a polynomial in x (cubic for f1 and f3, quadratic for f2 and f4) whose coefficients
// are quadratics in theta. In the thesis' scale F^ = F / (pi R gamma) = 2 F*; at contact
// (S+ -> 0, f4 < 0 over the range) F^ = 2 exp(f1).
// Source of the coefficients: the paper itself was not at hand; they are Yade's transcription
// of the appendix (Law2_ScGeom_ViscElCapPhys_Basic::Willett_numeric_f, with the theta^2 terms
// multiplying theta squared). Checked against the exact solver (tests/bridge/liquid_models,
// docs/bridge-models.md): within 4 % up to 0.8 h_c for V^ in [1e-4, 0.1], theta <= 40 deg,
// which a garbled coefficient would not give; at V^ = 1e-5 it is off by 20-100 % near
// rupture, so its validity box starts at 1e-4.
// Wall: the Derjaguin radius R* = 2R, as for the simple form (willett.hpp): F^ = 4 F*(V^ / 8,
// S+ = (h^ / 2) sqrt(2 / V^)). Rupture gap: Willett's (1 + theta/2)(V^^(1/3) + 0.1 V^^(2/3)).

#include <cohesive/bridge/liquid/closed_form_model.hpp>
#include <cohesive/bridge/liquid/willett.hpp>

#include <cmath>
#include <numbers>

namespace cohesive {

class WillettFull : public ClosedFormModel<WillettFull> {
public:
    using ClosedFormModel::ClosedFormModel;

    static constexpr const char* name() { return "willett-full"; }
    static ValidityRange validity() { return {1e-4, 0.1, 0.0, 50.0 * std::numbers::pi / 180.0}; }

    double force_hat(BridgeGeometry g, double volume_hat, double contact_angle,
                     double gap_hat) const {
        if (gap_hat >= rupture_gap_hat(g, volume_hat, contact_angle))
            return 0.0;
        const bool wall = g == BridgeGeometry::sphere_wall;
        // In the Derjaguin radius R* (= R, or 2R for the wall): V / R*^3 and S+ = (h/2)/sqrt(V/R*).
        const double volume_star = wall ? volume_hat / 8.0 : volume_hat;
        const double x = std::log(volume_star), t = contact_angle, t2 = t * t;
        const double f1 = (-0.44507 + 0.050832 * t - 1.1466 * t2) +
                          x * ((-0.1119 - 0.000411 * t - 0.1490 * t2) +
                               x * ((-0.012101 - 0.0036456 * t - 0.01255 * t2) +
                                    x * (-0.0005 - 0.0003505 * t - 0.00029076 * t2)));
        const double scale = wall ? 4.0 : 2.0; // F^ = (R* / R) 2 F*
        if (!(gap_hat > 0.0))
            return finite_extrapolation(scale * std::exp(f1), volume_hat);
        const double f2 = (1.9222 - 0.57473 * t - 1.2918 * t2) +
                          x * ((-0.0668 - 0.1201 * t - 0.22574 * t2) +
                               x * (-0.0013375 - 0.0068988 * t - 0.01137 * t2));
        const double f3 = (1.268 - 0.01396 * t - 0.23566 * t2) +
                          x * ((0.198 + 0.092 * t - 0.06418 * t2) +
                               x * ((0.02232 + 0.02238 * t - 0.009853 * t2) +
                                    x * (0.0008585 + 0.001318 * t - 0.00053 * t2)));
        const double f4 = (-0.010703 + 0.073776 * t - 0.34742 * t2) +
                          x * ((0.03345 + 0.04543 * t - 0.09056 * t2) +
                               x * (0.0018574 + 0.004456 * t - 0.006257 * t2));
        const double ln_s = std::log(0.5 * gap_hat * std::sqrt((wall ? 2.0 : 1.0) / volume_hat));
        return finite_extrapolation(scale * std::exp(f1 - f2 * std::exp(ln_s * (f3 + f4 * ln_s))),
                                    volume_hat);
    }

    double rupture_gap_hat(BridgeGeometry g, double volume_hat, double contact_angle) const {
        return Willett().rupture_gap_hat(g, volume_hat, contact_angle);
    }

private:
    // Far outside the fit's range (Extrapolation::allow) its polynomials in ln V^ overflow the
    // exponential: such a V^ is refused rather than answered with an infinite force.
    static double finite_extrapolation(double force_hat, double volume_hat) {
        if (!std::isfinite(force_hat))
            throw invalid_parameter("volume_hat", volume_hat,
                                    "one where the extrapolated fit is finite (WillettFull)");
        return force_hat;
    }
};

} // namespace cohesive
