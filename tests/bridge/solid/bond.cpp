// The solid bridge as a bond: strength, breakage (Eqs. 3.27-3.28), re-contact, its place in a
// ContactLaw, and the real collision duration (Eqs. 3.25-3.26 against Hertz).
#include <cohesive/bridge/solid/solid_bridge.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>
#include <cohesive/friction/coulomb.hpp>
#include <cohesive/law/contact_law.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

using namespace cohesive;
using Bridge = SolidBridge<SurfaceDiffusion>;
using BridgeHistory = Bridge::History<3>;

namespace {
constexpr double radius = 100e-6;

Contact<3> iron_pair(double gap, Vec<3> relative_velocity = Vec<3>::Zero()) {
    const double m = sphere_mass(radius, 7800.0);
    return sphere_sphere<3>(Vec<3>::Zero(), Vec<3>{2 * radius + gap, 0.0, 0.0}, relative_velocity,
                            Vec<3>::Zero(), Spin<3>::Zero(), Spin<3>::Zero(), radius, radius, m, m);
}

SolidBridgeParameters parameters(double friction = 0.0) {
    SolidBridgeParameters p; // 9 necks of 10 um, 20 MPa
    p.tensile_stiffness = 800.0;
    p.friction = friction;
    return p;
}

// A history holding necks of radius x, grown at constant temperature.
BridgeHistory grown(const Bridge& bridge, double temperature, double time) {
    BridgeHistory h;
    bridge.update(iron_pair(-1e-7), h, bridge.step(time, temperature), Interaction<3>{});
    return h;
}

// The interaction a step produced: a normal force (> 0 compressive) and a shear along y.
Interaction<3> loaded(double normal_force, double shear) {
    Interaction<3> f;
    f.normal_force = normal_force;
    f.force = Vec<3>{-normal_force, shear, 0.0}; // normal +x from i to j: push on i is -x
    return f;
}
} // namespace

TEST_CASE("Zero contact time: no neck, no force", "[solid][bond][hard]") {
    const Bridge bridge{SurfaceDiffusion{}, parameters()};
    BridgeHistory h;
    CHECK_FALSE(h.bonded());
    CHECK(bridge.tensile_strength(h) == 0.0);
    const CohesionResponse r = bridge.respond(iron_pair(1e-7), h, 1e-6);
    CHECK(r.elastic_pull == 0.0);
    CHECK_FALSE(r.bonded);
    bridge.update(iron_pair(-1e-7), h, bridge.step(0.0, 1273.0), Interaction<3>{});
    CHECK(h.neck_radius == 0.0);
    CHECK_FALSE(h.bonded());
}

TEST_CASE("A neck loaded exactly at its strength holds, beyond it breaks", "[solid][bond][hard]") {
    const Bridge bridge{SurfaceDiffusion{}, parameters()};
    const BridgeHistory h0 = grown(bridge, 973.0, 3600.0);
    REQUIRE(h0.bonded());
    const double x = h0.neck_radius;
    const double strength = 20e6 * 9 * std::numbers::pi * x * x; // Eq. 2.19, 9 necks
    CHECK(bridge.tensile_strength(h0) == Approx(strength).epsilon(1e-14));
    const Contact<3> c = iron_pair(-1e-9);

    SECTION("tension (Eq. 3.27)") {
        BridgeHistory h = h0;
        bridge.update(c, h, bridge.step(0.0, 973.0), loaded(-bridge.tensile_strength(h), 0.0));
        CHECK(h.bonded());
        bridge.update(c, h, bridge.step(0.0, 973.0),
                      loaded(-std::nextafter(bridge.tensile_strength(h), 1.0), 0.0));
        CHECK_FALSE(h.bonded());
    }
    SECTION("shear (Eq. 3.28, with sigma_t)") {
        BridgeHistory h = h0;
        bridge.update(c, h, bridge.step(0.0, 973.0), loaded(0.0, strength));
        CHECK(h.bonded());
        bridge.update(c, h, bridge.step(0.0, 973.0), loaded(0.0, 1.001 * strength));
        CHECK_FALSE(h.bonded());
        CHECK(h.neck_radius == 0.0); // all nine necks at once
    }
    SECTION("shear with friction's share: sigma_t A + mu F_n") {
        const Bridge rubbing{SurfaceDiffusion{}, parameters(0.3)};
        BridgeHistory h = h0;
        bridge.update(c, h, bridge.step(0.0, 973.0), loaded(1e-3, strength + 0.3e-3));
        CHECK_FALSE(h.bonded()); // mu = 0: the neck alone
        h = h0;
        rubbing.update(c, h, rubbing.step(0.0, 973.0), loaded(1e-3, strength + 0.29e-3));
        CHECK(h.bonded());
        rubbing.update(c, h, rubbing.step(0.0, 973.0), loaded(1e-3, strength + 0.31e-3));
        CHECK_FALSE(h.bonded());
    }
    SECTION("compression never breaks it") {
        BridgeHistory h = h0;
        bridge.update(c, h, bridge.step(0.0, 973.0), loaded(1e3, 0.0));
        CHECK(h.bonded());
    }
}

