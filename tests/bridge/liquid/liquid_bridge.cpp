// LiquidBridge<Model> as a ContactLaw cohesion part (Mikami 1998, 3.4.1): forming, pulling,
// rupturing, the liquid it borrows, the radius and contact-angle rules, and the hard cases.
// References are first principles (the model's own closed form evaluated here by hand, the
// small-meniscus contact force 2 pi R* gamma (cos theta_i + cos theta_j)), never this code's
// output.
#include "contacts.hpp"
#include "exponential_model.hpp"

#include <cohesive/bridge/liquid/liquid_bridge.hpp>
#include <cohesive/bridge/liquid/mikami_regression.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>
#include <cohesive/friction/coulomb.hpp>
#include <cohesive/law/contact_law.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

using namespace cohesive;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double gamma_water = 0.07275; // N/m (Mikami 1998, 2.2.1)
constexpr double r1 = 1e-3;             // m
const double deg = pi / 180.0;

using Bridge = LiquidBridge<ExponentialModel>;
using H = Bridge::History<3>;

Bridge make_bridge(double volume_hat = 1e-3, double theta = 0.0, WallFilm wall = WallFilm::wet) {
    return Bridge{ExponentialModel{},
                  {.surface_tension = gamma_water,
                   .volume_hat = volume_hat,
                   .contact_angle = theta,
                   .wall_film = wall}};
}

LiquidFilms wet_films(std::size_t n, double radius, double volume_hat, int half_bridges = 12) {
    LiquidFilms films(n, LiquidFilms::quantum_for(half_bridge_volume(radius, volume_hat)));
    for (std::size_t i = 0; i < n; ++i)
        films.fill_half_bridges(i, radius, volume_hat, half_bridges);
    return films;
}

// F = pi R gamma F^ with the test model's closed form, R the radius the part must use.
double expected_pull(double radius, double volume_hat, double theta, double gap_hat, double k) {
    return pi * radius * gamma_water * k * std::cos(theta) *
           std::exp(-std::max(gap_hat, 0.0) / (0.3 * std::cbrt(volume_hat)));
}

} // namespace

static_assert(Cohesion<Bridge>);
static_assert(Cohesion<LiquidBridge<MikamiRegression>>);

TEST_CASE("a bridge forms when the surfaces touch, from one drop of each film", "[liquid_bridge]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v);
    LiquidFilms films = wet_films(2, r1, v);
    const auto drop = films.drop_units(r1, v);
    H h;

    bridge.update(pair_at(1e-9), h, films, 0, 1); // apart: nothing happens
    CHECK_FALSE(h.bridged());
    CHECK(bridge.respond(pair_at(1e-9), h, 1e-6).elastic_pull == 0.0);

    bridge.update(pair_at(-1e-6), h, films, 0, 1);
    REQUIRE(h.bridged());
    CHECK(films.units(0) == 11 * drop);
    CHECK(films.units(1) == 11 * drop);
    CHECK(h.from_i == drop);
    CHECK(h.from_j == drop);
    // Two drops of V^ r^3 / 2 between equal spheres: V^ (to the quantum, 1e-6 of a drop).
    CHECK(h.volume_hat == Approx(v).epsilon(2e-6));
    CHECK(h.rupture_gap == Approx(r1 * std::cbrt(v)).epsilon(1e-6));
}

TEST_CASE("h = 0 exactly forms a bridge and pulls with the contact force", "[liquid_bridge]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v);
    LiquidFilms films = wet_films(2, r1, v);
    H h;
    const auto c = pair_at(0.0);
    REQUIRE(c.gap == 0.0);
    bridge.update(c, h, films, 0, 1);
    REQUIRE(h.bridged());
    // Equal spheres: F = pi R gamma 2 cos(theta) = 2 pi R gamma.
    CHECK(bridge.respond(c, h, 1e-6).elastic_pull ==
          Approx(2.0 * pi * r1 * gamma_water).epsilon(1e-12));
}

