// The bridge's energy ledger: a form-stretch-rupture cycle dissipates the integral of the force
// over the gap, checked against rupture_work_hat (an adaptive Gauss-Kronrod quadrature of the
// model's own force curve, itself checked against the test model's closed form), and against
// the kinetic energy two integrated spheres actually lose.
#include "contacts.hpp"
#include "exponential_model.hpp"

#include <cohesive/bridge/liquid/liquid_bridge.hpp>
#include <cohesive/bridge/liquid/mikami_regression.hpp>
#include <cohesive/bridge/liquid/rupture_work.hpp>
#include <cohesive/core/material.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>
#include <cohesive/law/contact_law.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace cohesive;

namespace {

constexpr double gamma_water = 0.07275; // N/m
constexpr double r1 = 1e-3;             // m

LiquidFilms films_for(double v) {
    LiquidFilms films(2, LiquidFilms::quantum_for(half_bridge_volume(r1, v)));
    films.fill_half_bridges(0, r1, v, 12);
    films.fill_half_bridges(1, r1, v, 12);
    return films;
}

// The work F = pi R gamma F^(h / R) does from 0 to h_c (J): W = pi R^2 gamma W^.
template <class Model>
double work_to_rupture(const Model& m, BridgeGeometry g, double radius, double volume_hat,
                       double theta) {
    return std::numbers::pi * radius * radius * gamma_water *
           rupture_work_hat(m, g, volume_hat, theta, 1e-14);
}

// Drives a bridge along a list of gaps (forming at the first), returns everything dissipated.
template <class Bridge, class Contacts>
double dissipated_along(const Bridge& bridge, LiquidFilms& films, const Contacts& path,
                        typename Bridge::template History<3>& h) {
    double dissipated = 0.0;
    for (const auto& c : path) {
        bridge.update(c, h, films, 0, 1);
        dissipated += bridge.respond(c, h, 1e-7).dissipated_energy;
    }
    return dissipated;
}

} // namespace

TEST_CASE("stretching to rupture dissipates the integral of the force over the gap",
          "[liquid_bridge][energy]") {
    const double v = 1e-3, theta = 0.3;
    const LiquidBridge<MikamiRegression> bridge{
        MikamiRegression{Extrapolation::forbid, MikamiCoefficients::corrected()},
        {.surface_tension = gamma_water, .volume_hat = v, .contact_angle = theta}};
    LiquidFilms films = films_for(v);
    LiquidBridge<MikamiRegression>::History<3> h;
    bridge.update(pair_at(0.0), h, films, 0, 1);
    REQUIRE(h.bridged());
    const double hc = h.rupture_gap, vh = h.volume_hat;
    const int steps = 4000;
    std::vector<Contact<3>> path;
    for (int k = 0; k <= steps + 1; ++k)
        path.push_back(pair_at(hc * k / steps * (1.0 - 0.3 / steps))); // never exactly on h_c
    double stored_before_rupture = 0.0;
    double dissipated = 0.0;
    for (const auto& c : path) {
        bridge.update(c, h, films, 0, 1);
        const auto r = bridge.respond(c, h, 1e-7);
        dissipated += r.dissipated_energy;
        if (h.bridged()) {
            stored_before_rupture = r.stored_energy;
            REQUIRE(r.dissipated_energy == 0.0); // a live bridge only stores
        }
    }
    path.push_back(pair_at(1.2 * hc));
    bridge.update(path.back(), h, films, 0, 1);
    dissipated += bridge.respond(path.back(), h, 1e-7).dissipated_energy;
    REQUIRE_FALSE(h.bridged());

    const double w =
        work_to_rupture(MikamiRegression{Extrapolation::forbid, MikamiCoefficients::corrected()},
                        BridgeGeometry::sphere_sphere, r1, vh, theta);
    // Trapezoid error ~ h_c dh^2 max|F''| / 12: ~1e-7 relative at 4000 steps for A ~ -43/R.
    const double relative_error = dissipated / w - 1.0;
    CAPTURE(w, relative_error);
    CHECK(dissipated == Approx(w).epsilon(2e-6));
    CHECK(stored_before_rupture > 0.99 * w);
    CHECK(dissipated > stored_before_rupture);
}

