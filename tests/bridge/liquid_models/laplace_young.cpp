// The exact Laplace-Young solver (Mikami 1998, Eqs. 2.1-2.7) against an independent integration
// of the differential equation, its own finer quadrature, the small-volume limits and the
// published rupture-gap fit of Lian et al. (1993).
#include <cohesive/bridge/liquid/laplace_young.hpp>
#include <cohesive/bridge/liquid/rupture_work.hpp>

#include "meridian.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

using namespace cohesive;

namespace {

using meridian::cap;
using meridian::deg;
using meridian::integrate_to_radius;
using meridian::pi;
using meridian::State;
const auto ss = BridgeGeometry::sphere_sphere;
const auto sw = BridgeGeometry::sphere_wall;

} // namespace

TEST_CASE("Exact bridge: an independent ODE integration of Eq. 2.1 meets the sphere as solved",
          "[liquid_models][exact]") {
    for (const double v : {1e-5, 1e-3, 0.05})
        for (const double theta : {0.0, 30 * deg, 60 * deg}) {
            if (v == 0.05 && theta == 60 * deg)
                continue; // outside the solver's domain (checked below)
            const LaplaceYoungSolver solver(ss, v, theta);
            for (const double u : {0.0, 0.5, 0.95}) {
                const auto b = solver.at_gap(u * solver.rupture_gap_hat());
                REQUIRE(b.status == BridgeStatus::bridge);
                const double phi = b.filling_angle;
                const State c = integrate_to_radius(b.mean_curvature_hat, b.neck_radius_hat,
                                                    std::sin(phi), 1.0);
                INFO("V^ = " << v << ", theta = " << theta << ", h^ = " << b.gap_hat);
                // The contact angle with the sphere, the sphere's position, the volume.
                CHECK(c[2] == Approx(0.5 * pi - phi - theta).margin(1e-9));
                CHECK(c[0] == Approx(1.0 + 0.5 * b.gap_hat - std::cos(phi)).epsilon(1e-9));
                CHECK(2.0 * (c[3] - cap(phi)) == Approx(v).epsilon(1e-8));
                CHECK(b.volume_hat == Approx(v).epsilon(1e-10));
                // F^ = 2 y0 (H y0 + 1), Eq. 2.7.
                CHECK(b.force_hat == Approx(2.0 * b.neck_radius_hat *
                                            (b.mean_curvature_hat * b.neck_radius_hat + 1.0))
                                         .epsilon(1e-12));
            }
        }
}

// Whether the wall meets the profile past its steepest point (negative curvature, the wall's
// radius beyond y* = sqrt(C / -H^), where y cos(alpha) = C - H^ y^2 makes cos(alpha) least).
bool wall_past_steepest(const LaplaceYoungBridge& b) {
    const double h = b.mean_curvature_hat, c = 0.5 * b.force_hat;
    return h < 0.0 && b.wall_radius_hat > std::sqrt(c / -h);
}

TEST_CASE("Exact sphere-wall bridge: the ODE meets the wall at theta and the sphere at theta",
          "[liquid_models][exact]") {
    // 45 and 50 deg: near the fold the wall meets the profile past its steepest point.
    for (const double v : {1e-4, 1e-2})
        for (const double theta : {0.0, 20 * deg, 45 * deg, 50 * deg}) {
            const LaplaceYoungSolver solver(sw, v, theta);
            // u = 1: the fold; from 40 deg the last bridges meet the wall past the steepest point.
            CHECK(wall_past_steepest(solver.fold()) == (theta > 35 * deg));
            for (const double u : {0.0, 0.6, 0.95, 0.999, 1.0}) {
                const auto b =
                    u < 1.0 ? solver.at_gap(u * solver.rupture_gap_hat()) : solver.fold();
                REQUIRE(b.status == BridgeStatus::bridge);
                const double phi = b.filling_angle;
                const double h = b.mean_curvature_hat, y0 = b.neck_radius_hat;
                const State c = integrate_to_radius(h, y0, std::sin(phi), 1.0);
                const State w = integrate_to_radius(h, y0, b.wall_radius_hat, -1.0);
                INFO("V^ = " << v << ", theta = " << theta << ", h^ = " << b.gap_hat);
                CHECK(c[2] == Approx(0.5 * pi - phi - theta).margin(1e-9));
                CHECK(w[2] == Approx(0.5 * pi - theta).margin(1e-8)); // seen from the wall
                CHECK(c[0] - w[0] == Approx(b.gap_hat + 1.0 - std::cos(phi)).epsilon(1e-9));
                CHECK(c[3] + w[3] - cap(phi) == Approx(v).epsilon(1e-8));
            }
        }
}

