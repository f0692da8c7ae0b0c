// u_mf read off a defluidization curve (gas/umf.hpp): a synthetic curve with an Ergun packed
// branch meeting a plateau at a chosen u_mf, with noise, as `safire umf` records it.

#include <gas/umf.hpp>

#include <cohesive/fluidization/ergun.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace safire::gas;

TEST_CASE("u_mf: the packed branch meets the plateau where the curve was built to") {
    const cohesive::fluidization::Gas air{1.15, 1.75e-5};
    const double eps = 0.45, d = 1e-3, height = 0.09, umf = 0.68;
    const auto ergun = [&](double u) {
        return cohesive::fluidization::ergun_pressure_gradient(u, eps, d, air) * height;
    };
    const double plateau = ergun(umf);
    std::mt19937 gen(5);
    std::normal_distribution<double> noise(0.0, 0.05 * plateau);
    // u0 held at 1.2 m/s for 0.5 s, then ramped to zero over 6 s, one sample per 1 ms.
    const VelocitySchedule schedule{1.2, 0.5, 6.0};
    std::vector<PressureSample> s;
    for (int k = 0; k <= 6500; ++k) {
        const double t = 1e-3 * k, u = schedule.at(t);
        s.push_back({t, u, (u > umf ? plateau : ergun(u)) + noise(gen)});
    }
    const auto r = find_umf(s, 1.2, 0.25);
    CHECK(r.plateau_pressure_drop == Approx(plateau).epsilon(0.01));
    CHECK(r.umf == Approx(umf).epsilon(0.03));
    CHECK(r.packed_bins >= 3);
    // A curve that never leaves the plateau has no packed branch: no u_mf.
    for (auto& x : s)
        x.pressure_drop = plateau;
    CHECK(std::isnan(find_umf(s, 1.2, 0.25).umf));
}