TEST_CASE("in overlap the pull is the contact value", "[liquid_bridge][hard]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v);
    LiquidFilms films = wet_films(2, r1, v);
    H h;
    bridge.update(pair_at(-1e-5), h, films, 0, 1);
    const double at_contact = bridge.pull(pair_at(0.0), h.volume_hat, h.rupture_gap);
    CHECK(bridge.respond(pair_at(-1e-5), h, 1e-6).elastic_pull == at_contact);
    CHECK(bridge.respond(pair_at(-1e-4), h, 1e-6).elastic_pull == at_contact);
    CHECK(at_contact == Approx(expected_pull(r1, h.volume_hat, 0.0, 0.0, 2.0)).epsilon(1e-12));
}

TEST_CASE("a hair below h_c the bridge holds, a hair above it ruptures and returns the liquid",
          "[liquid_bridge][hard]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v, 20.0 * deg);
    LiquidFilms films = wet_films(2, r1, v);
    const auto before0 = films.units(0), before1 = films.units(1);
    H h;
    bridge.update(pair_at(-1e-7), h, films, 0, 1);
    const double hc = h.rupture_gap;
    CHECK(hc == Approx(r1 * (1.0 + 10.0 * deg) * std::cbrt(h.volume_hat)).epsilon(1e-12));

    const auto below = pair_at(hc * (1.0 - 1e-9));
    bridge.update(below, h, films, 0, 1);
    REQUIRE(h.bridged());
    const double f = bridge.respond(below, h, 1e-6).elastic_pull;
    CHECK(f ==
          Approx(expected_pull(r1, h.volume_hat, 20.0 * deg, below.gap / r1, 2.0)).epsilon(1e-9));
    CHECK(f > 0.0);

    // Asked for forces beyond h_c before update() has run: no pull (rupture waits for update).
    auto above = pair_at(hc); // the geometry rounds the gap: set it to the next double
    above.gap = std::nextafter(hc, 1.0);
    CHECK(bridge.respond(above, h, 1e-6).elastic_pull == 0.0);
    REQUIRE(h.bridged());
    bridge.update(above, h, films, 0, 1);
    CHECK_FALSE(h.bridged());
    CHECK(films.units(0) == before0);
    CHECK(films.units(1) == before1);
    CHECK(bridge.respond(above, h, 1e-6).elastic_pull == 0.0);
}

TEST_CASE("unequal spheres use R = 2 R*, the Derjaguin contact force", "[liquid_bridge]") {
    const double v = 1e-3, r2 = 3e-3;
    const Bridge bridge = make_bridge(v);
    LiquidFilms films(2, LiquidFilms::quantum_for(half_bridge_volume(r1, v)));
    films.fill_half_bridges(0, r1, v, 12);
    films.fill_half_bridges(1, r2, v, 12);
    H h;
    const auto c = pair_at(-1e-7, r1, r2);
    bridge.update(c, h, films, 0, 1);
    REQUIRE(h.bridged());
    const double r_star = r1 * r2 / (r1 + r2);
    // Small-meniscus limit at contact: F = 4 pi R* gamma cos(theta), whatever the volume.
    CHECK(bridge.respond(c, h, 1e-6).elastic_pull ==
          Approx(4.0 * pi * r_star * gamma_water).epsilon(1e-12));
    // Each sphere lends its own drop: V = (V^ / 2)(r1^3 + r2^3), scaled by R = 2 R*.
    const double volume = 0.5 * v * (r1 * r1 * r1 + r2 * r2 * r2);
    CHECK(bridge.bridge_volume(c, h) == Approx(volume).epsilon(1e-5));
    CHECK(h.volume_hat == Approx(volume / std::pow(2.0 * r_star, 3)).epsilon(1e-5));
    // The neighbor-list reach covers this (largest) bridge.
    CHECK(bridge.reach(r1, r2) >= h.rupture_gap);
    CHECK(bridge.reach(r1, r2) == Approx(h.rupture_gap).epsilon(1e-5));
}

