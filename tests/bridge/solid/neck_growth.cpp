// Kuczynski neck growth, iron's Arrhenius data and the roughness model against hand-computed
// numbers (exact constants: R = 8.314462618, k_B = 1.380649e-23) and closed forms.
#include <cohesive/bridge/solid/neck_growth.hpp>
#include <cohesive/bridge/solid/roughness.hpp>
#include <cohesive/bridge/solid/solid_bridge.hpp>

#include <boost/math/special_functions/expint.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

using namespace cohesive;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// A sphere-sphere contact of two 100 um iron spheres at the given gap.
Contact<3> iron_pair(double gap, Vec<3> relative_velocity = Vec<3>::Zero()) {
    const double r = 100e-6;
    const double m = sphere_mass(r, 7800.0);
    const Vec<3> xj{2 * r + gap, 0.0, 0.0};
    Contact<3> c = sphere_sphere<3>(Vec<3>::Zero(), xj, relative_velocity, Vec<3>::Zero(),
                                    Spin<3>::Zero(), Spin<3>::Zero(), r, r, m, m);
    return c;
}

SolidBridgeParameters parameters(Roughness roughness) {
    SolidBridgeParameters p;
    p.roughness = roughness;
    p.tensile_stiffness = 800.0;
    return p;
}
} // namespace

TEST_CASE("Iron's surface and volume diffusivities, Eqs. 2.17-2.18", "[solid][arrhenius]") {
    const SinteringMaterial fe = iron();
    // By hand: 2.4 exp(-2.42e5 / (R 1000)) = 5.4913e-13 m^2/s.
    CHECK(fe.surface_diffusivity(1000.0) == Approx(5.491300e-13).epsilon(1e-6));
    CHECK(fe.volume_diffusivity(1000.0) == Approx(2.681309e-18).epsilon(1e-6));
    CHECK(fe.volume_diffusivity(1100.0) == Approx(4.263046e-16).epsilon(1e-6));
    CHECK(fe.volume_diffusivity(1300.0) == Approx(2.472490e-16).epsilon(1e-6));
}

TEST_CASE("The alpha/gamma switch at 1180 K", "[solid][arrhenius][hard]") {
    const SinteringMaterial fe = iron();
    const double below = fe.surface_diffusivity(std::nextafter(1180.0, 0.0));
    const double at = fe.surface_diffusivity(1180.0);
    // alpha: 2.4 exp(-2.42e5/(R 1180)) = 4.6547e-11; gamma: 0.052 exp(-2.21e5/(R 1180)) =
    // 8.5756e-12: D_s drops 5.428-fold, the neck of equal time 5.428^(1/7) = 1.2733 thinner.
    CHECK(below == Approx(4.654709e-11).epsilon(1e-6));
    CHECK(at == Approx(8.575630e-12).epsilon(1e-6));
    CHECK(below / at == Approx(5.427834).epsilon(1e-6));
    const SurfaceDiffusion s{fe};
    CHECK(neck_radius(s, 10e-6, std::nextafter(1180.0, 0.0), 3600.0) /
              neck_radius(s, 10e-6, 1180.0, 3600.0) ==
          Approx(1.273347).epsilon(1e-5));
    // Volume diffusion: 10-fold at the Curie point (1043 K), then gamma from 1180 K.
    CHECK(fe.volume_diffusivity(1043.0) / fe.volume_diffusivity(std::nextafter(1043.0, 0.0)) ==
          Approx(10.0).epsilon(1e-9));
    CHECK(fe.volume_diffusivity.phase_at(1180.0).activation_energy == 2.80e5);
}

TEST_CASE("Kuczynski closed forms, Eqs. 2.15-2.16", "[solid][growth]") {
    const SurfaceDiffusion s{iron()};
    const VolumeDiffusion v{iron()};
    // By hand, x = (56 gamma delta^4 D_s a^3 t / (k_B T))^(1/7):
    CHECK(neck_radius(s, 10e-6, 773.0, 3600.0) == Approx(5.874873e-7).epsilon(1e-6));
    CHECK(neck_radius(s, 100e-6, 1123.0, 3600.0) == Approx(7.988655e-6).epsilon(1e-6));
    // x = (10 gamma delta^3 D_v a^2 t / (k_B T))^(1/5):
    CHECK(neck_radius(v, 100e-6, 1300.0, 3600.0) == Approx(2.902194e-6).epsilon(1e-6));
    // The time laws: x ~ t^(1/7), t^(1/5); x ~ a^(3/7), a^(2/5).
    CHECK(neck_radius(s, 10e-6, 900.0, 128.0 * 3600.0) / neck_radius(s, 10e-6, 900.0, 3600.0) ==
          Approx(2.0));
    CHECK(neck_radius(v, 10e-6, 900.0, 32.0 * 3600.0) / neck_radius(v, 10e-6, 900.0, 3600.0) ==
          Approx(2.0));
    CHECK(neck_radius(s, 100e-6, 900.0, 3600.0) / neck_radius(s, 10e-6, 900.0, 3600.0) ==
          Approx(std::pow(10.0, 3.0 / 7.0)));
    CHECK(time_to_neck_radius(s, 10e-6, 900.0, neck_radius(s, 10e-6, 900.0, 1234.0)) ==
          Approx(1234.0));
}