TEST_CASE("A bridge that breaks, and the pair re-contacts: a new neck from zero",
          "[solid][bond][hard]") {
    const Bridge bridge{SurfaceDiffusion{}, parameters()};
    const SinteringStep hour = bridge.step(3600.0, 973.0);
    const double fresh = grown(bridge, 973.0, 3600.0).neck_radius;

    SECTION("broken in tension while apart") {
        BridgeHistory h = grown(bridge, 973.0, 3600.0);
        const Contact<3> apart = iron_pair(1e-6);
        bridge.update(apart, h, hour, loaded(-1.0, 0.0));
        CHECK_FALSE(h.bonded());
        CHECK(h.contact_time == 0.0);
        // The released spring energy is dissipated at the next interact.
        CHECK(bridge.respond(apart, h, 1e-6).dissipated_energy == Approx(0.5 * 800.0 * 1e-12));
        CHECK(bridge.respond(apart, h, 1e-6).dissipated_energy == 0.0);
        bridge.update(iron_pair(-1e-8), h, hour, Interaction<3>{});
        CHECK(h.neck_radius == Approx(fresh).epsilon(1e-12));
    }
    SECTION("broken in shear while touching: no new neck until the surfaces part") {
        BridgeHistory h = grown(bridge, 973.0, 3600.0);
        const Contact<3> touching = iron_pair(-1e-8);
        bridge.update(touching, h, hour, loaded(0.0, 1.0));
        CHECK_FALSE(h.bonded());
        bridge.update(touching, h, hour, Interaction<3>{});
        CHECK(h.neck_radius == 0.0);
        bridge.update(iron_pair(1e-8), h, hour, Interaction<3>{}); // they part
        bridge.update(touching, h, hour, Interaction<3>{});        // and meet again
        CHECK(h.neck_radius == Approx(fresh).epsilon(1e-12));
        CHECK(h.contact_time == 3600.0);
    }
}

TEST_CASE("Inside a ContactLaw: tension spring, no sliding, reach", "[solid][bond][law]") {
    using Law = ContactLaw<LinearSpringDashpot, Coulomb, Bridge>;
    const Law law{LinearSpringDashpot{800.0, 0.9}, Coulomb{0.3},
                  Bridge{SurfaceDiffusion{}, parameters()}};
    Law::History<3> h;
    const double dt = 1e-6;
    // Rest in contact at 1273 K for a second: the necks grow.
    const Contact<3> resting = iron_pair(-1e-8);
    const SinteringStep step = law.part<2>().step(1.0, 1273.0);
    Interaction<3> f = law.interact(resting, h, dt);
    law.update(resting, h, step, f);
    const auto& hb = std::get<2>(h.parts);
    REQUIRE(hb.bonded());
    // Pulled 1 um apart: the bond's spring pulls i towards j with k_b gap.
    const Contact<3> pulled = iron_pair(1e-6);
    f = law.interact(pulled, h, dt);
    CHECK(f.normal_force == Approx(-800.0 * 1e-6));
    CHECK(f.force.x() == Approx(800.0 * 1e-6)); // on i, towards j (+x)
    CHECK(f.stored_energy == Approx(0.5 * 800.0 * 1e-12));
    // Sheared hard while compressed: the Coulomb limit is lifted (infinite friction).
    Law::History<3> hs = h;
    const Contact<3> sheared = iron_pair(-1e-8, Vec<3>{0.0, 10.0, 0.0});
    f = law.interact(sheared, hs, dt);
    CHECK_FALSE(f.sliding);
    CHECK(std::abs(f.force.y()) > 0.3 * std::abs(f.normal_force));
    // Reach: the full-grown bond (x = a = 10 um, 9 necks) at 20 MPa over k_b.
    CHECK(law.reach(radius, radius) == Approx(20e6 * 9 * std::numbers::pi * 1e-10 / 800.0));
}

