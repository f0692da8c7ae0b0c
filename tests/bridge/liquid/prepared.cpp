// Prepared force models (force_model.hpp, PreparedForceModel): a bridge's (V^, theta) looked up
// once when it forms. The prepared evaluation must be the model's force: for the table, an
// independent 4-point Lagrange / linear interpolation of the table's own data (its documented
// scheme, written here from the nodes), for the regression Eq. 2.8 written out; and a bridge must
// pull with the preparation of the bridge it holds (its own volume), through every event.
#include "contacts.hpp"
#include "exponential_model.hpp"

#include <cohesive/bridge/liquid/liquid_bridge.hpp>
#include <cohesive/bridge/liquid/mikami_regression.hpp>
#include <cohesive/bridge/liquid/tabulated_exact.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

using namespace cohesive;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double gamma_water = 0.07275; // N/m
const double deg = pi / 180.0;

static_assert(PreparedForceModel<TabulatedExact>);
static_assert(PreparedForceModel<MikamiRegression>);
static_assert(!PreparedForceModel<ExponentialModel>);
// A model without a preparation keeps the bridge history as small as before.
static_assert(sizeof(LiquidBridge<ExponentialModel>::History<3>) ==
              2 * sizeof(LiquidFilms::Units) + 6 * sizeof(double));

// 4-point Lagrange weights at axis position s (in steps from the axis start) on the nodes
// first..first+3, the first chosen so that s lies in the middle interval where it can.
struct Stencil {
    int first;
    std::array<double, 4> weight;
};
Stencil lagrange(const bridge_table::Axis& a, double x) {
    const double s = (x - a.start) / a.step;
    const int first = std::clamp(static_cast<int>(std::floor(s)) - 1, 0, a.count - 4);
    Stencil st{first, {}};
    for (int m = 0; m < 4; ++m) {
        double w = 1.0;
        for (int l = 0; l < 4; ++l)
            if (l != m)
                w *= (s - (first + l)) / (m - l);
        st.weight[static_cast<std::size_t>(m)] = w;
    }
    return st;
}

double clamp_to(const bridge_table::Axis& a, double x) {
    return std::clamp(x, a.start, a.start + (a.count - 1) * a.step);
}

// The table's documented scheme from its raw data: h_c^ bicubic in (ln V^, theta); values
// bilinear in (ln V^, theta) of cubics in q, q^2 = 1 - sqrt(1 - h^ / h_c^); 0 from h_c^ on.
double reference(const bridge_table::Table& t, const double* values, double volume_hat,
                 double theta, double gap_hat) {
    const double x = clamp_to(t.ln_volume, std::log(volume_hat));
    const double a = clamp_to(t.angle, theta);
    const Stencil cv = lagrange(t.ln_volume, x), ca = lagrange(t.angle, a);
    double hc = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k)
            hc += cv.weight[static_cast<std::size_t>(i)] * ca.weight[static_cast<std::size_t>(k)] *
                  t.rupture[(cv.first + i) * t.angle.count + ca.first + k];
    if (gap_hat >= hc)
        return 0.0;
    const double u = std::max(gap_hat, 0.0) / hc;
    const Stencil cq = lagrange(t.gap, std::sqrt(1.0 - std::sqrt(1.0 - u)));
    const auto cell = [](const bridge_table::Axis& axis, double y) {
        const double s = (y - axis.start) / axis.step;
        const int low = std::clamp(static_cast<int>(std::floor(s)), 0, axis.count - 2);
        return std::pair{low, s - low};
    };
    const auto [iv, tv] = cell(t.ln_volume, x);
    const auto [it, ta] = cell(t.angle, a);
    const auto along_gap = [&](int v, int k) {
        double f = 0.0;
        for (int m = 0; m < 4; ++m)
            f += cq.weight[static_cast<std::size_t>(m)] *
                 values[(v * t.angle.count + k) * t.gap.count + cq.first + m];
        return f;
    };
    return (1.0 - tv) * ((1.0 - ta) * along_gap(iv, it) + ta * along_gap(iv, it + 1)) +
           tv * ((1.0 - ta) * along_gap(iv + 1, it) + ta * along_gap(iv + 1, it + 1));
}

} // namespace