TEST_CASE("Exact sphere-wall bridge: F(h) is continuous and falls along the family through the "
          "crossover to the far wall point (theta 40-50 deg)",
          "[liquid_models][exact]") {
    // A switch to another family of roots shows as a step in F much larger than the steps on
    // either side of it on a smooth gap grid (the force itself falls smoothly to the fold).
    for (const double v : {1e-4, 0.1})
        for (const double theta : {40 * deg, 50 * deg}) {
            const LaplaceYoungSolver solver(sw, v, theta);
            constexpr int n = 60;
            std::vector<double> force;
            for (int i = 0; i <= n; ++i) {
                const double u = 1.0 - std::pow(1.0 - static_cast<double>(i) / n, 2.0);
                const auto b = i == n ? solver.fold() : solver.at_gap(u * solver.rupture_gap_hat());
                REQUIRE(b.status == BridgeStatus::bridge);
                force.push_back(b.force_hat);
            }
            INFO("V^ = " << v << ", theta = " << theta / deg);
            for (int i = 1; i < n; ++i) {
                const double step = force[i] - force[i + 1];
                CHECK(step > 0.0);
                CHECK(step < 2.0 * std::max(force[i - 1] - force[i],
                                            i + 2 <= n ? force[i + 1] - force[i + 2] : step));
            }
        }
}

// Surface energy / (gamma R^2) of the sphere-sphere bridge at gap h^, at constant volume:
// liquid-vapour area minus cos(theta) times the wetted sphere area (Young).
double surface_energy(const LaplaceYoungSolver& s, double h) {
    const auto b = s.at_gap(h);
    const double phi = b.filling_angle, y_c = std::sin(phi);
    const laplace_young::NeckProfile p(y_c, phi + s.contact_angle(), y_c - b.neck_radius_hat);
    const double half_area =
        2.0 * pi *
        boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
            [&](double sigma) { return p.radius(sigma); }, 0.0, p.contact_arc(), 10, 1e-13);
    const double wetted = 2.0 * pi * (1.0 - std::cos(phi)); // one cap
    return 2.0 * (half_area - std::cos(s.contact_angle()) * wetted);
}

TEST_CASE("Exact bridge: the pull is the derivative of the surface energy at constant volume",
          "[liquid_models][exact]") {
    // Virtual work: separating the spheres by dh against the attractive force F costs
    // dE = F dh, so F^ = (1/pi) dE^/dh^ with E^ = E / (gamma R^2). An independent check of
    // Eq. 2.7, of its sign and of the gap geometry.
    for (const double v : {1e-4, 1e-2})
        for (const double theta : {0.0, 40 * deg}) {
            const LaplaceYoungSolver s(ss, v, theta);
            for (const double u : {0.2, 0.6}) {
                const double h = u * s.rupture_gap_hat(), dh = 1e-4 * s.rupture_gap_hat();
                const double de =
                    (surface_energy(s, h + dh) - surface_energy(s, h - dh)) / (2 * dh);
                INFO("V^ = " << v << " theta = " << theta << " u = " << u);
                CHECK(de / pi == Approx(s.at_gap(h).force_hat).epsilon(1e-6));
            }
        }
}

// Surface energy / (gamma R^2) of the sphere-wall bridge at gap h^: the liquid-vapour area from
// the wall to the sphere minus cos(theta) times the wetted cap and the wetted disc on the wall.
double wall_surface_energy(const LaplaceYoungSolver& s, double h) {
    const auto b = s.at_gap(h);
    const double phi = b.filling_angle, y_c = std::sin(phi), y_w = b.wall_radius_hat;
    const laplace_young::NeckProfile p(y_c, phi + s.contact_angle(), y_c - b.neck_radius_hat);
    const double area = 2.0 * pi *
                        boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
                            [&](double sigma) { return p.radius(sigma); }, -p.arc_to(y_w),
                            p.contact_arc(), 10, 1e-13);
    const double wetted = 2.0 * pi * (1.0 - std::cos(phi)) + pi * y_w * y_w;
    return area - std::cos(s.contact_angle()) * wetted;
}