TEST_CASE("A neck bound from the summed growth coefficients holds every neck, and its reach",
          "[solid][bond][reach]") {
    // Contacts that touch for a while, in steps at a changing temperature, some of them young
    // collisions credited less than dt (the linear-spring clock): every neck stays below
    // neck_radius_bound(x0, sum C dt), which is the neck itself for a contact credited in full
    // (real time), until it caps at a. reach_at(x) is the gap at which necks of radius x break.
    const Bridge real_time{SurfaceDiffusion{}, parameters()};
    SolidBridgeParameters collisions = parameters();
    collisions.clock = CollisionClock::linear_spring(iron().elastic, 800.0);
    const Bridge young{SurfaceDiffusion{}, collisions};
    const double a = 10e-6;
    BridgeHistory full, credited;
    double growth_time = 0.0, x0 = 0.0;
    bool capped = false;
    for (int k = 0; k < 20000; ++k) {
        // A young collision's microseconds first, then up to a full-grown neck in a year.
        const double dt = k < 5000 ? 1e-9 : 2e3;
        const double temperature = 1000.0 + 273.0 * (k % 7) / 6.0;
        const SinteringStep step = real_time.step(dt, temperature);
        const Contact<3> c = iron_pair(-1e-8, Vec<3>{1e-2, 0.0, 0.0}); // approaching
        real_time.update(c, full, step, Interaction<3>{});
        young.update(c, credited, step, Interaction<3>{});
        growth_time += step.coefficient * dt;
        const double bound = real_time.neck_radius_bound(x0, growth_time, radius, radius);
        REQUIRE(bound <= a);
        CHECK(full.neck_radius <= bound * (1.0 + 1e-9)); // neck_radius_of: a Newton step
        CHECK(full.neck_radius >= bound * (1.0 - 1e-9));
        CHECK(credited.neck_radius <= bound * (1.0 + 1e-9));
        capped = capped || bound == a;
        if (k == 4999) { // a bound from a later start holds too
            REQUIRE(credited.sintering_time < 0.5 * full.sintering_time); // credited less than dt
            x0 = credited.neck_radius;
            growth_time = 0.0;
            full = credited;
        }
    }
    CHECK(capped);
    CHECK(full.neck_radius == Approx(a).epsilon(1e-9)); // neck_radius_of, as above
    CHECK(real_time.reach_at(full.neck_radius) == Approx(real_time.reach(radius, radius)));
    const BridgeHistory h = grown(real_time, 1273.0, 10.0);
    CHECK(real_time.reach_at(h.neck_radius) ==
          Approx(real_time.tensile_strength(h) / 800.0).epsilon(1e-12));
    CHECK(real_time.reach_at(0.0) == 0.0);
}

namespace {
// Hertz impact by RK4: m x'' = -K x^(3/2), x(0) = 0, x'(0) = v; the time x returns to 0.
double integrated_hertz_duration(double m, double k, double v) {
    const double scale = std::pow(m * m / (k * k * v), 0.2);
    const double h = scale / 20000.0;
    double x = 0.0, u = v, t = 0.0;
    const auto acc = [&](double y) {
        return y > 0.0 ? -k / m * y * std::sqrt(y) : 0.0;
    };
    for (;;) {
        const double k1x = u, k1u = acc(x);
        const double k2x = u + 0.5 * h * k1u, k2u = acc(x + 0.5 * h * k1x);
        const double k3x = u + 0.5 * h * k2u, k3u = acc(x + 0.5 * h * k2x);
        const double k4x = u + h * k3u, k4u = acc(x + h * k3x);
        const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double un = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
        if (xn <= 0.0 && t > 0.0)
            return t + h * x / (x - xn);
        x = xn;
        u = un;
        t += h;
    }
}
} // namespace

