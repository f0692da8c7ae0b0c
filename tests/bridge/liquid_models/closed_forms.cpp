// The closed forms and the table against the exact Laplace-Young solver and their own limits.
#include <cohesive/bridge/liquid/laplace_young.hpp>
#include <cohesive/bridge/liquid/laplace_young_model.hpp>
#include <cohesive/bridge/liquid/mikami_regression.hpp>
#include <cohesive/bridge/liquid/rabinovich.hpp>
#include <cohesive/bridge/liquid/tabulated_exact.hpp>
#include <cohesive/bridge/liquid/toroidal.hpp>
#include <cohesive/bridge/liquid/willett.hpp>
#include <cohesive/bridge/liquid/willett_full.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cohesive;

namespace {

const double deg = std::acos(-1.0) / 180.0;
const auto ss = BridgeGeometry::sphere_sphere;
const auto sw = BridgeGeometry::sphere_wall;

static_assert(RangeCheckedForceModel<MikamiRegression>);
static_assert(RangeCheckedForceModel<Willett>);
static_assert(RangeCheckedForceModel<WillettFull>);
static_assert(RangeCheckedForceModel<Rabinovich>);
static_assert(RangeCheckedForceModel<Toroidal>);
static_assert(RangeCheckedForceModel<TabulatedExact>);
static_assert(RangeCheckedForceModel<LaplaceYoungModel>);

// Largest relative force error of model m against the exact solver at gaps u * h_c.
template <class M>
double worst_force_error(const M& m, BridgeGeometry g, double v, double theta,
                         std::initializer_list<double> fractions) {
    const LaplaceYoungSolver s(g, v, theta);
    double worst = 0.0;
    for (const double u : fractions) {
        const double h = u * s.rupture_gap_hat();
        const double exact = s.at_gap(h).force_hat;
        worst = std::max(worst, std::abs(m.force_hat(g, v, theta, h) / exact - 1.0));
    }
    return worst;
}

} // namespace

TEST_CASE("Toroidal approximation: within 8 % of the exact force (Lian et al. 1993: < 10 %)",
          "[liquid_models][toroidal]") {
    const Toroidal t;
    for (const auto g : {ss, sw})
        for (const double v : {1e-5, 1e-3, 1e-2})
            for (const double theta : {0.0, 30 * deg}) {
                INFO(to_string(g) << " V^ = " << v << " theta = " << theta);
                CHECK(worst_force_error(t, g, v, theta, {0.0, 0.3, 0.7}) < 0.08);
            }
    // At contact and small V^ it tends to the exact limits 2 cos(theta), 4 cos(theta).
    CHECK(t.force_hat(ss, 1e-9, 0.5, 0.0) == Approx(2.0 * std::cos(0.5)).epsilon(3e-3));
    CHECK(t.force_hat(sw, 1e-9, 0.5, 0.0) == Approx(4.0 * std::cos(0.5)).epsilon(3e-3));
}

TEST_CASE("Willett et al. 2000 (half separation in S+): close to exact at small angles",
          "[liquid_models][willett]") {
    const Willett w;
    CHECK(w.force_hat(ss, 1e-3, 0.4, 0.0) == Approx(2.0 * std::cos(0.4)));
    CHECK(w.force_hat(sw, 1e-3, 0.4, 0.0) == Approx(4.0 * std::cos(0.4)));
    for (const auto g : {ss, sw})
        for (const double v : {1e-5, 1e-3}) {
            INFO(to_string(g) << " V^ = " << v);
            // Away from rupture (where the simple form is least accurate, docs/bridge-models.md);
            // a full-separation S+ would be off by a factor of about 3 at u = 0.3.
            CHECK(worst_force_error(w, g, v, 0.0, {0.0, 0.3}) < 0.1);
            const double hc = LaplaceYoungSolver(g, v, 0.0).rupture_gap_hat();
            CHECK(w.rupture_gap_hat(g, v, 0.0) == Approx(hc).epsilon(0.03));
        }
    CHECK(willett_effective_radius(1.0, 1.0) == 1.0);
    CHECK(willett_effective_radius(1.0, 1e12) == Approx(2.0));
}