TEST_CASE("unlike surfaces: cos(theta_pair) = (cos(theta_i) + cos(theta_j)) / 2",
          "[liquid_bridge][contact_angle]") {
    const double v = 1e-4, theta_i = 0.0, theta_j = 80.0 * deg, theta_wall = 60.0 * deg;
    const Bridge bridge{ExponentialModel{},
                        {.surface_tension = gamma_water,
                         .volume_hat = v,
                         .contact_angle = theta_i,
                         .partner_contact_angle = theta_j,
                         .wall_contact_angle = theta_wall}};
    CHECK(pair_contact_angle(0.3, 0.3) == Approx(0.3).epsilon(1e-14));
    CHECK(pair_contact_angle(theta_i, theta_j) == pair_contact_angle(theta_j, theta_i));
    LiquidFilms films = wet_films(3, r1, v);

    // Sphere-sphere: the Laplace pressure gamma (cos theta_i + cos theta_j) / D over the wetted
    // area pi R D gives F = pi R gamma (cos theta_i + cos theta_j) at contact.
    H h;
    const auto c = pair_at(-1e-8);
    bridge.update(c, h, films, 0, 1);
    const double f = bridge.respond(c, h, 1e-6).elastic_pull;
    CHECK(f ==
          Approx(pi * r1 * gamma_water * (std::cos(theta_i) + std::cos(theta_j))).epsilon(1e-12));
    // The arithmetic mean of the angles would be 31 % stronger; LIGGGHTS' old product rule
    // (0.5 theta_i theta_j = 0 here) 70 % stronger.
    CHECK(2.0 * pi * r1 * gamma_water * std::cos(0.5 * (theta_i + theta_j)) > 1.3 * f);
    CHECK(2.0 * pi * r1 * gamma_water * std::cos(0.5 * theta_i * theta_j) > 1.7 * f);

    // Sphere-wall: wetted area 2 pi r D, so F = 2 pi r gamma (cos theta_i + cos theta_wall).
    H hw;
    const auto w = wall_at(-1e-8);
    bridge.update(w, hw, films, 2, LiquidFilms::no_particle);
    CHECK(bridge.respond(w, hw, 1e-6).elastic_pull ==
          Approx(2.0 * pi * r1 * gamma_water * (std::cos(theta_i) + std::cos(theta_wall)))
              .epsilon(1e-12));
}

TEST_CASE("a wall bridge uses the wall form, a wet wall lends an equal drop, a dry one none",
          "[liquid_bridge][wall][hard]") {
    const double v = 1e-3;
    for (const WallFilm film : {WallFilm::wet, WallFilm::dry}) {
        const Bridge bridge = make_bridge(v, 0.0, film);
        const double drops = film == WallFilm::wet ? 2.0 : 1.0;
        LiquidFilms films = wet_films(1, r1, v);
        const auto drop = films.drop_units(r1, v);
        H h;
        const auto c = wall_at(-1e-7);
        REQUIRE(c.wall);
        bridge.update(c, h, films, 0, LiquidFilms::no_particle);
        REQUIRE(h.bridged());
        CHECK(films.units(0) == 11 * drop); // the particle lends one drop either way
        CHECK(Bridge::held_units(h) == drop);
        CHECK(h.volume_hat == Approx(0.5 * drops * v).epsilon(2e-6));
        CHECK(h.rupture_gap == Approx(r1 * std::cbrt(0.5 * drops * v)).epsilon(1e-6));
        CHECK(bridge.reach(r1, std::numeric_limits<double>::infinity()) ==
              Approx(h.rupture_gap).epsilon(1e-6));
        // The wall form: F^ = 4 cos(theta) at contact, R = the sphere's radius.
        CHECK(bridge.respond(c, h, 1e-6).elastic_pull ==
              Approx(4.0 * pi * r1 * gamma_water).epsilon(1e-12));
        const auto apart = wall_at(0.5 * h.rupture_gap);
        CHECK(bridge.respond(apart, h, 1e-6).elastic_pull ==
              Approx(expected_pull(r1, h.volume_hat, 0.0, apart.gap / r1, 4.0)).epsilon(1e-9));
        bridge.update(wall_at(1.01 * h.rupture_gap), h, films, 0, LiquidFilms::no_particle);
        CHECK_FALSE(h.bridged());
        CHECK(films.units(0) == 12 * drop);
    }
}