TEST_CASE("table: the prepared force is the table's interpolation, across its box and clamped "
          "outside",
          "[liquid_bridge][prepared]") {
    const TabulatedExact model(Extrapolation::allow);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const BridgeGeometry g : {BridgeGeometry::sphere_sphere, BridgeGeometry::sphere_wall}) {
        const bridge_table::Table& t = g == BridgeGeometry::sphere_sphere
                                           ? bridge_table::sphere_table
                                           : bridge_table::wall_table;
        const ValidityRange box = TabulatedExact::validity(g);
        const double ln_lo = std::log(box.volume_hat_min), ln_hi = std::log(box.volume_hat_max);
        // Random points, the box's corners and points beyond it (clamped to the box).
        std::vector<std::pair<double, double>> points;
        for (int n = 0; n < 1500; ++n)
            points.emplace_back(std::exp(ln_lo + (ln_hi - ln_lo) * unit(rng)),
                                box.contact_angle_max * unit(rng));
        for (const double v : {box.volume_hat_min, box.volume_hat_max, 1e-7, 0.3})
            for (const double theta : {0.0, box.contact_angle_max, box.contact_angle_max + 5 * deg})
                points.emplace_back(v, theta);
        double worst = 0.0;
        for (const auto& [v, theta] : points) {
            const auto p = model.prepare(g, v, theta);
            CHECK(p.rupture_gap_hat == model.rupture_gap_hat(g, v, theta));
            // The last gap below rupture, where h / h_c is 1 to rounding: the force stays
            // finite, attractive and continuous (one ulp of h / h_c moves q by at most
            // sqrt(ulp) ~ 1.5e-8 at the fold).
            const double last = std::nextafter(p.rupture_gap_hat, 0.0);
            const double at_fold = model.force_hat(g, p, last);
            REQUIRE(std::isfinite(at_fold));
            CHECK(at_fold > 0.0);
            CHECK(at_fold ==
                  Approx(model.force_hat(g, p, std::nextafter(last, 0.0))).epsilon(1e-7));
            // In overlap and at contact (the table's shortcut there), then anywhere up to and
            // beyond rupture.
            for (int n = 0; n < 8; ++n) {
                const double at_start[] = {-0.01, 0.0};
                const double h = (n < 2 ? at_start[n] : 1.02 * unit(rng)) * p.rupture_gap_hat;
                const double prepared = model.force_hat(g, p, h);
                const double expected = reference(t, t.force, v, theta, h);
                CHECK(prepared == model.force_hat(g, v, theta, h));
                CHECK(prepared == Approx(expected).epsilon(1e-11).margin(1e-12));
                CHECK(model.filling_angle(g, v, theta, h) ==
                      Approx(reference(t, t.filling, v, theta, h)).epsilon(1e-11).margin(1e-12));
                if (expected != 0.0)
                    worst = std::max(worst, std::abs(prepared / expected - 1.0));
            }
        }
        INFO(to_string(g) << ": largest relative difference " << worst);
        CHECK(worst < 1e-11);
    }
}

