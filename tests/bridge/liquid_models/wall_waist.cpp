// Sphere-wall bridges whose waist lies beyond the sphere's contact line (phi + theta > 90 deg:
// the meridian falls monotonically from the wall to the sphere), the large volumes near contact
// at 55-60 deg, solved in the tangent-angle chart (laplace_young.hpp, angle_member). Checked
// against an independent odeint integration of Eq. 2.1 started on the sphere, the volume, the
// solver's own finer quadrature, the surface energy's derivative and the continuity of F(h)
// through the transition phi + theta = 90 deg, where the waist sits on the contact line.
#include <cohesive/bridge/liquid/laplace_young.hpp>

#include "meridian.hpp"

#include <boost/numeric/odeint.hpp>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

using namespace cohesive;

namespace {

using meridian::cap;
using meridian::deg;
using meridian::pi;
const auto sw = BridgeGeometry::sphere_wall;

bool waist_beyond_contact(const LaplaceYoungBridge& b, double theta) {
    return b.filling_angle + theta > 0.5 * pi;
}

// The meridian where it meets the wall x = 0: radius, inclination alpha (x towards the sphere),
// pi * integral of y^2 dx and the liquid-vapour area from the wall to the sphere.
struct AtWall {
    double y, alpha, volume, area;
};

// Integrates Eq. 2.1 in arc length, d(alpha)/ds = 2 H + cos(alpha) / y, from the sphere's
// contact line of the bridge b (the sphere's lowest point at x = h^, the contact at
// x = h^ + 1 - cos(phi), y = sin(phi), inclination pi/2 - phi - theta) back towards the wall
// until x = 0.
AtWall integrate_to_wall(const LaplaceYoungBridge& b, double theta) {
    namespace odeint = boost::numeric::odeint;
    using State = std::array<double, 5>; // x, y, alpha, volume, area
    const double h = b.mean_curvature_hat;
    // s runs from the sphere to the wall: every derivative of the forward profile flips sign,
    // the volume and the area accumulate.
    const auto rhs = [h](const State& u, State& du, double) {
        du[0] = -std::cos(u[2]);
        du[1] = -std::sin(u[2]);
        du[2] = -(2.0 * h + std::cos(u[2]) / u[1]);
        du[3] = pi * u[1] * u[1] * std::cos(u[2]);
        du[4] = 2.0 * pi * u[1];
    };
    const double phi = b.filling_angle;
    State u{b.gap_hat + 1.0 - std::cos(phi), std::sin(phi), 0.5 * pi - phi - theta, 0.0, 0.0};
    auto stepper = odeint::make_dense_output(1e-13, 1e-13, odeint::runge_kutta_dopri5<State>());
    stepper.initialize(u, 0.0, 1e-4);
    while (stepper.current_state()[0] > 0.0)
        stepper.do_step(rhs);
    double a = stepper.previous_time(), c = stepper.current_time();
    State mid{};
    for (int i = 0; i < 100; ++i) {
        const double m = 0.5 * (a + c);
        stepper.calc_state(m, mid);
        (mid[0] > 0.0 ? a : c) = m;
    }
    stepper.calc_state(0.5 * (a + c), mid);
    return {mid[1], mid[2], mid[3], mid[4]};
}

// Surface energy / (gamma R^2) at gap h^ from the ODE's area: liquid-vapour area minus
// cos(theta) times the wetted cap and the wetted disc on the wall (Young).
double surface_energy(const LaplaceYoungSolver& s, double h) {
    const auto b = s.at_gap(h);
    const auto w = integrate_to_wall(b, s.contact_angle());
    const double wetted = 2.0 * pi * (1.0 - std::cos(b.filling_angle)) + pi * w.y * w.y;
    return w.area - std::cos(s.contact_angle()) * wetted;
}

// The gap where the family crosses phi + theta = 90 deg (bisection on the stable branch).
double transition_gap(const LaplaceYoungSolver& s) {
    double a = 0.0, b = s.rupture_gap_hat();
    for (int i = 0; i < 50; ++i) {
        const double m = 0.5 * (a + b);
        (waist_beyond_contact(s.at_gap(m), s.contact_angle()) ? a : b) = m;
    }
    return 0.5 * (a + b);
}

} // namespace

TEST_CASE("Exact sphere-wall bridge, waist beyond the contact: the ODE from the sphere meets "
          "the wall at theta with the solved radius and volume",
          "[liquid_models][exact][waist]") {
    // At 55 deg the waist of V^ = 0.1 stays in the liquid down to contact (phi + theta =
    // 89.7 deg there), and its family was refused before the tangent-angle chart.
    for (const double v : {0.03, 0.1})
        for (const double theta : {55 * deg, 57.5 * deg, 60 * deg}) {
            const LaplaceYoungSolver solver(sw, v, theta);
            const double hc = solver.rupture_gap_hat(), ht = transition_gap(solver);
            INFO("V^ = " << v << ", theta = " << theta / deg << ", h_t = " << ht);
            if (v == 0.1) // from 57.5 deg contact is beyond the transition, the fold before it
                CHECK(waist_beyond_contact(solver.at_gap(0.0), theta) == (theta > 55 * deg));
            CHECK_FALSE(waist_beyond_contact(solver.fold(), theta));
            for (const double h :
                 {0.0, 0.3 * ht, 0.9 * ht, 0.999 * ht, 1.001 * ht, 1.1 * ht, 0.5 * hc, 0.95 * hc}) {
                const auto b = solver.at_gap(h);
                REQUIRE(b.status == BridgeStatus::bridge);
                const auto w = integrate_to_wall(b, theta);
                INFO("h^ = " << h << ", waist beyond the contact "
                             << waist_beyond_contact(b, theta));
                CHECK(w.alpha == Approx(theta - 0.5 * pi).margin(1e-8)); // slope theta at the wall
                CHECK(w.y == Approx(b.wall_radius_hat).epsilon(1e-9));
                CHECK(w.volume - cap(b.filling_angle) == Approx(v).epsilon(1e-8));
                CHECK(b.volume_hat == Approx(v).epsilon(1e-10));
                CHECK(b.gap_hat == Approx(h).margin(1e-12));
            }
        }
}