TEST_CASE("Growth is negligible at low temperature, and never NaN", "[solid][growth][hard]") {
    const SurfaceDiffusion s{iron()};
    // Room temperature for a year: x = 0.37 nm, about one lattice constant.
    CHECK(neck_radius(s, 10e-6, 293.0, 3.15e7) == Approx(3.675382e-10).epsilon(1e-5));
    // At 5 K the Arrhenius factor underflows to 0: no neck, no NaN.
    CHECK(s.coefficient(5.0) == 0.0);
    CHECK(neck_radius(s, 10e-6, 5.0, 1e9) == 0.0);
}

TEST_CASE("Advancing x^n is exact at constant temperature, from x = 0", "[solid][growth]") {
    const SolidBridge<SurfaceDiffusion> bridge{SurfaceDiffusion{iron()},
                                               parameters(Roughness::asperities(9, 10e-6))};
    const Contact<3> c = iron_pair(-1e-7);
    const Interaction<3> resting; // no load
    for (int steps : {1, 7, 1000}) {
        SolidBridge<SurfaceDiffusion>::History<3> h;
        const SinteringStep step = bridge.step(3600.0 / steps, 973.0);
        for (int k = 0; k < steps; ++k)
            bridge.update(c, h, step, resting);
        CHECK(h.contact_time == Approx(3600.0));
        CHECK(h.neck_radius ==
              Approx(neck_radius(bridge.growth(), 10e-6, 973.0, 3600.0)).epsilon(1e-12));
    }
}

TEST_CASE("Many small steps stay on the closed form", "[solid][growth]") {
    // 2e5 small steps after a first hour: the radius is then updated by Newton steps
    // (solid_bridge.hpp), whose error must not accumulate.
    const SolidBridge<SurfaceDiffusion> bridge{SurfaceDiffusion{iron()},
                                               parameters(Roughness::asperities(9, 10e-6))};
    const Contact<3> c = iron_pair(-1e-7);
    SolidBridge<SurfaceDiffusion>::History<3> h;
    bridge.update(c, h, bridge.step(3600.0, 1073.0), Interaction<3>{});
    const SinteringStep step = bridge.step(0.01, 1073.0);
    for (int k = 0; k < 200000; ++k)
        bridge.update(c, h, step, Interaction<3>{});
    CHECK(h.contact_time == Approx(5600.0));
    CHECK(h.neck_radius ==
          Approx(neck_radius(bridge.growth(), 10e-6, 1073.0, 5600.0)).epsilon(1e-9));
    CHECK(h.neck_radius == Approx(std::pow(h.growth, 1.0 / 7.0)).epsilon(1e-12));
}

TEST_CASE("A temperature ramp against its closed form", "[solid][growth]") {
    // T = T0 + r t: x^7 = P a^3 int D0 exp(-E/(R T)) / T dt
    //             = P a^3 D0 / r [E1(E/(R T1)) - E1(E/(R T0))],  P = 56 gamma delta^4 / k_B.
    const SinteringMaterial fe = iron();
    const double a = 10e-6, duration = 3600.0;
    const double p =
        56.0 * fe.surface_energy * std::pow(fe.lattice_constant, 4) / boltzmann_constant;
    const auto e1 = [](double x) {
        return boost::math::expint(1, x);
    };
    const auto integral = [&](const Arrhenius& d, double t0, double t1, double rate) {
        const double u0 = d.activation_energy / (gas_constant * t0);
        const double u1 = d.activation_energy / (gas_constant * t1);
        return p * a * a * a * d.frequency_factor / rate * (e1(u1) - e1(u0));
    };
    const SolidBridge<SurfaceDiffusion> bridge{SurfaceDiffusion{fe},
                                               parameters(Roughness::asperities(9, a))};
    const Contact<3> c = iron_pair(-1e-7);
    const auto grow = [&](double t0, double t1, int steps) {
        SolidBridge<SurfaceDiffusion>::History<3> h;
        const double dt = duration / steps;
        for (int k = 0; k < steps; ++k) {
            const double mid = t0 + (t1 - t0) * (k + 0.5) / steps;
            bridge.update(c, h, bridge.step(dt, mid), Interaction<3>{});
        }
        return h.growth;
    };

    SECTION("within one phase: second order in the step") {
        const double t0 = 800.0, t1 = 1100.0, rate = (t1 - t0) / duration;
        const double exact = integral(fe.surface_diffusivity.phase_at(900.0), t0, t1, rate);
        const double e100 = std::abs(grow(t0, t1, 100) / exact - 1.0);
        const double e200 = std::abs(grow(t0, t1, 200) / exact - 1.0);
        CHECK(e100 < 1e-3);
        CHECK(e100 / e200 == Approx(4.0).epsilon(0.02));
        // 10^4 steps of 0.36 s: 10^-4 of the 100-step error (a DEM step is far finer still).
        const double e10000 = std::abs(grow(t0, t1, 10000) / exact - 1.0);
        CHECK(e10000 == Approx(e100 * 1e-4).epsilon(0.01));
    }
    SECTION("across the alpha/gamma switch") {
        const double t0 = 1100.0, t1 = 1250.0, rate = (t1 - t0) / duration;
        const double exact = integral(fe.surface_diffusivity.phase_at(1100.0), t0, 1180.0, rate) +
                             integral(fe.surface_diffusivity.phase_at(1200.0), 1180.0, t1, rate);
        // The one step that straddles 1180 K uses one phase for all of it: its error is at
        // most dt a^3 |C(1180-) - C(1180+)|; the midpoint error elsewhere is far smaller.
        const int steps = 2000;
        const SurfaceDiffusion s{fe};
        const double jump =
            std::abs(s.coefficient(std::nextafter(1180.0, 0.0)) - s.coefficient(1180.0));
        const double bound = duration / steps * a * a * a * jump;
        CHECK(std::abs(grow(t0, t1, steps) - exact) < bound);
    }
}