TEST_CASE("Real collision duration: Hertz, Appendix B and the printed Eq. 3.25", "[solid][clock]") {
    const ElasticMaterial fe = iron().elastic;
    const double d = 2.0 * radius, v = 0.5;
    const double m = sphere_mass(radius, fe.density);
    // Appendix B, Eq. B.1: k_n = sqrt(d) E / (3 (1 - nu^2)) = 4/3 E* sqrt(R*) for equal spheres.
    const double k_n =
        std::sqrt(d) * fe.youngs_modulus / (3.0 * (1.0 - fe.poisson_ratio * fe.poisson_ratio));
    const double e_star = effective_youngs_modulus(fe, fe);
    CHECK(k_n == Approx(4.0 / 3.0 * e_star * std::sqrt(radius / 2.0)));
    const HertzMindlin real{fe, fe, 1.0};
    const double hertz = real.contact_duration(m / 2.0, radius / 2.0, v);
    CHECK(hertz == Approx(integrated_hertz_duration(m / 2.0, k_n, v)).epsilon(1e-5));
    // Analytic: 3.2181 (m*^2 / (k^2 v))^(1/5) = 2.4388 (m^2 / (k^2 v))^(1/5): ~1.02 us here.
    CHECK(hertz == Approx(2.43884 * std::pow(m * m / (k_n * k_n * v), 0.2)).epsilon(1e-5));
    CHECK(hertz == Approx(1.01926e-6).epsilon(1e-4));
    // The printed Eq. 3.25 (1.15, with Eq. 3.26's 1 - nu) gives 0.427 of it.
    const double printed =
        mikami_printed_collision_duration(m, v, fe.youngs_modulus, fe.poisson_ratio, d);
    CHECK(printed / hertz == Approx(0.42720).epsilon(1e-4));
}

TEST_CASE("The collision clock credits real collision time", "[solid][clock]") {
    const ElasticMaterial fe = iron().elastic;
    const CollisionClock clock = CollisionClock::linear_spring(fe, 800.0);
    const double m = sphere_mass(radius, fe.density);
    const double m_star = m / 2.0, r_star = radius / 2.0, v = 0.5;
    const CollisionClock::Start s = clock.start(m_star, r_star, v);
    const double soft = std::numbers::pi * std::sqrt(m_star / 800.0);
    const double real = HertzMindlin{fe, fe, 1.0}.contact_duration(m_star, r_star, v);
    CHECK(s.collision_duration == Approx(soft));
    CHECK(s.time_ratio == Approx(real / soft));
    // A collision stepped through its soft duration is credited the real one.
    const int steps = 997;
    double credited = 0.0, t = 0.0;
    for (int k = 0; k < steps; ++k, t += soft / steps)
        credited += CollisionClock::credited(s, t, soft / steps);
    CHECK(credited == Approx(real).epsilon(1e-9));
    // A contact lasting 10 s is credited 10 s less (t_soft - t_real).
    CHECK(CollisionClock::credited(s, 0.0, 10.0) == Approx(10.0 - (soft - real)));
    // Touching without approach: enduring, real time.
    CHECK(clock.start(m_star, r_star, 0.0).time_ratio == 1.0);
    CHECK(CollisionClock::credited(clock.start(m_star, r_star, -1.0), 0.0, 1e-6) == 1e-6);
    CHECK_FALSE(CollisionClock::real_time().corrects());

    // In the bridge: a head-on collision grows the neck of the real duration only.
    SolidBridgeParameters p = parameters();
    p.clock = clock;
    const Bridge corrected{SurfaceDiffusion{}, p};
    const Bridge uncorrected{SurfaceDiffusion{}, parameters()};
    BridgeHistory hc, hu;
    const Contact<3> hit = iron_pair(-1e-9, Vec<3>{v, 0.0, 0.0});
    const SinteringStep step = corrected.step(soft / steps, 1273.0);
    for (int k = 0; k < steps; ++k) {
        corrected.update(hit, hc, step, Interaction<3>{});
        uncorrected.update(hit, hu, step, Interaction<3>{});
    }
    CHECK(hc.sintering_time == Approx(real).epsilon(1e-9));
    CHECK(hu.sintering_time == Approx(soft).epsilon(1e-9));
    CHECK(hc.neck_radius / hu.neck_radius == Approx(std::pow(real / soft, 1.0 / 7.0)));
}

