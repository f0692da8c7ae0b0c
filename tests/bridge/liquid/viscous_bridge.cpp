// ViscousBridge: the lubrication force of Pitois et al. 2000, checked against the Reynolds
// equation integrated numerically over the wetted disc (an independent derivation), against the
// published equal-sphere form, and in its limits and cut-off.
#include "contacts.hpp"
#include "exponential_model.hpp"

#include <cohesive/bridge/liquid/liquid_bridge.hpp>
#include <cohesive/bridge/liquid/viscous_bridge.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>
#include <cohesive/law/contact_law.hpp>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <type_traits>

using namespace cohesive;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double r1 = 1e-3;
constexpr double mu = 0.05; // Pa s (a silicone oil)

using Static = LiquidBridge<ExponentialModel>;
using Viscous = ViscousBridge<Static>;

Static static_bridge(double v) {
    return Static{ExponentialModel{}, {.surface_tension = 0.02, .volume_hat = v}};
}

// Squeeze flow between surfaces z(r) = D + r^2 / (2 R*), the liquid filling r < a with volume
// V = int_0^a 2 pi r z dr: dp/dr = -6 mu v r / z^3 with p(a) = 0, so (by parts)
// F = int_0^a 2 pi r p dr = int_0^a pi r^2 (-dp/dr) dr. Both integrals by quadrature.
double reynolds_force(double r_star, double volume, double gap, double speed) {
    using boost::math::quadrature::gauss_kronrod;
    const auto z = [&](double r) {
        return gap + r * r / (2.0 * r_star);
    };
    const auto volume_to = [&](double a) { // a cubic in r: 61-point Gauss-Kronrod is exact
        return gauss_kronrod<double, 61>::integrate([&](double r) { return 2 * pi * r * z(r); },
                                                    0.0, a, 0, 1e-15);
    };
    double lo = 0.0, hi = 10.0 * r_star;
    for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        (volume_to(mid) < volume ? lo : hi) = mid;
    }
    const double a = 0.5 * (lo + hi);
    return gauss_kronrod<double, 61>::integrate(
        [&](double r) { return pi * r * r * 6.0 * mu * speed * r / std::pow(z(r), 3); }, 0.0, a, 15,
        1e-14);
}

} // namespace

static_assert(Cohesion<Viscous>);
// Adding viscosity changes no history: a scene without it stores and computes nothing more.
static_assert(std::is_same_v<Viscous::History<3>, Static::History<3>>);

TEST_CASE("the viscous force is the Reynolds lubrication of the bridge's liquid",
          "[viscous_bridge]") {
    const Viscous viscous{static_bridge(1e-3), mu, 1e-7};
    const double r_star = 0.5 * r1, speed = 0.01;
    for (const double volume : {1e-12, 1e-11, 1e-10}) {
        for (const double gap : {2e-6, 1e-5, 5e-5}) {
            const double f = viscous.damping_coefficient(r_star, volume, gap) * speed;
            CHECK(f == Approx(reynolds_force(r_star, volume, gap, speed)).epsilon(1e-8));
            // Pitois et al. 2000 as published, equal spheres of radius R:
            // F = (3/2) pi mu R^2 (v / D) [1 - 1 / sqrt(1 + 2V / (pi R D^2))]^2.
            const double bracket =
                1.0 - 1.0 / std::sqrt(1.0 + 2.0 * volume / (pi * r1 * gap * gap));
            CHECK(f ==
                  Approx(1.5 * pi * mu * r1 * r1 * speed / gap * bracket * bracket).epsilon(1e-12));
        }
    }
    // A flooded gap (V -> infinity) gives Reynolds' 6 pi mu R*^2 v / D; the
    // bracket still differs from 1 by 2 / sqrt(V / (pi R* D^2)) = 2.5e-8 at V = 1e3 m^3.
    CHECK(viscous.damping_coefficient(r_star, 1e3, 1e-5) ==
          Approx(6.0 * pi * mu * r_star * r_star / 1e-5).epsilon(5e-8));
}

TEST_CASE("below the cut-off gap, and in overlap, the damping is that of the cut-off",
          "[viscous_bridge][hard]") {
    const double cutoff = 1e-6;
    const Viscous viscous{static_bridge(1e-3), mu, cutoff};
    const double at_cutoff = viscous.damping_coefficient(0.5 * r1, 1e-12, cutoff);
    CHECK(viscous.damping_coefficient(0.5 * r1, 1e-12, 0.0) == at_cutoff);
    CHECK(viscous.damping_coefficient(0.5 * r1, 1e-12, -1e-5) == at_cutoff);
    CHECK(std::isfinite(at_cutoff));
    CHECK(at_cutoff <= 6.0 * pi * mu * 0.25 * r1 * r1 / cutoff);
    CHECK_THROWS_AS(Viscous(static_bridge(1e-3), -mu, cutoff), invalid_parameter);
    CHECK_THROWS_AS(Viscous(static_bridge(1e-3), mu, 0.0), invalid_parameter);
    CHECK_THROWS_AS(Viscous(static_bridge(1e-3), std::nan(""), cutoff), invalid_parameter);
}

TEST_CASE("the viscous pull opposes the normal motion and dissipates C v^2 dt",
          "[viscous_bridge]") {
    const double v = 1e-3, dt = 1e-7;
    const Viscous viscous{static_bridge(v), mu, 1e-7};
    const Static plain = static_bridge(v);
    LiquidFilms films(2, LiquidFilms::quantum_for(half_bridge_volume(r1, v)));
    films.fill_half_bridges(0, r1, v, 12);
    films.fill_half_bridges(1, r1, v, 12);
    Viscous::History<3> h;
    viscous.update(pair_at(0.0), h, films, 0, 1);
    REQUIRE(h.bridged());
    Static::History<3> twin = h;
    const double gap = 0.3 * h.rupture_gap;
    for (const double speed : {0.05, -0.05}) { // separating, then approaching
        const auto c = pair_at(gap, r1, r1, speed);
        const auto r = viscous.respond(c, h, dt);
        const auto s = plain.respond(c, twin, dt);
        const double coefficient =
            viscous.damping_coefficient(0.5 * r1, plain.bridge_volume(c, twin), gap);
        CHECK(r.elastic_pull == s.elastic_pull); // the static part is untouched
        CHECK(r.dissipative_pull == Approx(coefficient * speed).epsilon(1e-12));
        CHECK(r.dissipated_energy == Approx(coefficient * speed * speed * dt).epsilon(1e-12));
        CHECK(r.dissipated_energy > 0.0);
    }
    // Without a bridge there is no viscous force.
    viscous.update(pair_at(2.0 * h.rupture_gap), h, films, 0, 1);
    REQUIRE_FALSE(h.bridged());
    const auto r = viscous.respond(pair_at(2.0 * h.rupture_gap, r1, r1, 0.05), h, dt);
    CHECK(r.dissipative_pull == 0.0);

    // In a law: forms through ContactLaw::update and adds its pull to the normal force.
    using Law = ContactLaw<LinearSpringDashpot, Viscous>;
    const Law law{LinearSpringDashpot{800.0, 0.9}, viscous};
    CHECK(law.reach(r1, r1) == plain.reach(r1, r1));
    Law::History<3> lh;
    law.update(pair_at(-1e-7), lh, films, std::size_t{0}, std::size_t{1});
    REQUIRE(std::get<1>(lh.parts).bridged());
}