TEST_CASE("Exact sphere-wall bridge: the pull is the derivative of the surface energy, also "
          "where the wall meets the profile past its steepest point",
          "[liquid_models][exact]") {
    for (const double v : {1e-4, 1e-2})
        for (const double theta : {20 * deg, 45 * deg, 50 * deg}) {
            const LaplaceYoungSolver s(sw, v, theta);
            // u = 0.9995 at 50 deg, V^ = 1e-2: the wall past the profile's steepest point.
            if (theta == 50 * deg && v == 1e-2)
                CHECK(wall_past_steepest(s.at_gap(0.9995 * s.rupture_gap_hat())));
            for (const double u : {0.2, 0.6, 0.97, 0.9995}) {
                const double h = u * s.rupture_gap_hat(), dh = 1e-6 * s.rupture_gap_hat();
                const double de =
                    (wall_surface_energy(s, h + dh) - wall_surface_energy(s, h - dh)) / (2 * dh);
                INFO("V^ = " << v << " theta = " << theta / deg << " u = " << u);
                CHECK(de / pi == Approx(s.at_gap(h).force_hat).epsilon(1e-6));
            }
        }
}

TEST_CASE("Exact bridge: the work to rupture is the surface energy it gains from contact to "
          "rupture",
          "[liquid_models][exact]") {
    // rupture_work_hat integrates the pull; the surface energy at constant volume is an
    // independent route to the same work: W^ = (E^(h_c) - E^(0)) / pi, E^ = E / (gamma R^2).
    for (const double v : {1e-4, 1e-2})
        for (const double theta : {0.0, 40 * deg}) {
            const LaplaceYoungSolver s(ss, v, theta);
            const double hc = s.rupture_gap_hat();
            const double w = rupture_work_hat(s);
            const double gained = surface_energy(s, (1.0 - 1e-9) * hc) - surface_energy(s, 0.0);
            INFO("V^ = " << v << " theta = " << theta / deg);
            CHECK(w == Approx(gained / pi).epsilon(1e-7));
        }
    // docs/validation.md (wet 2D bed, theta = 40 deg): at V^ = 1e-2, 40 deg takes 28 % off the
    // contact force but only 12 % off the work, its rupture gap being 1.36 times longer.
    const LaplaceYoungSolver flat(ss, 1e-2, 0.0), steep(ss, 1e-2, 40 * deg);
    CHECK(steep.at_gap(0.0).force_hat / flat.at_gap(0.0).force_hat == Approx(0.719).margin(5e-4));
    CHECK(steep.rupture_gap_hat() / flat.rupture_gap_hat() == Approx(1.361).margin(5e-4));
    CHECK(rupture_work_hat(steep) / rupture_work_hat(flat) == Approx(0.883).margin(5e-4));
}

TEST_CASE("Exact bridge: force and rupture gap converge (standard vs fine quadrature)",
          "[liquid_models][exact]") {
    // The wall also at 50 deg, V^ = 1e-2 (the fine solver at V^ = 1e-5 costs seconds), where the
    // last bridges (u = 0.9995) meet it past the steepest point.
    for (const auto g : {ss, sw})
        for (const double v : {1e-5, 1e-2})
            for (const double theta : {0.0, 30 * deg, 50 * deg}) {
                if (theta > 30 * deg && (g == ss || v < 1e-2))
                    continue;
                const LaplaceYoungSolver a(g, v, theta);
                const LaplaceYoungSolver b(g, v, theta, Quadrature::fine);
                INFO(to_string(g) << " V^ = " << v << ", theta = " << theta);
                CHECK(a.rupture_gap_hat() == Approx(b.rupture_gap_hat()).epsilon(1e-10));
                for (const double u : {0.0, 0.3, 0.9, 0.9995}) {
                    const double h = u * a.rupture_gap_hat();
                    CHECK(a.at_gap(h).force_hat == Approx(b.at_gap(h).force_hat).epsilon(1e-10));
                }
            }
}

// Barrel-shaped bridges: at large V^ and theta the profile bulges between the spheres
// (phi + theta > pi/2 at contact); stretching turns the bulge through a cylinder into a neck.
bool is_barrel(const LaplaceYoungBridge& b) {
    return b.neck_radius_hat > std::sin(b.filling_angle);
}

