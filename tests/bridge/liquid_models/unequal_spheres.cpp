// The exact bridge between unequal spheres (LaplaceYoungSolver::unequal_spheres) against the
// equal-sphere solver at R2 = R1, the sphere-wall solver as R2 -> infinity, and an independent
// integration of Eq. 2.1 from the neck to both spheres.
#include <cohesive/bridge/liquid/laplace_young.hpp>

#include "meridian.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>

using namespace cohesive;

namespace {

using meridian::cap;
using meridian::deg;
using meridian::integrate_to_radius;
using meridian::pi;
using meridian::State;

} // namespace

TEST_CASE("Unequal spheres: R2 = R1 reproduces the equal-sphere solver",
          "[liquid_models][exact][unequal]") {
    for (const double v : {1e-4, 1e-2})
        for (const double theta : {0.0, 20 * deg}) {
            const LaplaceYoungSolver equal(BridgeGeometry::sphere_sphere, v, theta);
            const auto unequal = LaplaceYoungSolver::unequal_spheres(1.0, v, theta);
            INFO("V^ = " << v << ", theta = " << theta / deg);
            CHECK(unequal.rupture_gap_hat() == Approx(equal.rupture_gap_hat()).epsilon(1e-10));
            for (const double u : {0.0, 0.4, 0.9}) {
                const double h = u * equal.rupture_gap_hat();
                const auto b = unequal.at_gap(h);
                CHECK(b.force_hat == Approx(equal.at_gap(h).force_hat).epsilon(1e-10));
                CHECK(b.filling_angle_2 == Approx(b.filling_angle).epsilon(1e-8));
            }
        }
}

namespace {
// As R2 / R1 goes from 1e2 to 1e3 the rupture gap and the force at the gaps u h_c tend to the
// sphere-wall bridge's, like R1 / R2: within rupture_tolerance and 3e-3 at 1e3, five times
// closer than at 1e2.
void check_wall_limit(std::initializer_list<double> angles, double rupture_tolerance,
                      std::initializer_list<double> gaps) {
    for (const double v : {1e-4, 1e-2})
        for (const double theta : angles) {
            const LaplaceYoungSolver wall(BridgeGeometry::sphere_wall, v, theta);
            const auto near = LaplaceYoungSolver::unequal_spheres(1e2, v, theta);
            const auto far = LaplaceYoungSolver::unequal_spheres(1e3, v, theta);
            INFO("V^ = " << v << ", theta = " << theta / deg);
            const double hc = wall.rupture_gap_hat();
            const double e2 = std::abs(near.rupture_gap_hat() / hc - 1);
            const double e3 = std::abs(far.rupture_gap_hat() / hc - 1);
            CHECK(e3 < rupture_tolerance);
            CHECK(e3 < 0.2 * e2);
            for (const double u : gaps) {
                const double f = wall.at_gap(u * hc).force_hat;
                const double f2 = std::abs(near.at_gap(u * hc).force_hat / f - 1);
                const double f3 = std::abs(far.at_gap(u * hc).force_hat / f - 1);
                CHECK(f3 < 3e-3);
                CHECK(f3 < 0.2 * f2);
            }
        }
}
} // namespace

TEST_CASE("Unequal spheres: R2 -> infinity tends to the sphere-wall bridge like R1 / R2",
          "[liquid_models][exact][unequal]") {
    check_wall_limit({0.0, 20 * deg}, 1e-4, {0.0, 0.5});
}

namespace {
// An independent odeint integration of Eq. 2.1 from the bridge's neck, on both sides, meets
// sphere 1 (radius 1) and sphere 2 (radius `ratio`) at the contact angle theta, with the
// solved gap and volume v.
void check_against_ode(const LaplaceYoungBridge& b, double ratio, double v, double theta) {
    const double p1 = b.filling_angle, p2 = b.filling_angle_2;
    const double h = b.mean_curvature_hat, y0 = b.neck_radius_hat;
    const State one = integrate_to_radius(h, y0, std::sin(p1), -1.0);
    const State two = integrate_to_radius(h, y0, ratio * std::sin(p2), 1.0);
    INFO("R2/R1 = " << ratio << ", theta = " << theta / deg << ", V^ = " << v
                    << ", h^ = " << b.gap_hat);
    CHECK(one[2] == Approx(0.5 * pi - p1 - theta).margin(1e-9));
    CHECK(two[2] == Approx(0.5 * pi - p2 - theta).margin(1e-9));
    // Centre distance 1 + R2/R1 + h^: the profile's length plus the sphere parts.
    CHECK(two[0] - one[0] ==
          Approx(b.gap_hat + (1 - std::cos(p1)) + ratio * (1 - std::cos(p2))).epsilon(1e-9));
    CHECK(one[3] + two[3] - cap(p1) - ratio * ratio * ratio * cap(p2) == Approx(v).epsilon(1e-8));
    CHECK(b.volume_hat == Approx(v).epsilon(1e-10));
}
} // namespace