TEST_CASE("Willett et al. 2000 full form: within 4 % of exact up to 0.8 h_c where it holds",
          "[liquid_models][willett]") {
    // Coefficients transcribed from Yade (willett_full.hpp): this is the check that they are
    // right. Equal spheres, V^ in [1e-4, 0.1], theta up to 40 deg; h = 0 is the limit 2 exp(f1).
    const WillettFull w;
    for (const double v : {1e-4, 1e-3, 1e-2, 0.1})
        for (const double theta : {0.0, 20 * deg, 40 * deg}) {
            INFO("V^ = " << v << " theta = " << theta / deg);
            CHECK(worst_force_error(w, ss, v, theta, {0.0, 0.05, 0.3, 0.6, 0.8}) < 0.04);
        }
    CHECK(w.force_hat(ss, 1e-3, 0.4, 1e-12) == Approx(w.force_hat(ss, 1e-3, 0.4, 0.0)));
    CHECK(w.force_hat(ss, 1e-3, 0.4, w.rupture_gap_hat(ss, 1e-3, 0.4)) == 0.0);
    CHECK_THROWS_AS(WillettFull(1e-5, 0.0), invalid_parameter);
    CHECK_NOTHROW(WillettFull(1e-5, 0.0, Extrapolation::allow));
}

TEST_CASE("Rabinovich et al. 2005: the meniscus term tends to 2 cos(theta), near exact at 0",
          "[liquid_models][rabinovich]") {
    const Rabinovich r;
    // At contact the filling-angle term adds 2 sin(alpha) sin(theta + alpha), alpha ->
    // (2 V^ / pi)^(1/4): it vanishes as V^ -> 0.
    CHECK(r.force_hat(ss, 1e-12, 0.3, 0.0) == Approx(2.0 * std::cos(0.3)).epsilon(1e-2));
    CHECK(r.force_hat(ss, 1e-4, 0.3, 1e-12) == Approx(r.force_hat(ss, 1e-4, 0.3, 0.0)));
    for (const double v : {1e-5, 1e-3})
        CHECK(worst_force_error(r, ss, v, 0.0, {0.0, 0.3, 0.7}) < 0.25);
}

TEST_CASE("Mikami corrected coefficients: contact force within 8 % of exact where printed fails",
          "[liquid_models][mikami]") {
    const MikamiRegression printed(Extrapolation::forbid, MikamiCoefficients::printed());
    const MikamiRegression corrected(Extrapolation::forbid, MikamiCoefficients::corrected());
    CHECK(std::string(corrected.name()) == "mikami-corrected");
    for (const double v : {1e-5, 1e-3, 1e-2})
        for (const double theta : {0.0, 25 * deg, 50 * deg}) {
            const double exact = LaplaceYoungSolver(ss, v, theta).at_gap(0.0).force_hat;
            INFO("V^ = " << v << " theta = " << theta);
            CHECK(std::abs(corrected.force_hat(ss, v, theta, 0.0) / exact - 1.0) < 0.08);
        }
    for (const double v : {1e-5, 1e-3, 1e-2}) {
        const double exact = LaplaceYoungSolver(sw, v, 0.0).at_gap(0.0).force_hat;
        CHECK(std::abs(corrected.force_hat(sw, v, 0.0, 0.0) / exact - 1.0) < 0.05);
    }
    // The printed form exceeds the physical bound 2 cos(theta) at small V^ (docs/validation.md,
    // "Thesis misprints and inconsistencies").
    CHECK(printed.force_hat(ss, 1e-5, 50 * deg, 0.0) > 10.0 * 2.0 * std::cos(50 * deg));
    CHECK(printed.force_hat(sw, 1e-5, 0.0, 0.0) > 3.0 * 4.0);
}