TEST_CASE("regression: the prepared force is Eq. 2.8 with Eqs. 2.9-2.12",
          "[liquid_bridge][prepared]") {
    const MikamiRegression model;
    const MikamiCoefficients k = MikamiCoefficients::printed();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const BridgeGeometry g : {BridgeGeometry::sphere_sphere, BridgeGeometry::sphere_wall}) {
        const MikamiForceFit& f = g == BridgeGeometry::sphere_sphere ? k.sphere : k.wall;
        for (int n = 0; n < 500; ++n) {
            const double v = std::exp(std::log(1e-5) + std::log(1e3) * unit(rng));
            const double theta = 50.0 * deg * unit(rng);
            const double lv = std::log(v);
            const double hc = g == BridgeGeometry::sphere_sphere
                                  ? (0.62 * theta + 0.99) * std::pow(v, 0.34)
                                  : (0.22 * theta + 0.95) * std::pow(v, 0.32);
            const double h = (1.1 * unit(rng) - 0.05) * hc;
            const double expected =
                h >= hc ? 0.0
                        : std::exp(f.a * std::pow(v, f.b) * std::max(h, 0.0) +
                                   (f.b_t * lv + f.c_t) * theta * theta + f.b_v * lv + f.c_v) +
                              f.c_1 * lv + f.c_0;
            const auto p = model.prepare(g, v, theta);
            CHECK(model.force_hat(g, p, h) == model.force_hat(g, v, theta, h));
            CHECK(model.force_hat(g, p, h) == Approx(expected).epsilon(1e-13));
        }
    }
}

TEST_CASE("a bridge pulls with the preparation of the bridge it holds, through every event",
          "[liquid_bridge][prepared]") {
    const double r = 0.5e-3, volume_hat = 1e-2;
    const LiquidBridge<TabulatedExact> bridge{
        TabulatedExact{}, {.surface_tension = gamma_water, .volume_hat = volume_hat}};
    using H = LiquidBridge<TabulatedExact>::History<3>;
    // Films: particle 0 holds one drop, 1 and 2 plenty, 3 half a drop.
    LiquidFilms films(4, LiquidFilms::quantum_for(half_bridge_volume(r, volume_hat)));
    films.fill_half_bridges(0, r, volume_hat, 1);
    films.fill_half_bridges(1, r, volume_hat, 6);
    films.fill_half_bridges(2, r, volume_hat, 6);
    films.set_volume(3, 0.5 * half_bridge_volume(r, volume_hat));

    const auto check_along = [&](const auto& at, H& h) {
        REQUIRE(h.bridged());
        for (const double s : {-0.02, 0.0, 0.1, 0.5, 0.9, 0.999}) {
            const auto c = at(s * h.rupture_gap);
            const double unprepared = bridge.pull(c, h.volume_hat, h.rupture_gap);
            CHECK(unprepared > 0.0);
            CHECK(bridge.respond(c, h, 1e-6).elastic_pull == unprepared);
        }
    };
    const auto pair = [&](double gap) {
        return pair_at(gap, r, r);
    };
    const auto wall = [&](double gap) {
        return wall_at(gap, r);
    };

    H full, small, on_wall;
    bridge.update(pair(-1e-7), full, films, 1, 2); // two full drops: V^ = 1e-2
    CHECK(full.volume_hat == Approx(volume_hat).epsilon(1e-9));
    check_along(pair, full);
    bridge.update(pair(-1e-7), small, films, 0, 3); // one and a half drops
    CHECK(small.volume_hat == Approx(0.75 * volume_hat).epsilon(1e-6));
    check_along(pair, small);
    CHECK(small.prepared.rupture_gap_hat < full.prepared.rupture_gap_hat);
    bridge.update(wall(-1e-7), on_wall, films, 2, LiquidFilms::no_particle);
    check_along(wall, on_wall);

    // Rupture clears the preparation; a re-formed bridge of another volume gets its own.
    bridge.update(pair(1.01 * full.rupture_gap), full, films, 1, 2);
    CHECK_FALSE(full.bridged());
    CHECK(full.prepared.rupture_gap_hat == 0.0);
    bridge.update(pair(1.01 * small.rupture_gap), small, films, 0, 3);
    H reformed;
    bridge.update(pair(0.0), reformed, films, 3, 1); // half a drop and a full one
    CHECK(reformed.volume_hat == Approx(0.75 * volume_hat).epsilon(1e-6));
    check_along(pair, reformed);
}