TEST_CASE("Unequal spheres: an independent ODE integration from the neck meets both spheres",
          "[liquid_models][exact][unequal]") {
    for (const double ratio : {2.0, 4.0})
        for (const double theta : {0.0, 20 * deg}) {
            const double v = 1e-3;
            const auto s = LaplaceYoungSolver::unequal_spheres(ratio, v, theta);
            for (const double u : {0.0, 0.5, 0.95}) {
                const auto b = s.at_gap(u * s.rupture_gap_hat());
                REQUIRE(b.status == BridgeStatus::bridge);
                check_against_ode(b, ratio, v, theta);
            }
        }
}

namespace {

// The axial force F^ = 2 (y sin(phi + theta) + H^ y^2) on a contact line of radius y (Eq. 2.3
// with Eq. 2.7): the same on every cross-section, so equal to the solver's force at the neck.
double contact_line_force(double h, double y, double phi, double theta) {
    return 2.0 * (y * std::sin(phi + theta) + h * y * y);
}

} // namespace

TEST_CASE("Unequal spheres, 40-60 deg: the ODE from the neck meets both spheres, and the force "
          "is the same at the neck and on both contact lines, to the fold",
          "[liquid_models][exact][unequal]") {
    for (const double ratio : {1.5, 2.0, 4.0})
        for (const double theta : {40 * deg, 50 * deg, 60 * deg})
            for (const double v : {1e-5, 1e-3, 1e-2}) {
                const auto s = LaplaceYoungSolver::unequal_spheres(ratio, v, theta);
                for (const double u : {0.0, 0.5, 0.95, 0.999, 1.0}) {
                    const auto b = u < 1.0 ? s.at_gap(u * s.rupture_gap_hat()) : s.fold();
                    REQUIRE(b.status == BridgeStatus::bridge);
                    check_against_ode(b, ratio, v, theta);
                    const double p1 = b.filling_angle, p2 = b.filling_angle_2;
                    const double h = b.mean_curvature_hat, y0 = b.neck_radius_hat;
                    CHECK(contact_line_force(h, std::sin(p1), p1, theta) ==
                          Approx(b.force_hat).epsilon(1e-12));
                    CHECK(contact_line_force(h, ratio * std::sin(p2), p2, theta) ==
                          Approx(b.force_hat).epsilon(1e-12));
                    CHECK(b.force_hat == Approx(2.0 * y0 * (1.0 + h * y0)).epsilon(1e-12));
                }
            }
}

namespace {

// Surface energy / (gamma R1^2) of the unequal bridge at gap h^: the liquid-vapour area of both
// sides of the profile minus cos(theta) times the wetted caps (Young).
double surface_energy(const LaplaceYoungSolver& s, double gap) {
    const auto b = s.at_gap(gap);
    const double theta = s.contact_angle(), r = s.radius_ratio();
    double energy = 0.0;
    for (const auto& [phi, radius] :
         {std::pair{b.filling_angle, 1.0}, std::pair{b.filling_angle_2, r}}) {
        const double y_c = std::sin(phi);
        const laplace_young::NeckProfile p(y_c, phi + theta, y_c - b.neck_radius_hat / radius);
        const double area =
            2.0 * pi *
            boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
                [&](double sigma) { return p.radius(sigma); }, 0.0, p.contact_arc(), 10, 1e-13);
        energy += radius * radius * (area - std::cos(theta) * 2.0 * pi * (1.0 - std::cos(phi)));
    }
    return energy;
}

} // namespace

TEST_CASE("Unequal spheres: the pull is the derivative of the surface energy at constant volume",
          "[liquid_models][exact][unequal]") {
    // Virtual work, F^ = (1/pi) dE^/dh^, also past the point where sphere 2's contact passes the
    // minimum of its curvature (40-60 deg near the fold).
    for (const double ratio : {2.0, 4.0})
        for (const double theta : {0.0, 40 * deg, 60 * deg})
            for (const double v : {1e-4, 1e-2}) {
                const auto s = LaplaceYoungSolver::unequal_spheres(ratio, v, theta);
                for (const double u : {0.2, 0.6, 0.97}) {
                    const double h = u * s.rupture_gap_hat(), dh = 1e-5 * s.rupture_gap_hat();
                    const double de =
                        (surface_energy(s, h + dh) - surface_energy(s, h - dh)) / (2 * dh);
                    INFO("R2/R1 = " << ratio << ", theta = " << theta / deg << ", V^ = " << v
                                    << ", u = " << u);
                    CHECK(de / pi == Approx(s.at_gap(h).force_hat).epsilon(1e-6));
                }
            }
}