TEST_CASE("Exact barrel bridge: the ODE from the bulge meets the sphere as solved, and the "
          "stable branch crosses over to a neck",
          "[liquid_models][exact][barrel]") {
    for (const double theta : {62.5 * deg, 70 * deg}) {
        const LaplaceYoungSolver solver(ss, 0.1, theta);
        CHECK(is_barrel(solver.at_gap(0.0)));
        CHECK_FALSE(is_barrel(solver.fold()));
        for (const double u : {0.0, 0.02, 0.1, 0.3, 0.6, 0.95}) {
            const auto b = solver.at_gap(u * solver.rupture_gap_hat());
            REQUIRE(b.status == BridgeStatus::bridge);
            const double phi = b.filling_angle;
            const State c =
                integrate_to_radius(b.mean_curvature_hat, b.neck_radius_hat, std::sin(phi), 1.0);
            INFO("theta = " << theta / deg << ", h^ = " << b.gap_hat << ", barrel "
                            << is_barrel(b));
            CHECK(c[2] == Approx(0.5 * pi - phi - theta).margin(1e-9));
            CHECK(c[0] == Approx(1.0 + 0.5 * b.gap_hat - std::cos(phi)).epsilon(1e-9));
            CHECK(2.0 * (c[3] - cap(phi)) == Approx(0.1).epsilon(1e-8));
            CHECK(b.volume_hat == Approx(0.1).epsilon(1e-10));
            CHECK(b.force_hat ==
                  Approx(2.0 * b.neck_radius_hat * (b.mean_curvature_hat * b.neck_radius_hat + 1.0))
                      .epsilon(1e-12));
        }
    }
}

TEST_CASE("Exact barrel bridge: self-convergence, and the pull is dE/dh through the crossover",
          "[liquid_models][exact][barrel]") {
    for (const double theta : {62.5 * deg, 70 * deg}) {
        const LaplaceYoungSolver a(ss, 0.1, theta);
        const LaplaceYoungSolver b(ss, 0.1, theta, Quadrature::fine);
        INFO("theta = " << theta / deg);
        CHECK(a.rupture_gap_hat() == Approx(b.rupture_gap_hat()).epsilon(1e-10));
        for (const double u : {0.0, 0.05, 0.5, 0.9}) {
            const double h = u * a.rupture_gap_hat();
            CHECK(a.at_gap(h).force_hat == Approx(b.at_gap(h).force_hat).epsilon(1e-10));
        }
        // Virtual work in the barrel regime, and where the bulge has become a neck.
        for (const double u : {0.03, 0.1, 0.6}) {
            const double h = u * a.rupture_gap_hat(), dh = 1e-4 * a.rupture_gap_hat();
            const double de = (surface_energy(a, h + dh) - surface_energy(a, h - dh)) / (2 * dh);
            INFO("u = " << u << ", barrel " << is_barrel(a.at_gap(h)));
            CHECK(de / pi == Approx(a.at_gap(h).force_hat).epsilon(1e-6));
        }
    }
}

TEST_CASE("Exact bridge: F^ -> 2 cos(theta) (sphere-sphere), 4 cos(theta) (wall) as V^ -> 0",
          "[liquid_models][exact]") {
    for (const double theta : {0.0, 40 * deg}) {
        for (const auto g : {ss, sw}) {
            if (g == sw && theta > 30 * deg)
                continue;
            const double limit = (g == ss ? 2.0 : 4.0) * std::cos(theta);
            double previous = std::numeric_limits<double>::infinity();
            for (const double v : {1e-5, 1e-7, 1e-9}) {
                const double f = LaplaceYoungSolver(g, v, theta).at_gap(0.0).force_hat;
                const double err = std::abs(f - limit) / limit;
                INFO(to_string(g) << " theta = " << theta << " V^ = " << v << " F^ = " << f);
                CHECK(f < limit);
                CHECK(err < previous);
                previous = err;
            }
            CHECK(previous < 3e-3);
        }
    }
}

TEST_CASE("Exact rupture gap agrees with Lian et al. (1993): h_c^ = (1 + theta/2) V^(1/3)",
          "[liquid_models][exact]") {
    // Lian et al. fitted their own Laplace-Young solutions (sphere-sphere, full gap) to a few
    // percent; Mikami 1998 quotes it as Eq. 2.5.
    for (const double v : {1e-4, 1e-3, 1e-2})
        for (const double theta : {0.0, 20 * deg, 40 * deg}) {
            const double lian = (1.0 + 0.5 * theta) * std::cbrt(v);
            INFO("V^ = " << v << ", theta = " << theta);
            CHECK(LaplaceYoungSolver(ss, v, theta).rupture_gap_hat() == Approx(lian).epsilon(0.05));
        }
}