TEST_CASE("an empty film lends nothing: a one-sided bridge is half as large, none forms from two "
          "empty films",
          "[liquid_bridge][hard]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v);
    LiquidFilms films = wet_films(3, r1, v);
    films.set_volume(1, 0.0);
    films.set_volume(2, 0.0);
    H one_sided;
    bridge.update(pair_at(-1e-7), one_sided, films, 0, 1);
    REQUIRE(one_sided.bridged());
    CHECK(one_sided.from_j == 0);
    CHECK(one_sided.volume_hat == Approx(0.5 * v).epsilon(2e-6));
    H none;
    bridge.update(pair_at(-1e-7), none, films, 1, 2);
    CHECK_FALSE(none.bridged());
    CHECK(bridge.respond(pair_at(-1e-7), none, 1e-6).elastic_pull == 0.0);

    // A film emptied by 12 bridges lends nothing to the 13th (n_k = 12 half bridges).
    LiquidFilms twelve = wet_films(14, r1, v);
    twelve.set_volume(13, 0.0);
    std::vector<H> bridges(13);
    for (std::size_t k = 0; k < 12; ++k)
        bridge.update(pair_at(-1e-7), bridges[k], twelve, 0, k + 1);
    CHECK(twelve.units(0) == 0);
    bridge.update(pair_at(-1e-7), bridges[12], twelve, 0, 13);
    CHECK_FALSE(bridges[12].bridged());

    // A model that forbids extrapolation: the one-sided bridge at its smallest fitted V^ would
    // hold V^ / 2, below the range, so it does not form (its liquid stays on the film).
    const LiquidBridge<ExponentialModel> strict{
        ExponentialModel{Extrapolation::forbid},
        {.surface_tension = gamma_water, .volume_hat = 1e-5, .contact_angle = 0.0}};
    LiquidFilms films2 = wet_films(2, r1, 1e-5);
    films2.set_volume(1, 0.0);
    const auto held = films2.units(0);
    H h;
    strict.update(pair_at(-1e-7), h, films2, 0, 1);
    CHECK_FALSE(h.bridged());
    CHECK(films2.units(0) == held);
}

TEST_CASE("V^ = 1e-7 and V^ = 0.1", "[liquid_bridge][hard]") {
    for (const double v : {1e-7, 0.1}) {
        const Bridge bridge = make_bridge(v);
        LiquidFilms films = wet_films(2, r1, v);
        H h;
        bridge.update(pair_at(-1e-9), h, films, 0, 1);
        REQUIRE(h.bridged());
        CHECK(h.volume_hat == Approx(v).epsilon(2e-6));
        CHECK(h.rupture_gap == Approx(r1 * std::cbrt(v)).epsilon(1e-6));
        const auto mid = pair_at(0.5 * h.rupture_gap);
        const double f = bridge.respond(mid, h, 1e-6).elastic_pull;
        CHECK(std::isfinite(f));
        CHECK(f == Approx(expected_pull(r1, h.volume_hat, 0.0, mid.gap / r1, 2.0)).epsilon(1e-9));
    }
}

TEST_CASE("theta = 0 and theta near 90 deg", "[liquid_bridge][hard]") {
    const double v = 1e-3;
    double contact_force[2];
    int k = 0;
    for (const double theta : {0.0, 89.9 * deg}) {
        const Bridge bridge = make_bridge(v, theta);
        LiquidFilms films = wet_films(2, r1, v);
        H h;
        bridge.update(pair_at(-1e-9), h, films, 0, 1);
        REQUIRE(h.bridged());
        contact_force[k++] = bridge.respond(pair_at(-1e-9), h, 1e-6).elastic_pull;
    }
    CHECK(contact_force[0] == Approx(2.0 * pi * r1 * gamma_water).epsilon(1e-12));
    CHECK(contact_force[1] > 0.0);
    CHECK(contact_force[1] / contact_force[0] == Approx(std::cos(89.9 * deg)).epsilon(1e-9));
    // theta = 90 deg itself is accepted (a bridge that does not pull); beyond is refused.
    CHECK_NOTHROW(make_bridge(v, pi / 2.0));
    CHECK_THROWS_AS(make_bridge(v, pi / 2.0 + 1e-9), invalid_parameter);
}

