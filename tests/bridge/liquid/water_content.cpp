// Water content <-> V^ (Mikami 1998, Eq. 3.23), and the thesis' 0.27 wt% (n = 6 half bridges) vs
// 0.54 wt% (n = 12).
#include <cohesive/bridge/liquid/liquid_film.hpp>
#include <cohesive/bridge/liquid/water_content.hpp>
#include <cohesive/core/material.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

using namespace cohesive;

TEST_CASE("Eq. 3.23 as printed: w = 9 rho_l V^ / (2 pi rho_p) for 12 half bridges",
          "[water_content]") {
    const double rho_l = 1000.0, rho_p = 2650.0; // water on the thesis' sand (3.4.2)
    for (const double v : {1e-4, 1e-3, 1e-2})
        CHECK(water_content(v, rho_l, rho_p, half_bridges_3d) ==
              Approx(9.0 * rho_l * v / (2.0 * std::numbers::pi * rho_p)).epsilon(1e-14));
    // V^ = 1e-2: 0.54 wt% with Eq. 3.23's 12 half bridges; 0.27 wt% (Section 3.4.2's figure)
    // with the 6 half bridges a particle of the one-layer 2D bed carries (3.4.1).
    CHECK(100.0 * water_content(1e-2, rho_l, rho_p, half_bridges_3d) ==
          Approx(0.5405).margin(5e-5));
    CHECK(100.0 * water_content(1e-2, rho_l, rho_p, half_bridges_2d) ==
          Approx(0.2703).margin(5e-5));
    // Section 3.4.3: V^ = 1e-2, 1e-3, 1e-4 are "0.5 %, 0.05 %, 0.005 %" (rounded, n = 12).
    CHECK(100.0 * water_content(1e-3, rho_l, rho_p, 12) == Approx(0.05).margin(0.005));
    CHECK(100.0 * water_content(1e-4, rho_l, rho_p, 12) == Approx(0.005).margin(0.0005));
    CHECK(volume_hat_for_water_content(0.0027, rho_l, rho_p, half_bridges_2d) ==
          Approx(0.0027 / water_content(1.0, rho_l, rho_p, 6)).epsilon(1e-14));
    CHECK(volume_hat_for_water_content(water_content(3e-3, rho_l, rho_p, 12), rho_l, rho_p, 12) ==
          Approx(3e-3).epsilon(1e-14));
}

TEST_CASE("the films a bed carries hold the water content Eq. 3.23 states",
          "[water_content][films]") {
    // First principles: mass of the liquid on N particles over their dry mass.
    const double rho_l = 1000.0, rho_p = 2650.0, v = 1e-2;
    const std::size_t n = 1000;
    const double radius = 0.5e-3;
    for (const int half_bridges : {half_bridges_2d, half_bridges_3d}) {
        LiquidFilms films(n, LiquidFilms::quantum_for(half_bridge_volume(radius, v)));
        for (std::size_t i = 0; i < n; ++i)
            films.fill_half_bridges(i, radius, v, half_bridges);
        const double w = films.total_volume() * rho_l / (n * sphere_mass(radius, rho_p));
        CHECK(w == Approx(water_content(v, rho_l, rho_p, half_bridges)).epsilon(2e-6));
    }
}

TEST_CASE("water content: NaN and negative inputs are refused", "[water_content][hard]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(water_content(nan, 1000.0, 2650.0, 12), invalid_parameter);
    CHECK_THROWS_AS(water_content(-1e-3, 1000.0, 2650.0, 12), invalid_parameter);
    CHECK_THROWS_AS(water_content(1e-3, -1000.0, 2650.0, 12), invalid_parameter);
    CHECK_THROWS_AS(water_content(1e-3, 1000.0, nan, 12), invalid_parameter);
    CHECK_THROWS_AS(water_content(1e-3, 1000.0, 2650.0, 0), invalid_parameter);
    CHECK_THROWS_AS(volume_hat_for_water_content(-0.01, 1000.0, 2650.0, 12), invalid_parameter);
}