TEST_CASE("Tabulated exact model: within 0.5 % of the solver between its nodes",
          "[liquid_models][table]") {
    const TabulatedExact t;
    // Off-node points (irrational fractions of the node spacings), both geometries.
    for (const auto g : {ss, sw})
        for (const double v : {1.3e-5, 7.7e-4, 0.061})
            for (const double theta :
                 {3.3 * deg, 0.61 * TabulatedExact::validity(g).contact_angle_max,
                  0.97 * TabulatedExact::validity(g).contact_angle_max}) {
                const LaplaceYoungSolver s(g, v, theta);
                INFO(to_string(g) << " V^ = " << v << " theta = " << theta);
                CHECK(t.rupture_gap_hat(g, v, theta) == Approx(s.rupture_gap_hat()).epsilon(1e-3));
                for (const double u : {0.0, 0.017, 0.23, 0.71, 0.993}) {
                    const double h = u * s.rupture_gap_hat();
                    CHECK(t.force_hat(g, v, theta, h) ==
                          Approx(s.at_gap(h).force_hat).epsilon(5e-3));
                    CHECK(t.filling_angle(g, v, theta, h) ==
                          Approx(s.at_gap(h).filling_angle).epsilon(5e-3));
                }
                CHECK(t.force_hat(g, v, theta, s.rupture_gap_hat() * 1.001) == 0.0);
                CHECK(t.force_hat(g, v, theta, -0.1) == t.force_hat(g, v, theta, 0.0));
            }
    // The box: sphere-sphere theta up to 60 deg; one step beyond is refused.
    CHECK(TabulatedExact::validity(ss).contact_angle_max == Approx(60 * deg).epsilon(1e-12));
    CHECK_NOTHROW(TabulatedExact(ss, 0.1, 60 * deg));
    CHECK_THROWS_AS(TabulatedExact(ss, 1e-3, 61 * deg), invalid_parameter);
    CHECK_THROWS_AS(TabulatedExact(ss, 0.2, 0.1), invalid_parameter);
    // The wall's box: the too, theta up to 60 deg; one step beyond is refused.
    CHECK(TabulatedExact::validity(sw).contact_angle_max == Approx(60 * deg).epsilon(1e-12));
    CHECK_NOTHROW(TabulatedExact(sw, 0.1, 60 * deg));
    CHECK_THROWS_AS(TabulatedExact(sw, 1e-3, 61 * deg), invalid_parameter);
    CHECK_NOTHROW(TabulatedExact(sw, 1e-3, 61 * deg, Extrapolation::allow));
    // Allowed extrapolation clamps to the box edge.
    const TabulatedExact loose(Extrapolation::allow);
    const double edge = TabulatedExact::validity(sw).contact_angle_max;
    CHECK(loose.force_hat(sw, 1e-3, 61 * deg, 0.01) == loose.force_hat(sw, 1e-3, edge, 0.01));
}

TEST_CASE("Every model refuses NaN and negative (V^, theta) even when extrapolating",
          "[liquid_models]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const double v : {nan, -1e-3, 0.0}) {
        CHECK_THROWS_AS(Willett(v, 0.1, Extrapolation::allow), invalid_parameter);
        CHECK_THROWS_AS(Rabinovich(v, 0.1, Extrapolation::allow), invalid_parameter);
        CHECK_THROWS_AS(Toroidal(v, 0.1, Extrapolation::allow), invalid_parameter);
        CHECK_THROWS_AS(TabulatedExact(ss, v, 0.1, Extrapolation::allow), invalid_parameter);
    }
    for (const double theta : {nan, -0.1, 2.0}) {
        CHECK_THROWS_AS(Willett(1e-3, theta, Extrapolation::allow), invalid_parameter);
        CHECK_THROWS_AS(Toroidal(1e-3, theta, Extrapolation::allow), invalid_parameter);
        CHECK_THROWS_AS(TabulatedExact(sw, 1e-3, theta, Extrapolation::allow), invalid_parameter);
    }
}
