// Drag closures, Archimedes, Wen-Yu u_mf and Ergun against worked numbers (computed by hand
// from the original correlations) and against each other's limits.
#include <cohesive/fluidization/drag_di_felice.hpp>
#include <cohesive/fluidization/drag_ergun_wen_yu.hpp>
#include <cohesive/fluidization/ergun.hpp>
#include <cohesive/fluidization/minimum_fluidization.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

using namespace cohesive;
using namespace cohesive::fluidization;
using std::numbers::pi;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
double sphere_volume_of(double d) {
    return pi / 6.0 * d * d * d;
}
} // namespace

TEST_CASE("Archimedes and Wen-Yu u_mf of the thesis' 2D bed", "[fluidization][umf]") {
    // 1 mm, 2650 kg/m^3 in air 1.15 kg/m^3, 1.75e-5 Pa s, g = 9.8 (Mikami 1998, Table 3.1).
    // By hand: Ar = 1e-9 * 1.15 * 2648.85 * 9.8 / 1.75e-5^2 = 97477.68;
    // Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7 = 37.8037; u_mf = Re mu / (rho d) = 0.575274.
    const double ar = archimedes_number(1e-3, 2650.0, thesis_air, 9.8);
    CHECK(ar == Approx(97477.68).epsilon(1e-9));
    CHECK(wen_yu_reynolds_mf(ar) == Approx(37.8037016).epsilon(1e-7));
    const double umf = wen_yu_umf(1e-3, 2650.0, thesis_air, 9.8);
    CHECK(umf == Approx(0.5752737).epsilon(1e-6));
    // The thesis quotes 0.56 m/s for Wen-Yu (3.3.1): the same correlation, 2.7 % lower, within
    // what its unstated rounding of the gas properties explains.
    CHECK(std::abs(umf - 0.56) / 0.56 < 0.03);
}

TEST_CASE("Wen-Yu's viscous limit (Eq. 2.26) is Eq. 2.25 at small Ar", "[fluidization][umf]") {
    // 200 um steel shot in air: Ar ~ 2.3e3 (the thesis: "i.e. 2500").
    const Gas air{1.2, 1.8e-5};
    const double ar = archimedes_number(200e-6, 7800.0, air, 9.8);
    CHECK(ar == Approx(2264.54).epsilon(1e-5));
    // Eq. 2.26 by hand: 4e-8 * 7798.8 * 9.8 / (1650 * 1.8e-5) = 0.1029337 m/s.
    CHECK(wen_yu_umf_viscous(200e-6, 7800.0, air, 9.8) == Approx(0.1029337).epsilon(1e-6));
    // Eq. 2.25 / Eq. 2.26 = 2 c1 / (sqrt(c1^2 + c2 Ar) + c1) * 1650 / (2 c1 / c2): the thesis'
    // 1650 rounds 2 * 33.7 / 0.0408 = 1651.96. 2 % below at this Ar.
    const double ratio =
        wen_yu_umf(200e-6, 7800.0, air, 9.8) / wen_yu_umf_viscous(200e-6, 7800.0, air, 9.8);
    CHECK(ratio == Approx(2.0 * 33.7 / (std::sqrt(33.7 * 33.7 + 0.0408 * ar) + 33.7) * 1650.0 /
                          (2.0 * 33.7 / 0.0408)));
    CHECK(ratio < 1.0);
    CHECK(ratio > 0.97);
    // At Ar -> 0 the two agree to first order.
    CHECK(wen_yu_reynolds_mf(1e-6) == Approx(0.0408e-6 / (2 * 33.7)).epsilon(1e-9));
}

TEST_CASE("Ergun pressure gradient, worked number", "[fluidization][ergun]") {
    // U = 0.3 m/s, eps = 0.4, d = 1 mm, thesis air. By hand:
    // 150 * 0.36 / 0.064 * 1.75e-5 * 0.3 / 1e-6 = 4429.6875
    // 1.75 * 0.6 / 0.064 * 1.15 * 0.09 / 1e-3  = 1698.046875   -> 6127.734375 Pa/m
    CHECK(ergun_pressure_gradient(0.3, 0.4, 1e-3, thesis_air) == Approx(6127.734375));
    CHECK(ergun_pressure_gradient(-0.3, 0.4, 1e-3, thesis_air) == Approx(-6127.734375));
    CHECK(ergun_pressure_gradient(0.0, 0.4, 1e-3, thesis_air) == 0.0);
}