TEST_CASE("Unequal spheres, 40-60 deg: R2 -> infinity tends to the sphere-wall bridge",
          "[liquid_models][exact][unequal]") {
    check_wall_limit({40 * deg, 60 * deg}, 1e-3, {0.0, 0.5, 0.9});
}

TEST_CASE("Unequal spheres as R2 -> R1 at 40-60 deg: the equal family up to where an asymmetric "
          "family branches off, and the rupture gap there",
          "[liquid_models][exact][unequal]") {
    // At R2 = R1 both contacts pass the minimum of their curvature (at fixed neck) at once; the
    // family followed for R2 > R1 continues on the asymmetric branch, whose gap falls from there,
    // so its rupture gap is the branching point's, short of the symmetric fold.
    for (const double v : {1e-4, 1e-2})
        for (const double theta : {40 * deg, 60 * deg}) {
            const LaplaceYoungSolver equal(BridgeGeometry::sphere_sphere, v, theta);
            const auto one = LaplaceYoungSolver::unequal_spheres(1.0, v, theta);
            const auto near = LaplaceYoungSolver::unequal_spheres(1.0 + 1e-4, v, theta);
            const double hc = one.rupture_gap_hat();
            INFO("V^ = " << v << ", theta = " << theta / deg);
            CHECK(hc < equal.rupture_gap_hat());
            CHECK(near.rupture_gap_hat() == Approx(hc).epsilon(1e-3));
            // The branching point: both contacts at the minimum of curvature_through.
            const auto f = one.fold();
            const double y = f.neck_radius_hat;
            const auto curvature = [&](double phi) {
                const double y_c = std::sin(phi);
                return laplace_young::NeckProfile(y_c, phi + theta, y_c - y).mean_curvature();
            };
            const double dphi = 1e-3 * f.filling_angle;
            CHECK(curvature(f.filling_angle - dphi) > f.mean_curvature_hat);
            CHECK(curvature(f.filling_angle + dphi) > f.mean_curvature_hat);
            CHECK(f.filling_angle_2 == Approx(f.filling_angle).epsilon(1e-3));
            // Below it the family is the symmetric one.
            for (const double u : {0.0, 0.5, 0.9}) {
                const auto b = one.at_gap(u * hc);
                CHECK(b.force_hat == Approx(equal.at_gap(u * hc).force_hat).epsilon(1e-10));
                CHECK(b.filling_angle_2 == Approx(b.filling_angle).epsilon(1e-8));
            }
        }
}

TEST_CASE("Unequal spheres: force and rupture gap converge (standard vs fine quadrature)",
          "[liquid_models][exact][unequal]") {
    for (const double ratio : {1.5, 4.0})
        for (const double theta : {0.0, 40 * deg, 60 * deg}) {
            const auto a = LaplaceYoungSolver::unequal_spheres(ratio, 1e-2, theta);
            const auto b =
                LaplaceYoungSolver::unequal_spheres(ratio, 1e-2, theta, Quadrature::fine);
            INFO("R2/R1 = " << ratio << ", theta = " << theta / deg);
            CHECK(a.rupture_gap_hat() == Approx(b.rupture_gap_hat()).epsilon(1e-10));
            for (const double u : {0.0, 0.3, 0.9, 0.9995}) {
                const double h = u * a.rupture_gap_hat();
                CHECK(a.at_gap(h).force_hat == Approx(b.at_gap(h).force_hat).epsilon(1e-10));
            }
        }
}

TEST_CASE("Unequal spheres: a radius ratio below 1 or NaN is refused",
          "[liquid_models][exact][unequal]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(LaplaceYoungSolver::unequal_spheres(0.5, 1e-3, 0.0), invalid_parameter);
    CHECK_THROWS_AS(LaplaceYoungSolver::unequal_spheres(nan, 1e-3, 0.0), invalid_parameter);
    CHECK_THROWS_AS(LaplaceYoungSolver::unequal_spheres(2.0, -1e-3, 0.0), invalid_parameter);
    // Outside the domain (near contact sphere 1's contact would pass phi1 + theta = 90 deg).
    CHECK_THROWS_AS(LaplaceYoungSolver::unequal_spheres(2.0, 0.1, 60 * deg), invalid_parameter);
}