TEST_CASE("2D beds and walls: a smooth wall contact sinters with a = the sphere's radius",
          "[solid][bond][law]") {
    using Law = ContactLaw<LinearSpringDashpot, Coulomb, Bridge>;
    SolidBridgeParameters p = parameters();
    p.roughness = Roughness::smooth();
    const Law law{LinearSpringDashpot{800.0, 0.9}, Coulomb{0.3}, Bridge{SurfaceDiffusion{}, p}};
    const double m = sphere_mass(radius, 7800.0);
    const Wall<2> floor{Vec<2>::Zero(), Vec<2>{0.0, 1.0}};
    const Contact<2> resting =
        sphere_wall<2>(Vec<2>{0.0, radius - 1e-8}, Vec<2>::Zero(), 0.0, radius, m, floor);
    Law::History<2> h;
    const Interaction<2> f = law.interact(resting, h, 1e-6);
    law.update(resting, h, law.part<2>().step(3600.0, 1123.0), f);
    // One neck of the sphere's curvature (Kuczynski's sphere on a plate): Eq. 2.15 by hand,
    // x = 7.98866 um at 1123 K, 1 h, a = 100 um.
    CHECK(std::get<2>(h.parts).neck_radius == Approx(7.988655e-6).epsilon(1e-6));
    // Lifted 1 um off the wall, the bond pulls the sphere back down (-y).
    const Contact<2> lifted =
        sphere_wall<2>(Vec<2>{0.0, radius + 1e-6}, Vec<2>::Zero(), 0.0, radius, m, floor);
    const Interaction<2> g = law.interact(lifted, h, 1e-6);
    CHECK(g.force.y() == Approx(-800.0 * 1e-6));
    CHECK(law.reach(radius, std::numeric_limits<double>::infinity()) ==
          Approx(20e6 * std::numbers::pi * radius * radius / 800.0));
}

TEST_CASE("A sintered sphere pulled off a wall lets go at sigma_n A", "[solid][bond][law]") {
    // Quasi-static pull: a load ramped over 500 spring periods on a sphere bonded to a wall.
    using Law = ContactLaw<LinearSpringDashpot, Coulomb, Bridge>;
    const Law law{LinearSpringDashpot{800.0, 0.5}, Coulomb{0.3},
                  Bridge{SurfaceDiffusion{}, parameters()}};
    const Bridge& bridge = law.part<2>();
    const double m = sphere_mass(radius, 7800.0), dt = 1e-6;
    const Wall<3> floor{Vec<3>::Zero(), Vec<3>{0.0, 1.0, 0.0}};
    Vec<3> x{0.0, radius - 1e-8, 0.0}, v = Vec<3>::Zero();
    const auto contact = [&] {
        return sphere_wall<3>(x, v, Spin<3>::Zero(), radius, m, floor);
    };
    Law::History<3> h;
    Contact<3> c = contact();
    law.update(c, h, bridge.step(10.0, 1273.0), law.interact(c, h, dt)); // 10 s at rest
    const double strength = bridge.tensile_strength(std::get<2>(h.parts));
    REQUIRE(strength > 0.0);
    const double ramp = 0.02; // s; the spring's period is 2 pi sqrt(m / k) = 4.0e-5 s
    const SinteringStep step = bridge.step(dt, 1273.0);
    double load_at_break = 0.0, strength_at_break = 0.0;
    for (int k = 0; k * dt < ramp; ++k) {
        const double load = 2.0 * strength * k * dt / ramp;
        c = contact();
        const Interaction<3> f = law.interact(c, h, dt);
        const double held = bridge.tensile_strength(std::get<2>(h.parts));
        law.update(c, h, step, f);
        if (!std::get<2>(h.parts).bonded()) {
            load_at_break = load;
            strength_at_break = held;
            break;
        }
        v += (f.force + Vec<3>{0.0, load, 0.0}) / m * dt;
        x += v * dt;
    }
    REQUIRE(load_at_break > 0.0);
    // The neck kept growing during the pull, by (0.02 s / 10 s) / 3.5 in strength at most.
    CHECK(strength_at_break == Approx(strength).epsilon(1e-3));
    CHECK(load_at_break == Approx(strength_at_break).epsilon(0.01));
    // Until then the sphere hung on the bond's spring: the gap is its stretch sigma_n A / k_b.
    CHECK(c.gap == Approx(strength_at_break / 800.0).epsilon(0.02));
}

