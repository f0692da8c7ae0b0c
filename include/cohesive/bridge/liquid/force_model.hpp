#pragma once
// What every static liquid-bridge force model offers (exact solver, table, closed forms), in
// the thesis' dimensionless variables (Mikami 1998, 2.2):
//   V^ = V / R^3, h^ = h / R (h the surface separation), F^ = F / (pi R gamma),
// with R the sphere radius (equal spheres) or the sphere's radius (sphere-wall). For unequal
// spheres each model states the radius it uses (see docs/bridge-models.md).

#include <cohesive/core/errors.hpp>

#include <concepts>
#include <numbers>
#include <sstream>
#include <string>

namespace cohesive {

enum class BridgeGeometry { sphere_sphere, sphere_wall };

inline const char* to_string(BridgeGeometry g) {
    return g == BridgeGeometry::sphere_sphere ? "sphere-sphere" : "sphere-wall";
}

// Whether a model may be asked outside the (V^, theta) range it was fitted or tabulated on.
enum class Extrapolation { forbid, allow };

// The (V^, theta) box a model was fitted or tabulated on; gaps run from 0 to its rupture gap.
struct ValidityRange {
    double volume_hat_min, volume_hat_max;
    double contact_angle_min, contact_angle_max; // (rad)
};

// A static liquid-bridge force model:
//  - force_hat(g, V^, theta, h^): F^ at gap h^ >= 0 (0 at or beyond the rupture gap);
//  - rupture_gap_hat(g, V^, theta): the gap h_c^ where the bridge breaks;
//  - validity(): the range it was fitted on.
template <class M>
concept LiquidBridgeForceModel = requires(const M& m, BridgeGeometry g, double v, double theta,
                                          double h) {
    { m.force_hat(g, v, theta, h) } -> std::convertible_to<double>;
    { m.rupture_gap_hat(g, v, theta) } -> std::convertible_to<double>;
    { m.validity() } -> std::same_as<ValidityRange>;
};

// Optional: a model that looks a bridge's (V^, theta) up once, when the bridge forms, so that
// each step pays for the gap only (LiquidBridge keeps the result in the bridge's history):
//  - prepare(g, V^, theta) -> M::Prepared, a small copyable struct;
//  - force_hat(g, prepared, h^) == force_hat(g, V^, theta, h^), to the bit, for the prepared
//    (g, V^, theta).
// Models without it keep working: the bridge then passes (V^, theta) at every evaluation.
template <class M>
concept PreparedForceModel = LiquidBridgeForceModel<M> && std::copyable<typename M::Prepared> &&
    requires(const M& m, BridgeGeometry g, double v, double theta, double h,
             const typename M::Prepared& p) {
    { m.prepare(g, v, theta) } -> std::same_as<typename M::Prepared>;
    { m.force_hat(g, p, h) } -> std::convertible_to<double>;
};

// Throws invalid_parameter when (V^, theta) lies outside the model's range, unless
// extrapolation is allowed; non-physical values (V^ <= 0, theta outside [0, pi/2]) always throw.
inline void check_in_range(const ValidityRange& r, double volume_hat, double contact_angle,
                           Extrapolation extrapolation, const std::string& model) {
    require_positive("volume_hat", volume_hat);
    require_in_closed("contact_angle", contact_angle, 0.0, 0.5 * std::numbers::pi);
    if (extrapolation == Extrapolation::allow)
        return;
    const auto range = [&](double lo, double hi, const char* unit) {
        std::ostringstream o;
        o << "[" << lo << ", " << hi << "]" << unit << " for " << model
          << " (allow extrapolation to go beyond)";
        return o.str();
    };
    if (volume_hat < r.volume_hat_min || volume_hat > r.volume_hat_max)
        throw invalid_parameter("volume_hat", volume_hat,
                                range(r.volume_hat_min, r.volume_hat_max, ""));
    if (contact_angle < r.contact_angle_min || contact_angle > r.contact_angle_max)
        throw invalid_parameter("contact_angle", contact_angle,
                                range(r.contact_angle_min, r.contact_angle_max, " rad"));
}

// A model that knows its extrapolation policy and its name, so that a user (e.g. the bridge part
// of a contact law, at its construction) can check a (V^, theta) against it in one call.
template <class M>
concept RangeCheckedForceModel = LiquidBridgeForceModel<M> && requires(const M& m) {
    { m.extrapolation() } -> std::same_as<Extrapolation>;
    { m.name() } -> std::convertible_to<std::string>;
};

// Throws invalid_parameter when the model may not be used at (V^, theta); see above.
template <RangeCheckedForceModel M>
void check_in_range(const M& model, double volume_hat, double contact_angle) {
    check_in_range(model.validity(), volume_hat, contact_angle, model.extrapolation(),
                   model.name());
}

// Optional: a model whose own check in one geometry goes beyond its (V^, theta) box (the
// thesis' printed regression, whose contact force breaks the physical bound inside its box):
//  - check(g, V^, theta): throws invalid_parameter where the model may not be used.
template <class M>
concept GeometryCheckedForceModel = RangeCheckedForceModel<M> &&
    requires(const M& m, BridgeGeometry g, double v, double theta) {
    m.check(g, v, theta);
};

} // namespace cohesive