TEST_CASE("NaN and negative inputs are refused at construction", "[liquid_bridge][hard]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto build = [](LiquidBridgeParameters p) {
        return Bridge{ExponentialModel{}, p};
    };
    CHECK_THROWS_AS(build({.surface_tension = nan, .volume_hat = 1e-3}), invalid_parameter);
    CHECK_THROWS_AS(build({.surface_tension = -0.07, .volume_hat = 1e-3}), invalid_parameter);
    CHECK_THROWS_AS(build({.surface_tension = 0.07, .volume_hat = nan}), invalid_parameter);
    CHECK_THROWS_AS(build({.surface_tension = 0.07, .volume_hat = -1e-3}), invalid_parameter);
    CHECK_THROWS_AS(build({.surface_tension = 0.07, .volume_hat = 1e-3, .contact_angle = nan}),
                    invalid_parameter);
    CHECK_THROWS_AS(build({.surface_tension = 0.07, .volume_hat = 1e-3, .contact_angle = -0.1}),
                    invalid_parameter);
    CHECK_THROWS_AS(
        build({.surface_tension = 0.07, .volume_hat = 1e-3, .partner_contact_angle = nan}),
        invalid_parameter);
    CHECK_THROWS_AS(
        build({.surface_tension = 0.07, .volume_hat = 1e-3, .wall_contact_angle = -1.0}),
        invalid_parameter);
    // Outside the thesis' fitted range, MikamiRegression refuses unless extrapolation is allowed.
    const LiquidBridgeParameters wide{.surface_tension = 0.07, .volume_hat = 0.1};
    CHECK_THROWS_AS(
        LiquidBridge<MikamiRegression>(
            MikamiRegression{Extrapolation::forbid, MikamiCoefficients::corrected()}, wide),
        invalid_parameter);
    CHECK_NOTHROW(LiquidBridge<MikamiRegression>(MikamiRegression{Extrapolation::allow}, wide));
    const LiquidBridgeParameters steep{
        .surface_tension = 0.07, .volume_hat = 1e-3, .contact_angle = 60.0 * deg};
    CHECK_THROWS_AS(
        LiquidBridge<MikamiRegression>(
            MikamiRegression{Extrapolation::forbid, MikamiCoefficients::corrected()}, steep),
        invalid_parameter);
    // A dry wall halves the wall bridge: at V^ = 1e-5 it falls below the fitted range.
    const LiquidBridgeParameters dry_wall{
        .surface_tension = 0.07, .volume_hat = 1e-5, .wall_film = WallFilm::dry};
    CHECK_THROWS_AS(
        LiquidBridge<MikamiRegression>(
            MikamiRegression{Extrapolation::forbid, MikamiCoefficients::corrected()}, dry_wall),
        invalid_parameter);
    // The films refuse a bad quantum or a negative film.
    CHECK_THROWS_AS(LiquidFilms(4, nan), invalid_parameter);
    CHECK_THROWS_AS(LiquidFilms(4, 0.0), invalid_parameter);
    LiquidFilms films(4, 1e-20);
    CHECK_THROWS_AS(films.set_volume(0, -1e-12), invalid_parameter);
    CHECK_THROWS_AS(films.set_volume(0, nan), invalid_parameter);
    CHECK_THROWS_AS(films.set_volume(4, 1e-12), invalid_parameter);
    CHECK_THROWS_AS(films.fill_half_bridges(0, r1, 1e-3, -1), invalid_parameter);
    CHECK_THROWS_AS(films.set_volume(0, 1.0), invalid_parameter); // 1e20 quanta > 2^62
}

