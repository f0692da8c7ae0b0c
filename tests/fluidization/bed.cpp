// Rumpf tensile strength, bed breaking velocity, Mori-Wen bubbles and the bubble force per
// particle against worked numbers (by hand) and the force balances they come from.
#include <cohesive/fluidization/bed_breaking.hpp>
#include <cohesive/fluidization/bubble.hpp>
#include <cohesive/fluidization/rumpf.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

using namespace cohesive;
using namespace cohesive::fluidization;
using std::numbers::pi;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
}

TEST_CASE("Rumpf tensile strength with the coordination rule, Eqs. 2.20-2.23",
          "[fluidization][rumpf]") {
    // eps = 0.4, F = 1e-4 N, d = 200 um: Eq. 2.23 by hand (0.6 / 0.4) 1e-4 / 4e-8 = 3750 Pa.
    CHECK(rumpf_coordination_number(0.4) == Approx(7.853982));
    CHECK(rumpf_tensile_strength(0.4, 1e-4, 200e-6) == Approx(3750.0));
    // Eq. 2.21 with an explicit n_k = 6: 0.6 / pi * 6 * 1e-4 / 4e-8 = 2864.79 Pa.
    CHECK(rumpf_tensile_strength(0.4, 6.0, 1e-4, 200e-6) == Approx(2864.789));
    CHECK(rumpf_contact_force(0.4, 3750.0, 200e-6) == Approx(1e-4));
    // Eq. 2.20: F0 = 100 N on a disc 20 mm by 10 mm: 2 * 100 / (pi 2e-4) = 318309.9 Pa.
    CHECK(diametral_compression_strength(100.0, 0.02, 0.01) == Approx(318309.886));
    CHECK_THROWS_AS(rumpf_coordination_number(0.0), invalid_parameter);
    CHECK_THROWS_AS(rumpf_tensile_strength(0.4, -1.0, 200e-6), invalid_parameter);
    CHECK_THROWS_AS(rumpf_contact_force(1.0, 1.0, 200e-6), invalid_parameter);
}

TEST_CASE("Bed breaking velocity, Eq. 2.31", "[fluidization][ubb]") {
    // 200 um, 7800 kg/m^3, L_f = 37 mm (n = 185), thesis air, g = 9.8, F = 1e-4 N. By hand:
    // u_mf = 4e-8 * 7798.85 * 9.8 / (1650 * 1.75e-5) = 0.1058753 m/s,
    // F / (1650 pi/6 * 185 * 1.75e-5 * 2e-4) = 0.1787630 m/s.
    const double d = 200e-6, rho = 7800.0, height = 0.037;
    CHECK(particle_layers(height, d) == Approx(185.0));
    const double ubb = bed_breaking_velocity(1e-4, height, d, rho, thesis_air, 9.8);
    CHECK(ubb == Approx(0.2846383).epsilon(1e-6));
    CHECK(bed_breaking_velocity(0.0, height, d, rho, thesis_air, 9.8) ==
          Approx(wen_yu_umf_viscous(d, rho, thesis_air, 9.8)));
    // The force balance it solves, Eq. 2.30: n 1650 mu (pi/6) d u_bb = n pi/6 d^3 drho g + F.
    const double n = height / d;
    CHECK(n * 1650.0 * thesis_air.viscosity * pi / 6.0 * d * ubb ==
          Approx(n * pi / 6.0 * d * d * d * (rho - thesis_air.density) * 9.8 + 1e-4));
    CHECK(cohesion_force_from_bed_breaking(ubb, height, d, rho, thesis_air, 9.8) == Approx(1e-4));
    CHECK_THROWS_AS(cohesion_force_from_bed_breaking(0.05, height, d, rho, thesis_air, 9.8),
                    invalid_parameter);
    CHECK_THROWS_AS(bed_breaking_velocity(-1e-4, height, d, rho, thesis_air), invalid_parameter);
    CHECK_THROWS_AS(bed_breaking_velocity(1e-4, not_a_number, d, rho, thesis_air),
                    invalid_parameter);
}

TEST_CASE("Mori-Wen bubble diameter of the thesis' bed", "[fluidization][bubble]") {
    // Mikami 1998, 2.3.3.4: D_t = 0.043 m, at L_f / 2 = 0.04 m, D_b0 = 0.0075, D_bm = 0.055:
    // by hand 0.055 - 0.0475 exp(-0.3 * 0.04 / 0.043) = 0.019067 m ("0.019 m").
    CHECK(mori_wen_bubble_diameter(0.04, 0.043, 0.0075, 0.055) == Approx(0.0190669).epsilon(1e-5));
    CHECK(mori_wen_bubble_diameter(0.0, 0.043, 0.0075, 0.055) == Approx(0.0075));
    CHECK(mori_wen_bubble_diameter(100.0, 0.043, 0.0075, 0.055) == Approx(0.055));
    // D_bm in Mori-Wen's cm units: 0.652 (14.522 cm^2 * 14.2 cm/s)^0.4 = 5.4951 cm.
    const double area = pi / 4.0 * 0.043 * 0.043;
    CHECK(mori_wen_maximum_diameter(area, 0.24, 0.098) == Approx(0.054951).epsilon(1e-4));
    // D_b0 for 61 holes: 0.347 (A (u0 - u_mf) / 61)^0.4 cm = 0.5649 cm (the thesis quotes
    // 0.0075 m; with its D_bm this cm form and Miwa's SI form 1.38 g^-0.2 agree to 0.3 %).
    CHECK(mori_wen_initial_diameter(area, 0.24, 0.098, 61.0) ==
          Approx(0.347e-2 * std::pow(area * 1e4 * 14.2 / 61.0, 0.4)).epsilon(4e-3));
    CHECK_THROWS_AS(mori_wen_maximum_diameter(area, 0.05, 0.098), invalid_parameter);
}

TEST_CASE("Bubble buoyancy force per particle, Eqs. 2.32-2.34", "[fluidization][bubble]") {
    // D_b = 0.019 m, 200 um steel shot, eps_mf = 0.4, g = 9.8. By hand with V_b = pi/6 D_b^3
    // and N = pi D_b / d: 0.6 * 7800 * 9.8 * 0.019^2 * 2e-4 / 6 = 5.518968e-4 N.
    CHECK(bubble_force_per_particle(0.019, 200e-6, 7800.0, 0.4, 9.8) ==
          Approx(5.518968e-4).epsilon(1e-6));
    // Scales as D_b^2 d.
    CHECK(bubble_force_per_particle(0.038, 100e-6, 7800.0, 0.4, 9.8) ==
          Approx(2.0 * 5.518968e-4).epsilon(1e-6));
    CHECK_THROWS_AS(bubble_force_per_particle(0.019, 200e-6, 7800.0, 1.0), invalid_parameter);
    CHECK_THROWS_AS(bubble_force_per_particle(not_a_number, 200e-6, 7800.0, 0.4),
                    invalid_parameter);
}