TEST_CASE("Ergun drag reproduces Ergun's pressure drop in a steady uniform bed",
          "[fluidization][drag]") {
    // In a steady uniform bed the gas balance (Mikami 1998, Eq. 3.12) gives
    // eps (-dp/dz) = f = n F_drag / V. The total force on the particles per unit volume,
    // f + (1 - eps)(-dp/dz) = f / eps, must equal Ergun's pressure gradient at U = eps w:
    // this pins the eps exponents of Eq. 3.2 and the separate -V_p grad p of Eq. 3.3.
    const ErgunDrag drag{thesis_air};
    for (double eps : {0.36, 0.45, 0.6, 0.79}) {
        for (double w : {0.01, 0.5, 3.0}) {
            const double d = 1e-3;
            const double n_per_volume = (1.0 - eps) / sphere_volume_of(d);
            const double f = n_per_volume * drag.coefficient(eps, w, d) * w;
            CHECK(f / eps == Approx(ergun_pressure_gradient(eps * w, eps, d, thesis_air)));
            // The thesis' Eq. 3.3 value F_i/(eps n) is that total per particle.
            CHECK(drag.coefficient(eps, w, d) * w / eps ==
                  Approx(ergun_pressure_gradient(eps * w, eps, d, thesis_air) / n_per_volume));
        }
    }
}

TEST_CASE("Wen-Yu and Di Felice limits", "[fluidization][drag]") {
    const double d = 200e-6;
    const WenYuDrag wen_yu{thesis_air};
    const DiFeliceDrag di_felice{thesis_air};
    // A lone sphere at vanishing slip: Stokes drag 3 pi mu d (Wen-Yu, C_D = 24/Re); Di Felice's
    // Dallavalle C_D0 gives 4.8^2 / 24 of it.
    CHECK(wen_yu.coefficient(1.0, 0.0, d) == Approx(3.0 * pi * thesis_air.viscosity * d));
    CHECK(di_felice.coefficient(1.0, 0.0, d) ==
          Approx(4.8 * 4.8 / 24.0 * 3.0 * pi * thesis_air.viscosity * d));
    // A lone sphere at Re = 2000 (Newton regime): F = pi/8 0.44 rho w^2 d^2.
    const double w = 2000.0 * thesis_air.viscosity / (thesis_air.density * d);
    CHECK(wen_yu.coefficient(1.0, w, d) * w ==
          Approx(pi / 8.0 * 0.44 * thesis_air.density * w * w * d * d));
    // Schiller-Naumann at Re = 100 by hand: 24 (1 + 0.15 * 100^0.687) = 24 * 4.5489 = 109.173.
    CHECK(schiller_naumann_cd_re(100.0) == Approx(109.1731).epsilon(1e-5));
    // In a suspension at low Re the thesis' total force eps^2 eps^-4.65 (Eq. 3.4) times eps
    // is the drag: eps^-2.65 K_Stokes; Di Felice (chi = 3.7) gives eps^-2.7 (Dallavalle).
    for (double eps : {0.5, 0.8, 0.95}) {
        CHECK(wen_yu.coefficient(eps, 0.0, d) ==
              Approx(3.0 * pi * thesis_air.viscosity * d * std::pow(eps, -2.65)));
        CHECK(di_felice.coefficient(eps, 0.0, d) / wen_yu.coefficient(eps, 0.0, d) ==
              Approx(4.8 * 4.8 / 24.0 * std::pow(eps, -0.05)));
    }
    // Di Felice's exponent dips to 3.05 at Re = 10^1.5 and returns to 3.7 far from it.
    CHECK(DiFeliceDrag::exponent(std::pow(10.0, 1.5)) == Approx(3.05));
    CHECK(DiFeliceDrag::exponent(1e-6) == Approx(3.7).epsilon(1e-6));
    CHECK(DiFeliceDrag::exponent(0.0) == 3.7);
}