TEST_CASE("the law adds the pull to the elastic repulsion, in contact and apart",
          "[liquid_bridge][law]") {
    using WetLaw = ContactLaw<LinearSpringDashpot, Coulomb, LiquidBridge<MikamiRegression>>;
    const double v = 1e-3, k = 800.0;
    const WetLaw law{LinearSpringDashpot{k, 0.9}, Coulomb{0.3},
                     LiquidBridge<MikamiRegression>{
                         MikamiRegression{Extrapolation::forbid, MikamiCoefficients::corrected()},
                         {.surface_tension = gamma_water, .volume_hat = v, .contact_angle = 0.0}}};
    const MikamiRegression m{Extrapolation::forbid, MikamiCoefficients::corrected()};
    const double hc = r1 * m.rupture_gap_hat(BridgeGeometry::sphere_sphere, v, 0.0);
    CHECK(law.reach(r1, r1) == Approx(hc).epsilon(1e-12));

    LiquidFilms films = wet_films(2, r1, v);
    WetLaw::History<3> h;
    const auto in_contact = pair_at(-1e-6);
    law.update(in_contact, h, films, std::size_t{0}, std::size_t{1});
    const auto& hb = std::get<2>(h.parts);
    REQUIRE(hb.bridged());
    const double vh = hb.volume_hat;
    const double pull0 =
        pi * r1 * gamma_water * m.force_hat(BridgeGeometry::sphere_sphere, vh, 0.0, 0.0);
    const auto f = law.interact(in_contact, h, 1e-7);
    CHECK(f.normal_force == Approx(k * 1e-6 - pull0).epsilon(1e-12));
    const auto apart = pair_at(0.5 * hc);
    law.update(apart, h, films, std::size_t{0}, std::size_t{1});
    const double pull_apart =
        pi * r1 * gamma_water * m.force_hat(BridgeGeometry::sphere_sphere, vh, 0.0, 0.5 * hc / r1);
    const auto g = law.interact(apart, h, 1e-7);
    CHECK(g.normal_force == Approx(-pull_apart).epsilon(1e-12));
    // Force on i points to j (pull): along +normal.
    CHECK(g.force.dot(apart.normal) == Approx(pull_apart).epsilon(1e-12));

    // Plain int indices reach the part too (ContactLaw skips a part whose update() does not
    // accept the arguments, so a wrong call would silently form no bridge).
    WetLaw::History<3> h_int;
    LiquidFilms films_int = wet_films(2, r1, v);
    law.update(in_contact, h_int, films_int, 0, 1);
    CHECK(std::get<2>(h_int.parts).bridged());

    // The history seen from j holds j's loan where i's was.
    const auto m_h = h.mirrored();
    CHECK(std::get<2>(m_h.parts).from_i == hb.from_j);

    // 2D works the same way.
    WetLaw::History<2> h2;
    LiquidFilms films2 = wet_films(2, r1, v);
    law.update(pair_at<2>(-1e-6), h2, films2, std::size_t{0}, std::size_t{1});
    CHECK(law.interact(pair_at<2>(-1e-6), h2, 1e-7).normal_force ==
          Approx(f.normal_force).epsilon(1e-12));
}

