// The exact bridge between unequal spheres (LaplaceYoungSolver::unequal_spheres) against the
// equal-sphere solver at R2 = R1, the sphere-wall solver as R2 -> infinity, and an independent
// integration of Eq. 2.1 from the neck to both spheres.
#include <cohesive/bridge/liquid/laplace_young.hpp>

#include "meridian.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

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

TEST_CASE("Unequal spheres: R2 -> infinity tends to the sphere-wall bridge like R1 / R2",
          "[liquid_models][exact][unequal]") {
    for (const double v : {1e-4, 1e-2})
        for (const double theta : {0.0, 20 * deg}) {
            const LaplaceYoungSolver wall(BridgeGeometry::sphere_wall, v, theta);
            const auto near = LaplaceYoungSolver::unequal_spheres(1e2, v, theta);
            const auto far = LaplaceYoungSolver::unequal_spheres(1e3, v, theta);
            INFO("V^ = " << v << ", theta = " << theta / deg);
            const double hc = wall.rupture_gap_hat();
            const double e2 = std::abs(near.rupture_gap_hat() / hc - 1);
            const double e3 = std::abs(far.rupture_gap_hat() / hc - 1);
            CHECK(e3 < 1e-4);
            CHECK(e3 < 0.2 * e2);
            for (const double u : {0.0, 0.5}) {
                const double f = wall.at_gap(u * hc).force_hat;
                const double f2 = std::abs(near.at_gap(u * hc).force_hat / f - 1);
                const double f3 = std::abs(far.at_gap(u * hc).force_hat / f - 1);
                CHECK(f3 < 3e-3);
                CHECK(f3 < 0.2 * f2);
            }
        }
}

TEST_CASE("Unequal spheres: an independent ODE integration from the neck meets both spheres",
          "[liquid_models][exact][unequal]") {
    for (const double ratio : {2.0, 4.0})
        for (const double theta : {0.0, 20 * deg}) {
            const double v = 1e-3;
            const auto s = LaplaceYoungSolver::unequal_spheres(ratio, v, theta);
            for (const double u : {0.0, 0.5, 0.95}) {
                const auto b = s.at_gap(u * s.rupture_gap_hat());
                REQUIRE(b.status == BridgeStatus::bridge);
                const double p1 = b.filling_angle, p2 = b.filling_angle_2;
                const double h = b.mean_curvature_hat, y0 = b.neck_radius_hat;
                const State one = integrate_to_radius(h, y0, std::sin(p1), -1.0);
                const State two = integrate_to_radius(h, y0, ratio * std::sin(p2), 1.0);
                INFO("R2/R1 = " << ratio << ", theta = " << theta / deg << ", h^ = " << b.gap_hat);
                CHECK(one[2] == Approx(0.5 * pi - p1 - theta).margin(1e-9));
                CHECK(two[2] == Approx(0.5 * pi - p2 - theta).margin(1e-9));
                // Centre distance 1 + R2/R1 + h^: the profile's length plus the sphere parts.
                CHECK(two[0] - one[0] ==
                      Approx(b.gap_hat + (1 - std::cos(p1)) + ratio * (1 - std::cos(p2)))
                          .epsilon(1e-9));
                CHECK(one[3] + two[3] - cap(p1) - ratio * ratio * ratio * cap(p2) ==
                      Approx(v).epsilon(1e-8));
                CHECK(b.volume_hat == Approx(v).epsilon(1e-10));
            }
        }
}

TEST_CASE("Unequal spheres: a radius ratio below 1 or NaN is refused",
          "[liquid_models][exact][unequal]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(LaplaceYoungSolver::unequal_spheres(0.5, 1e-3, 0.0), invalid_parameter);
    CHECK_THROWS_AS(LaplaceYoungSolver::unequal_spheres(nan, 1e-3, 0.0), invalid_parameter);
    CHECK_THROWS_AS(LaplaceYoungSolver::unequal_spheres(2.0, -1e-3, 0.0), invalid_parameter);
}