TEST_CASE("Very long contacts stop at x = a", "[solid][growth][hard]") {
    const SolidBridge<SurfaceDiffusion> bridge{SurfaceDiffusion{iron()},
                                               parameters(Roughness::asperities(9, 10e-6))};
    SolidBridge<SurfaceDiffusion>::History<3> h;
    const Contact<3> c = iron_pair(-1e-7);
    for (int k = 0; k < 10; ++k)
        bridge.update(c, h, bridge.step(1e12, 1273.0), Interaction<3>{});
    CHECK(h.neck_radius == Approx(10e-6));
    CHECK(std::isfinite(h.growth));
    CHECK(bridge.tensile_strength(h) == Approx(20e6 * 9 * std::numbers::pi * 1e-10));
}

TEST_CASE("Roughness: n asperity necks or one neck of the sphere", "[solid][roughness]") {
    const Roughness rough = Roughness::asperities();
    CHECK(rough.neck_count() == 9);
    CHECK(rough.curvature_radius(100e-6, 100e-6) == 10e-6);
    const Roughness smooth = Roughness::smooth();
    CHECK(smooth.neck_count() == 1);
    CHECK(smooth.curvature_radius(100e-6, 50e-6) == 50e-6);
    CHECK(smooth.curvature_radius(100e-6, std::numeric_limits<double>::infinity()) == 100e-6);
    CHECK(neck_area(9, 1e-6) == Approx(9.0 * std::numbers::pi * 1e-12));
    CHECK(neck_force(20e6, neck_area(1, 1e-6)) == Approx(20e6 * std::numbers::pi * 1e-12));
}

TEST_CASE("Non-physical inputs give clear errors", "[solid][errors][hard]") {
    const SolidBridge<SurfaceDiffusion> bridge{SurfaceDiffusion{iron()},
                                               parameters(Roughness::asperities())};
    CHECK_THROWS_AS(bridge.step(not_a_number, 900.0), invalid_parameter);
    CHECK_THROWS_AS(bridge.step(-1e-6, 900.0), invalid_parameter);
    CHECK_THROWS_AS(bridge.step(1e-6, 0.0), invalid_parameter);
    CHECK_THROWS_AS(bridge.step(1e-6, not_a_number), invalid_parameter);
    CHECK_THROWS_AS(Roughness::asperities(0, 10e-6), invalid_parameter);
    CHECK_THROWS_AS(Roughness::asperities(9, -1e-6), invalid_parameter);
    CHECK_THROWS_AS(Roughness::asperities(9, not_a_number), invalid_parameter);
    SolidBridgeParameters p = parameters(Roughness::asperities());
    p.tensile_stiffness = 0.0;
    CHECK_THROWS_AS((SolidBridge<SurfaceDiffusion>{SurfaceDiffusion{iron()}, p}),
                    invalid_parameter);
    p = parameters(Roughness::asperities());
    p.normal_strength = not_a_number;
    CHECK_THROWS_AS((SolidBridge<SurfaceDiffusion>{SurfaceDiffusion{iron()}, p}),
                    invalid_parameter);
    SinteringMaterial fe = iron();
    fe.surface_energy = -1.0;
    CHECK_THROWS_AS(SurfaceDiffusion{fe}, invalid_parameter);
    CHECK_THROWS_AS(PiecewiseArrhenius({{-2.4, 2.42e5}, {1.0, 1.0}}, {1180.0}), invalid_parameter);
    CHECK_THROWS_AS(PiecewiseArrhenius({{2.4, 2.42e5}, {1.0, 1.0}}, {}), invalid_parameter);
    CHECK_THROWS_AS(PiecewiseArrhenius({{1, 1}, {1, 1}, {1, 1}}, {1200.0, 1100.0}),
                    invalid_parameter);
    const SurfaceDiffusion s{iron()};
    CHECK_THROWS_AS(neck_radius(s, 10e-6, 900.0, -1.0), invalid_parameter);
    CHECK_THROWS_AS(neck_radius(s, 0.0, 900.0, 1.0), invalid_parameter);
    CHECK_THROWS_AS(neck_radius(s, 10e-6, not_a_number, 1.0), invalid_parameter);
}
