// The thesis' regression as printed (Mikami 1998, Eqs. 2.8-2.12). Reference values are the
// printed formulas evaluated by hand in Python (independent transcription, not this code).
#include <cohesive/bridge/liquid/mikami_regression.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cohesive;

TEST_CASE("Mikami regression reproduces the printed Eqs. 2.8-2.12", "[liquid_models][mikami]") {
    const MikamiRegression m;
    const auto ss = BridgeGeometry::sphere_sphere;
    const auto sw = BridgeGeometry::sphere_wall;
    CHECK(m.force_hat(ss, 1e-3, 0.0, 0.0) == Approx(1.8917159216117645).epsilon(1e-13));
    CHECK(m.force_hat(ss, 1e-3, 0.5, 0.05) == Approx(0.35585415212840554).epsilon(1e-13));
    CHECK(m.force_hat(sw, 1e-4, 0.3, 0.02) == Approx(0.2073845877150663).epsilon(1e-13));
    CHECK(m.rupture_gap_hat(ss, 1e-3, 0.5) == Approx(0.12414903618278665).epsilon(1e-13));
    CHECK(m.rupture_gap_hat(sw, 1e-4, 0.3) == Approx(0.05332043796137689).epsilon(1e-13));
}

TEST_CASE("Mikami regression: zero at and beyond rupture, contact value in overlap",
          "[liquid_models][mikami]") {
    const MikamiRegression m;
    const auto ss = BridgeGeometry::sphere_sphere;
    const double hc = m.rupture_gap_hat(ss, 1e-3, 0.2);
    CHECK(m.force_hat(ss, 1e-3, 0.2, hc) == 0.0);
    CHECK(m.force_hat(ss, 1e-3, 0.2, 1.01 * hc) == 0.0);
    CHECK(m.force_hat(ss, 1e-3, 0.2, 0.999 * hc) > 0.0);
    CHECK(m.force_hat(ss, 1e-3, 0.2, -0.01) == m.force_hat(ss, 1e-3, 0.2, 0.0));
}

TEST_CASE("Mikami regression refuses a use outside its fitted range unless allowed",
          "[liquid_models][mikami]") {
    const double deg = std::acos(-1.0) / 180.0;
    CHECK_NOTHROW(
        MikamiRegression(1e-5, 50 * deg, Extrapolation::forbid, MikamiCoefficients::corrected()));
    CHECK_NOTHROW(MikamiRegression(1e-2, 0.0));
    CHECK_THROWS_AS(MikamiRegression(0.05, 0.0), invalid_parameter);
    CHECK_THROWS_AS(MikamiRegression(1e-6, 0.0), invalid_parameter);
    CHECK_THROWS_AS(MikamiRegression(1e-3, 60 * deg), invalid_parameter);
    CHECK_NOTHROW(MikamiRegression(0.05, 60 * deg, Extrapolation::allow));
    // Non-physical input is refused even when extrapolation is allowed.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(MikamiRegression(nan, 0.0, Extrapolation::allow), invalid_parameter);
    CHECK_THROWS_AS(MikamiRegression(-1e-3, 0.0, Extrapolation::allow), invalid_parameter);
    CHECK_THROWS_AS(MikamiRegression(1e-3, -0.1, Extrapolation::allow), invalid_parameter);
    CHECK_THROWS_AS(MikamiRegression(1e-3, nan, Extrapolation::allow), invalid_parameter);
}

TEST_CASE("the printed regression is refused where its contact force breaks the physical bound",
          "[liquid_models][mikami]") {
    // A pendular bridge pulls at most 2 pi R gamma cos(theta) between spheres, 4 pi R gamma
    // cos(theta) on a wall: F^(0) <= 2 cos(theta), 4 cos(theta). The printed Eq. 2.9 gives 19.1
    // at V^ = 1e-5, 50 deg (bound 1.29), and 2.43 at the thesis' own V^ = 1e-2, 40 deg (1.53).
    const double deg = std::acos(-1.0) / 180.0;
    const auto ss = BridgeGeometry::sphere_sphere;
    const auto sw = BridgeGeometry::sphere_wall;
    const auto corrected = MikamiCoefficients::corrected();
    CHECK(MikamiRegression(Extrapolation::allow).force_hat(ss, 1e-5, 50 * deg, 0.0) ==
          Approx(19.1).epsilon(0.01));
    CHECK_THROWS_WITH(MikamiRegression(1e-5, 50 * deg),
                      Catch::Contains("contact force F^(0) of mikami") &&
                          Catch::Contains("mikami-corrected and table"));
    CHECK_THROWS_AS(MikamiRegression(1e-2, 40 * deg), invalid_parameter);
    CHECK_THROWS_AS(MikamiRegression(1e-4, 10 * deg), invalid_parameter);
    // Where the printed theta^2 term is still small, it stays within 5 % of the bound.
    CHECK_NOTHROW(MikamiRegression(1e-2, 20 * deg));
    CHECK_NOTHROW(MikamiRegression(1e-5, 0.0));
    // Eq. 2.10 as printed is 1.4-3.3 times the wall's bound everywhere in its box.
    CHECK_THROWS_AS(MikamiRegression(sw, 1e-2, 0.0), invalid_parameter);
    CHECK_THROWS_AS(MikamiRegression(sw, 1e-5, 0.0), invalid_parameter);
    // The corrected set holds the bound over the whole box, in both geometries.
    for (const auto g : {ss, sw})
        for (const double v : {1e-5, 1e-4, 1e-3, 1e-2})
            for (const double t : {0.0, 25 * deg, 50 * deg}) {
                INFO(to_string(g) << " V^ " << v << " theta " << t);
                CHECK_NOTHROW(MikamiRegression(g, v, t, Extrapolation::forbid, corrected));
            }
    // Allowed extrapolation takes the printed set as it is.
    CHECK_NOTHROW(MikamiRegression(sw, 1e-5, 50 * deg, Extrapolation::allow));
}