TEST_CASE("a bridge that forms and ruptures every step stays consistent", "[liquid_bridge][hard]") {
    using WetLaw = ContactLaw<LinearSpringDashpot, LiquidBridge<ExponentialModel>>;
    const double v = 1e-3;
    const WetLaw law{LinearSpringDashpot{800.0, 0.9}, make_bridge(v)};
    LiquidFilms films = wet_films(2, r1, v);
    const auto assigned = films.assigned_units();
    const auto start0 = films.units(0);
    WetLaw::History<3> h;
    const double delta = 1e-6;
    const double hc = law.reach(r1, r1);
    const double f0 = 2.0 * pi * r1 * gamma_water;
    double dissipated = 0.0, expected = 0.0;
    for (int step = 0; step < 2000; ++step) {
        const bool touch = step % 2 == 0;
        const auto c = pair_at(touch ? -delta : 1.5 * hc);
        law.update(c, h, films, std::size_t{0}, std::size_t{1});
        const auto& hb = std::get<1>(h.parts);
        REQUIRE(hb.bridged() == touch);
        // Each cycle releases the pull's work from the formation gap -delta up to h_c (the
        // bridge's own, a hair below the reach: its drops are rounded down to whole units);
        // the spring and its dashpot add nothing here (v = 0).
        if (touch)
            expected += f0 * (hb.rupture_gap + delta);
        const auto out = law.interact(c, h, 1e-7);
        REQUIRE(std::isfinite(out.normal_force));
        REQUIRE(films.total_units() + LiquidBridge<ExponentialModel>::held_units(hb) == assigned);
        if (touch) {
            REQUIRE(out.normal_force == Approx(800.0 * delta - f0).epsilon(1e-12));
        } else {
            REQUIRE(out.normal_force == 0.0);
            REQUIRE(films.units(0) == start0);
        }
        dissipated += out.dissipated_energy;
    }
    CHECK(dissipated == Approx(expected).epsilon(1e-12));
}

TEST_CASE("the liquid is conserved exactly over many form/rupture cycles of thousands of "
          "particles in random order",
          "[liquid_bridge][films]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v);
    const std::size_t n = 3000;
    // Polydisperse radii and partly filled films, so rounding could show if it existed.
    std::mt19937_64 rng(20261212);
    std::uniform_real_distribution<double> radius(0.4e-3, 1.2e-3), unit(0.0, 1.0);
    std::vector<double> radii(n);
    LiquidFilms films(n, LiquidFilms::quantum_for(half_bridge_volume(0.4e-3, v)));
    for (std::size_t i = 0; i < n; ++i) {
        radii[i] = radius(rng);
        films.set_volume(i, unit(rng) * 12.0 * half_bridge_volume(radii[i], v));
    }
    std::vector<LiquidFilms::Units> initial(films.data(), films.data() + n);
    const auto assigned = films.assigned_units();

    struct Pair {
        std::size_t i, j; // j = no_particle: a wall
        H h;
    };
    std::vector<Pair> pairs;
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    for (int k = 0; k < 20000; ++k) {
        const std::size_t i = pick(rng), j = pick(rng);
        if (i != j)
            pairs.push_back({i, unit(rng) < 0.1 ? LiquidFilms::no_particle : j, H{}});
    }
    const auto contact = [&](const Pair& p, double gap) {
        return p.j == LiquidFilms::no_particle ? wall_at(gap, radii[p.i])
                                               : pair_at(gap, radii[p.i], radii[p.j]);
    };
    const auto held = [&] {
        LiquidFilms::Units s = 0;
        for (const auto& p : pairs)
            s += Bridge::held_units(p.h);
        return s;
    };
    std::vector<std::size_t> order(pairs.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    bool within_reach = true;
    for (int sweep = 0; sweep < 30; ++sweep) {
        std::shuffle(order.begin(), order.end(), rng);
        for (const std::size_t k : order) {
            Pair& p = pairs[k];
            // Touching, stretched within reach, or pulled apart beyond it.
            const double u = unit(rng);
            const double gap = u < 0.4 ? -1e-6 : (u < 0.7 ? 1e-6 : 1e-3);
            bridge.update(contact(p, gap), p.h, films, p.i, p.j);
            // Every bridge lies within the neighbor-list reach of its pair.
            const double rj = p.j == LiquidFilms::no_particle
                                  ? std::numeric_limits<double>::infinity()
                                  : radii[p.j];
            within_reach = within_reach && p.h.rupture_gap <= bridge.reach(radii[p.i], rj);
        }
        REQUIRE(films.total_units() + held() == assigned);
        REQUIRE(within_reach);
    }
    for (auto& p : pairs)
        bridge.update(contact(p, 1e-3), p.h, films, p.i, p.j);
    CHECK(held() == 0);
    CHECK(std::equal(initial.begin(), initial.end(), films.data()));
}

TEST_CASE("threads forming and rupturing bridges on the same particles conserve the liquid",
          "[liquid_bridge][films]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v);
    // Two hub particles hold far more than their drops; every thread's pairs share them.
    LiquidFilms films = wet_films(2 + 4 * 500, r1, v);
    films.fill_half_bridges(0, r1, v, 1000);
    films.fill_half_bridges(1, r1, v, 1000);
    const auto assigned = films.assigned_units();
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int cycle = 0; cycle < 50; ++cycle)
                for (std::size_t k = 0; k < 500; ++k) {
                    const std::size_t other = 2 + 500 * t + k;
                    H h;
                    bridge.update(pair_at(-1e-7), h, films, k % 2, other);
                    bridge.update(pair_at(1e-3), h, films, k % 2, other);
                }
        });
    for (auto& th : threads)
        th.join();
    CHECK(films.total_units() == assigned);
    CHECK(films.units(0) == 1000 * films.drop_units(r1, v));
}