TEST_CASE("Ergun / Wen-Yu switch at voidage 0.8 and its jump", "[fluidization][drag]") {
    const ErgunWenYuDrag drag{thesis_air};
    const ErgunDrag ergun{thesis_air};
    const WenYuDrag wen_yu{thesis_air};
    const double d = 1e-3;
    CHECK(drag.coefficient(0.7999, 0.4, d) == ergun.coefficient(0.7999, 0.4, d));
    CHECK(drag.coefficient(0.8, 0.4, d) == wen_yu.coefficient(0.8, 0.4, d));
    // At Re -> 0 the jump is closed-form: Ergun K = pi mu d / 6 * 150 * 0.2 / 0.8 and
    // Wen-Yu K = 3 pi mu d 0.8^-2.65, ratio 50 / (24 * 0.8^-2.65) = 1.1533.
    CHECK(ergun.coefficient(0.8, 0.0, d) / wen_yu.coefficient(0.8, 0.0, d) ==
          Approx(50.0 / (24.0 * std::pow(0.8, -2.65))));
    CHECK(ergun.coefficient(0.8, 0.0, d) / wen_yu.coefficient(0.8, 0.0, d) ==
          Approx(1.1533).epsilon(1e-4));
}

TEST_CASE("Drag force vector and per-volume coefficient", "[fluidization][drag]") {
    const DiFeliceDrag drag{thesis_air};
    const Vec<3> slip{0.3, -0.4, 0.0};
    const Vec<3> f = drag_force(drag, 0.6, slip, 1e-3);
    CHECK(f.dot(slip) > 0.0);
    CHECK(f.cross(slip).norm() == Approx(0.0).margin(1e-15));
    CHECK(f.norm() == Approx(drag.coefficient(0.6, 0.5, 1e-3) * 0.5));
    CHECK(momentum_exchange_coefficient(drag, 0.6, 0.5, 1e-3) ==
          Approx(drag.coefficient(0.6, 0.5, 1e-3) * 0.4 / sphere_volume_of(1e-3)));
}

TEST_CASE("Bad inputs to the correlations throw, never NaN", "[fluidization][errors]") {
    CHECK_THROWS_AS(archimedes_number(not_a_number, 2650.0, thesis_air), invalid_parameter);
    CHECK_THROWS_AS(archimedes_number(1e-3, 1.0, thesis_air), invalid_parameter);
    CHECK_THROWS_AS(archimedes_number(1e-3, 2650.0, Gas{1.15, -1.0}), invalid_parameter);
    CHECK_THROWS_AS(wen_yu_umf(-1e-3, 2650.0, thesis_air), invalid_parameter);
    CHECK_THROWS_AS(wen_yu_reynolds_mf(not_a_number), invalid_parameter);
    CHECK_THROWS_AS(ergun_pressure_gradient(0.1, 1.0, 1e-3, thesis_air), invalid_parameter);
    CHECK_THROWS_AS(ergun_pressure_gradient(not_a_number, 0.4, 1e-3, thesis_air),
                    invalid_parameter);
    CHECK_THROWS_AS(ErgunWenYuDrag(Gas{not_a_number, 1e-5}), invalid_parameter);
    CHECK_THROWS_AS(check_drag_inputs(0.0, 1.0, 1e-3), invalid_parameter);
    CHECK_THROWS_AS(check_drag_inputs(1.2, 1.0, 1e-3), invalid_parameter);
    CHECK_THROWS_AS(check_drag_inputs(0.5, not_a_number, 1e-3), invalid_parameter);
    CHECK_THROWS_AS(check_drag_inputs(0.5, 1.0, 0.0), invalid_parameter);
    CHECK_NOTHROW(check_drag_inputs(1.0, 0.0, 1e-3));
}