TEST_CASE("Exact sphere-wall bridge, waist beyond the contact: force and rupture gap converge "
          "(standard vs fine quadrature)",
          "[liquid_models][exact][waist]") {
    for (const double theta : {55 * deg, 57.5 * deg, 60 * deg}) {
        const LaplaceYoungSolver a(sw, 0.1, theta);
        const LaplaceYoungSolver b(sw, 0.1, theta, Quadrature::fine);
        const double ht = transition_gap(a);
        INFO("theta = " << theta / deg);
        CHECK(a.rupture_gap_hat() == Approx(b.rupture_gap_hat()).epsilon(1e-10));
        for (const double h : {0.0, 0.5 * ht, 0.999 * ht, 1.001 * ht, 0.5 * a.rupture_gap_hat()})
            CHECK(a.at_gap(h).force_hat == Approx(b.at_gap(h).force_hat).epsilon(1e-10));
    }
}

TEST_CASE("Exact sphere-wall bridge, waist beyond the contact: the pull is the derivative of "
          "the surface energy at constant volume",
          "[liquid_models][exact][waist]") {
    // Virtual work, F^ = (1/pi) dE^/dh^, with the area of the independent ODE integration.
    for (const double theta : {57.5 * deg, 60 * deg}) {
        const LaplaceYoungSolver s(sw, 0.1, theta);
        const double ht = transition_gap(s), dh = 1e-4 * s.rupture_gap_hat();
        for (const double h : {0.2 * ht, 0.7 * ht, ht, 1.5 * ht}) {
            const double de = (surface_energy(s, h + dh) - surface_energy(s, h - dh)) / (2 * dh);
            INFO("theta = " << theta / deg << ", h^ = " << h << " (h_t = " << ht << ")");
            CHECK(de / pi == Approx(s.at_gap(h).force_hat).epsilon(1e-6));
        }
    }
}

TEST_CASE("Exact sphere-wall bridge: F(h) is continuous and falls through the transition where "
          "the waist leaves the liquid",
          "[liquid_models][exact][waist]") {
    for (const double theta : {57.5 * deg, 60 * deg}) {
        const LaplaceYoungSolver s(sw, 0.1, theta);
        const double ht = transition_gap(s);
        // A smooth grid from contact to 2 h_t: a jump to another root shows as one step much
        // larger than its neighbours.
        constexpr int n = 80;
        std::vector<double> force;
        for (int i = 0; i <= n; ++i)
            force.push_back(s.at_gap(2.0 * ht * i / n).force_hat);
        INFO("theta = " << theta / deg << ", h_t = " << ht);
        for (int i = 1; i < n; ++i) {
            const double step = force[i] - force[i + 1];
            CHECK(step > 0.0);
            CHECK(step < 1.5 * (force[i - 1] - force[i]));
        }
        // The parameter is continuous: the members just below and above cos(theta) (named by
        // their waist, and by their contact radius) are the same bridge to first order in the
        // 1e-7 step.
        const double y = std::cos(theta);
        const auto below = s.member(y * (1 - 1e-7)), above = s.member(y * (1 + 1e-7));
        REQUIRE(below);
        REQUIRE(above);
        CHECK_FALSE(waist_beyond_contact(*below, theta));
        CHECK(waist_beyond_contact(*above, theta));
        CHECK(below->force_hat == Approx(above->force_hat).epsilon(1e-5));
        CHECK(below->gap_hat == Approx(above->gap_hat).margin(1e-6));
        CHECK(below->filling_angle == Approx(above->filling_angle).epsilon(1e-5));
        // Inside the 5 % below cos(theta) where members are found by their waist in the
        // tangent-angle chart, the (neck, filling angle) chart still closes at 4 % below: the
        // two independent charts give the same bridge.
        const auto by_neck = s.wall_member(0.96 * y), by_waist = s.member(0.96 * y);
        REQUIRE(by_neck);
        REQUIRE(by_waist);
        CHECK(by_neck->force_hat == Approx(by_waist->force_hat).epsilon(1e-10));
        CHECK(by_neck->gap_hat == Approx(by_waist->gap_hat).epsilon(1e-10));
        CHECK(by_neck->filling_angle == Approx(by_waist->filling_angle).epsilon(1e-10));
    }
}