namespace {
double squared_spin(double w) {
    return w * w;
}
double squared_spin(const Vec<3>& w) {
    return w.squaredNorm();
}

// Two iron spheres bonded by a second at 1273 K, then left to rattle across gap 0 (e = 1, no
// friction losses while bonded, the bond never overloaded): velocity Verlet with rotation, as
// a DEM code steps them. Returns the largest |E / E0 - 1| over the run, E = kinetic + stored.
template <int Dim>
double bonded_rattle_energy_error(const Vec<Dim>& relative_velocity, const Spin<Dim>& spin_j) {
    using Law = ContactLaw<LinearSpringDashpot, Coulomb, Bridge>;
    SolidBridgeParameters p = parameters();
    p.normal_strength = 4e6; // Table 3.8
    p.shear_strength = 1.6e7;
    const Law law{LinearSpringDashpot{800.0, 1.0}, Coulomb{0.3}, Bridge{SurfaceDiffusion{}, p}};
    const double m = sphere_mass(radius, 7800.0), inertia = sphere_inertia(radius, m);
    Vec<Dim> x[2] = {Vec<Dim>::Zero(), Vec<Dim>::Unit(0) * (2 * radius - 1e-9)};
    Vec<Dim> v[2] = {Vec<Dim>::Zero(), relative_velocity};
    Spin<Dim> w[2] = {zero_spin<Dim>(), spin_j};
    typename Law::template History<Dim> h;
    const auto contact = [&] {
        return sphere_sphere<Dim>(x[0], x[1], v[0], v[1], w[0], w[1], radius, radius, m, m);
    };
    const Interaction<Dim> rest = law.interact(contact(), h, 1e-6);
    law.update(contact(), h, law.template part<2>().step(1.0, 1273.0), rest);
    REQUIRE(std::get<2>(h.parts).bonded());

    const double dt = 1e-7;
    const SinteringStep cold{dt, 0.0, 0.0}; // no growth: the bond stays as it is
    Interaction<Dim> f = law.interact(contact(), h, dt);
    law.update(contact(), h, cold, f);
    const auto energy = [&] {
        double e = f.stored_energy;
        for (int i = 0; i < 2; ++i)
            e += 0.5 * m * v[i].squaredNorm() + 0.5 * inertia * squared_spin(w[i]);
        return e;
    };
    const double e0 = energy();
    double worst = 0.0;
    const auto kick = [&] {
        v[0] += 0.5 * dt / m * f.force;
        v[1] -= 0.5 * dt / m * f.force;
        w[0] += 0.5 * dt / inertia * f.torque_i;
        w[1] += 0.5 * dt / inertia * f.torque_j;
    };
    long apart = 0;
    for (int s = 0; s < 200000; ++s) { // 0.02 s: ~700 rattles
        kick();
        for (int i = 0; i < 2; ++i)
            x[i] += dt * v[i];
        f = law.interact(contact(), h, dt);
        law.update(contact(), h, cold, f);
        kick();
        REQUIRE(std::get<2>(h.parts).bonded());
        apart += !f.touching;
        worst = std::max(worst, std::abs(energy() / e0 - 1.0));
    }
    CHECK(apart > 50000); // in tension for a good part of the run
    return worst;
}
} // namespace

TEST_CASE("A bonded pair rattling across gap 0 keeps its energy, also sheared and spun",
          "[solid][bond][law][energy]") {
    // The shear a bond carries in tension is a spring too (k_b). Held at a constant force
    // instead, it did work on the pair whenever the surfaces slid apart: 5e6 times the pair's
    // energy after 0.02 s of the 2D case below, until the bond broke.
    CHECK(bonded_rattle_energy_error<2>(Vec<2>{5e-4, 0.0}, 0.0) < 1e-3);
    CHECK(bonded_rattle_energy_error<2>(Vec<2>{5e-4, 5e-4}, 0.0) < 1e-3);
    CHECK(bonded_rattle_energy_error<2>(Vec<2>{3e-3, 2e-3}, 100.0) < 1e-3);
    CHECK(bonded_rattle_energy_error<3>(Vec<3>{5e-4, 5e-4, -3e-4}, Spin<3>{0.0, 0.0, 50.0}) < 1e-3);
    CHECK(bonded_rattle_energy_error<3>(Vec<3>{3e-3, 0.0, 2e-3}, Spin<3>{80.0, -30.0, 0.0}) < 1e-3);
}