TEST_CASE("stored energy is path independent: back and forth, then rupture",
          "[liquid_bridge][energy]") {
    const double v = 1e-2, theta = 0.0;
    const LiquidBridge<ExponentialModel> bridge{
        ExponentialModel{},
        {.surface_tension = gamma_water, .volume_hat = v, .contact_angle = theta}};
    LiquidFilms films = films_for(v);
    LiquidBridge<ExponentialModel>::History<3> h;
    bridge.update(pair_at(0.0), h, films, 0, 1);
    const double hc = h.rupture_gap, vh = h.volume_hat;
    std::vector<Contact<3>> path;
    const auto leg = [&](double from, double to, int n) {
        for (int k = 1; k <= n; ++k)
            path.push_back(pair_at(hc * (from + (to - from) * k / n)));
    };
    leg(0.0, 0.7, 3000);
    leg(0.7, -0.01, 3000); // back into overlap
    leg(-0.01, 0.999, 5000);
    path.push_back(pair_at(1.001 * hc));
    const double dissipated = dissipated_along(bridge, films, path, h);
    REQUIRE_FALSE(h.bridged());
    // Closed form of the test model: int_0^hc pi R gamma 2 exp(-h / (l R)) dh.
    const double l = 0.3 * std::cbrt(vh) * r1;
    const double exact = std::numbers::pi * r1 * gamma_water * 2.0 * l * (1.0 - std::exp(-hc / l));
    CHECK(work_to_rupture(ExponentialModel{}, BridgeGeometry::sphere_sphere, r1, vh, theta) ==
          Approx(exact).epsilon(1e-12));
    // The same closed form at a wall (k = 4) and at 40 deg: W^ = k cos(theta) l^ (1 -
    // e^(-h_c^/l^)).
    for (const auto g : {BridgeGeometry::sphere_sphere, BridgeGeometry::sphere_wall})
        for (const double angle : {0.0, 40.0 * std::numbers::pi / 180.0}) {
            const ExponentialModel m;
            const double l_hat = ExponentialModel::decay_length_hat(v);
            const double w_hat = ExponentialModel::prefactor(g) * std::cos(angle) * l_hat *
                                 (1.0 - std::exp(-m.rupture_gap_hat(g, v, angle) / l_hat));
            CHECK(rupture_work_hat(m, g, v, angle) == Approx(w_hat).epsilon(1e-10));
        }
    // The rectangle of the last 0.1 % below h_c costs O(dh^2 F') = 1e-8 relative.
    const double relative_error = dissipated / exact - 1.0;
    CAPTURE(exact, relative_error);
    CHECK(dissipated == Approx(exact).epsilon(1e-6));
}

TEST_CASE("two spheres torn apart lose the kinetic energy the bridge dissipates",
          "[liquid_bridge][energy]") {
    // Velocity-Verlet of two free spheres that start touching (gap 0) and fly apart.
    using WetLaw = ContactLaw<LinearSpringDashpot, LiquidBridge<MikamiRegression>>;
    const double v = 1e-3, theta = 0.0;
    const WetLaw law{
        LinearSpringDashpot{800.0, 0.9},
        LiquidBridge<MikamiRegression>{
            MikamiRegression{Extrapolation::forbid, MikamiCoefficients::corrected()},
            {.surface_tension = gamma_water, .volume_hat = v, .contact_angle = theta}}};
    LiquidFilms films = films_for(v);
    const double m = sphere_mass(r1, 2650.0);
    double xi = 0.0, xj = 2.0 * r1, vi = -0.1, vj = 0.1; // separating at 0.2 m/s
    const double dt = 1e-8;
    WetLaw::History<3> h;
    const auto contact = [&] {
        return sphere_sphere<3>(Vec<3>{xi, 0, 0}, Vec<3>{xj, 0, 0}, Vec<3>{vi, 0, 0},
                                Vec<3>{vj, 0, 0}, zero_spin<3>(), zero_spin<3>(), r1, r1, m, m);
    };
    const double ke_before = 0.5 * m * (vi * vi + vj * vj);
    double ledger = 0.0;
    auto c = contact();
    law.update(c, h, films, std::size_t{0}, std::size_t{1});
    REQUIRE(std::get<1>(h.parts).bridged());
    const double vh = std::get<1>(h.parts).volume_hat;
    auto f = law.interact(c, h, dt);
    bool ruptured = false;
    for (int step = 0; step < 200000 && !ruptured; ++step) {
        vi += 0.5 * dt * f.force.x() / m;
        vj -= 0.5 * dt * f.force.x() / m;
        xi += dt * vi;
        xj += dt * vj;
        c = contact();
        law.update(c, h, films, std::size_t{0}, std::size_t{1});
        f = law.interact(c, h, dt);
        ledger += f.dissipated_energy;
        vi += 0.5 * dt * f.force.x() / m;
        vj -= 0.5 * dt * f.force.x() / m;
        ruptured = !std::get<1>(h.parts).bridged();
    }
    REQUIRE(ruptured);
    const double ke_after = 0.5 * m * (vi * vi + vj * vj);
    const double w =
        work_to_rupture(MikamiRegression{Extrapolation::forbid, MikamiCoefficients::corrected()},
                        BridgeGeometry::sphere_sphere, r1, vh, theta);
    const double kinetic_relative_error = (ke_before - ke_after) / w - 1.0;
    const double ledger_relative_error = ledger / w - 1.0;
    CAPTURE(w, kinetic_relative_error, ledger_relative_error);
    CHECK(ke_before - ke_after > 0.0);
    // The last step feels the pull a fraction of a step beyond h_c: F v dt ~ 1e-5 of W.
    CHECK(ke_before - ke_after == Approx(w).epsilon(1e-4));
    CHECK(ledger == Approx(w).epsilon(1e-7));
}