TEST_CASE("Exact bridge: hard cases", "[liquid_models][exact]") {
    const LaplaceYoungSolver s(ss, 1e-3, 20 * deg);
    const double hc = s.rupture_gap_hat();
    SECTION("h = 0 exactly: a bridge at contact") {
        const auto b = s.at_gap(0.0);
        CHECK(b.status == BridgeStatus::bridge);
        CHECK(b.gap_hat == Approx(0.0).margin(1e-14));
        CHECK(b.force_hat > s.at_gap(1e-4 * hc).force_hat);
    }
    SECTION("a hair below h_c: the bridge at the fold; at and above h_c: ruptured, no force") {
        const auto below = s.at_gap(hc * (1 - 1e-9));
        CHECK(below.status == BridgeStatus::bridge);
        CHECK(below.force_hat == Approx(s.fold().force_hat).epsilon(1e-3));
        CHECK(below.neck_radius_hat >= s.fold().neck_radius_hat);
        for (const double h : {hc, hc * (1 + 1e-9), 2 * hc}) {
            const auto b = s.at_gap(h);
            CHECK(b.status == BridgeStatus::ruptured);
            CHECK(b.force_hat == 0.0);
        }
    }
    SECTION("negative gap (overlap): the bridge at contact") {
        const auto b = s.at_gap(-0.01);
        CHECK(b.status == BridgeStatus::bridge);
        CHECK(b.gap_hat == -0.01);
        CHECK(b.force_hat == s.at_gap(0.0).force_hat);
    }
    SECTION("the stable branch: larger neck and force than the unstable bridge at that gap") {
        const double h = 0.5 * hc;
        const auto stable = s.at_gap(h);
        // The unstable bridge at the same gap: bisect the family below the fold's neck.
        double a = 1e-3 * s.fold().neck_radius_hat, b = s.fold().neck_radius_hat;
        for (int i = 0; i < 60; ++i) {
            const double m = 0.5 * (a + b);
            const auto mb = s.member(m);
            ((mb && mb->gap_hat < h) ? a : b) = m;
        }
        const auto unstable = s.member(0.5 * (a + b));
        REQUIRE(unstable);
        CHECK(unstable->gap_hat == Approx(h).epsilon(1e-6));
        CHECK(stable.neck_radius_hat > unstable->neck_radius_hat);
        CHECK(stable.force_hat > unstable->force_hat);
    }
    SECTION("V^ = 1e-7 and V^ = 0.1, both geometries") {
        for (const double v : {1e-7, 0.1})
            for (const auto g : {ss, sw}) {
                const LaplaceYoungSolver e(g, v, 0.0);
                const auto b = e.at_gap(0.5 * e.rupture_gap_hat());
                CHECK(b.status == BridgeStatus::bridge);
                CHECK(b.volume_hat == Approx(v).epsilon(1e-10));
                CHECK(b.force_hat > 0.0);
                CHECK(b.force_hat < (g == ss ? 2.0 : 4.0));
            }
    }
    SECTION("theta near 90 deg: a weak but attractive bridge; beyond the domain: refused") {
        const LaplaceYoungSolver e(ss, 1e-9, 89 * deg);
        const double f0 = e.at_gap(0.0).force_hat;
        CHECK(f0 > 0.0);
        CHECK(f0 < 2.0 * std::cos(89 * deg));
        CHECK(e.at_gap(0.5 * e.rupture_gap_hat()).force_hat < f0);
        // V^ = 1e-3 at 85 deg (a barrel at contact) is outside the solver's domain: refused.
        CHECK_THROWS_AS(LaplaceYoungSolver(ss, 1e-3, 85 * deg), invalid_parameter);
        CHECK_THROWS_AS(LaplaceYoungSolver(sw, 1e-3, 87.5 * deg), invalid_parameter);
    }
    SECTION("NaN or negative inputs: invalid_parameter") {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        CHECK_THROWS_AS(LaplaceYoungSolver(ss, nan, 0.0), invalid_parameter);
        CHECK_THROWS_AS(LaplaceYoungSolver(ss, -1e-3, 0.0), invalid_parameter);
        CHECK_THROWS_AS(LaplaceYoungSolver(ss, 1e-3, -0.1), invalid_parameter);
        CHECK_THROWS_AS(LaplaceYoungSolver(ss, 1e-3, nan), invalid_parameter);
        CHECK_THROWS_AS(LaplaceYoungSolver(ss, 1e-3, 2.0), invalid_parameter);
        CHECK_THROWS_AS(s.at_gap(nan), invalid_parameter);
    }
}