TEST_CASE("films restored from a checkpoint give every bridge's liquid back to its lender",
          "[liquid_bridge][films]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v);
    LiquidFilms films = wet_films(3, r1, v);
    const auto drop = films.drop_units(r1, v);
    H h01, h12;
    bridge.update(pair_at(-1e-7), h01, films, 0, 1);
    bridge.update(pair_at(-1e-7), h12, films, 1, 2);
    REQUIRE((h01.bridged() && h12.bridged()));

    // What a checkpoint stores: the films, and (in the histories) what each particle lent.
    const std::vector<LiquidFilms::Units> film{films.units(0), films.units(1), films.units(2)};
    const std::vector<LiquidFilms::Units> lent{h01.from_i, h01.from_j + h12.from_i, h12.from_j};
    LiquidFilms restored = LiquidFilms::restored(films.quantum(), film, lent);
    CHECK(restored.assigned_units() == 3 * 12 * drop);
    for (std::size_t i = 0; i < 3; ++i)
        CHECK(restored.units(i) == film[i]);

    const auto apart = pair_at(1.01 * h01.rupture_gap);
    bridge.update(apart, h01, restored, 0, 1);
    bridge.update(apart, h12, restored, 1, 2);
    for (std::size_t i = 0; i < 3; ++i)
        CHECK(restored.units(i) == 12 * drop);
    CHECK(restored.total_units() == restored.assigned_units());

    const std::vector<LiquidFilms::Units> negative{film[0], -1, film[2]}, short_list{0, 0};
    CHECK_THROWS_AS(LiquidFilms::restored(films.quantum(), negative, lent), invalid_parameter);
    CHECK_THROWS_AS(LiquidFilms::restored(films.quantum(), film, negative), invalid_parameter);
    CHECK_THROWS_AS(LiquidFilms::restored(films.quantum(), film, short_list), invalid_parameter);
    CHECK_THROWS_AS(LiquidFilms::restored(0.0, film, lent), invalid_parameter);
}

TEST_CASE("films refuse to drop a particle whose liquid a live bridge holds, and keep the total",
          "[liquid_bridge][films]") {
    const double v = 1e-3;
    const Bridge bridge = make_bridge(v);
    LiquidFilms films = wet_films(3, r1, v);
    const auto drop = films.drop_units(r1, v);
    H h02;
    bridge.update(pair_at(-1e-7), h02, films, 0, 2);
    REQUIRE(h02.bridged());
    CHECK(films.lent_units(0) == drop);
    CHECK(films.lent_units(2) == drop);

    // Removing particle 2 now would leave the bridge to give its drop back past the films' end.
    CHECK_THROWS_AS(films.resize(2), invalid_parameter);
    CHECK(films.size() == 3);
    CHECK(films.assigned_units() == 3 * 12 * drop);

    bridge.update(pair_at(1.01 * h02.rupture_gap), h02, films, 0, 2);
    REQUIRE_FALSE(h02.bridged());
    CHECK(films.lent_units(2) == 0);
    films.resize(2);
    CHECK(films.size() == 2);
    CHECK(films.total_units() == films.assigned_units());
    CHECK(films.assigned_units() == 2 * 12 * drop);
}
