// Cost per contact of the wet law ContactLaw<LinearSpringDashpot, Coulomb,
// LiquidBridge<MikamiRegression>> beside the dry ContactLaw<LinearSpringDashpot, Coulomb>, on the
// same contacts in the same run (the thesis' 2D bed: d_p = 1 mm, k = 800 N/m, e = 0.9, mu = 0.3,
// V^ = 1e-2, theta = 0). Two sets of 4096 sphere-sphere contacts with random normals and
// velocities:
//   touching: every pair overlaps (0 to 10 um), so both laws do all their work;
//   candidates: gaps uniform in [-10 um, h_c), what a neighbor list sized to the wet reach hands
//               the law; the dry law returns early for the pairs apart.
// The force models with and without their preparation (force_model.hpp, PreparedForceModel:
// the bridge looks (V^, theta) up once when it forms): *_table and *_unprepared.
// Each benchmark evaluates all 4096 contacts per iteration; items/s = contacts/s.
#include <cohesive/bridge/liquid/liquid_bridge.hpp>
#include <cohesive/bridge/liquid/mikami_regression.hpp>
#include <cohesive/bridge/liquid/tabulated_exact.hpp>
#include <cohesive/bridge/liquid/viscous_bridge.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>
#include <cohesive/friction/coulomb.hpp>
#include <cohesive/law/contact_law.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

using namespace cohesive;

namespace {

constexpr std::size_t contact_count = 4096;
constexpr double radius = 0.5e-3, volume_hat = 1e-2, dt = 25.9e-6;

// A model without its preparation: the bridge passes (V^, theta) at every evaluation.
template <class Model>
struct Unprepared {
    Model model = Model();
    double force_hat(BridgeGeometry g, double v, double theta, double h) const {
        return model.force_hat(g, v, theta, h);
    }
    double rupture_gap_hat(BridgeGeometry g, double v, double theta) const {
        return model.rupture_gap_hat(g, v, theta);
    }
    ValidityRange validity() const { return model.validity(); }
};

template <class Model = MikamiRegression>
using WetLawOf = ContactLaw<LinearSpringDashpot, Coulomb, LiquidBridge<Model>>;
using Bridge = LiquidBridge<MikamiRegression>;
using DryLaw = ContactLaw<LinearSpringDashpot, Coulomb>;
using WetLaw = WetLawOf<>;
using ViscousWetLaw = ContactLaw<LinearSpringDashpot, Coulomb, ViscousBridge<Bridge>>;

template <class Model = MikamiRegression>
LiquidBridge<Model> bridge() {
    return LiquidBridge<Model>{
        Model{}, {.surface_tension = 0.07275, .volume_hat = volume_hat, .contact_angle = 0.0}};
}
DryLaw dry_law() {
    return DryLaw{LinearSpringDashpot{800.0, 0.9}, Coulomb{0.3}};
}
template <class Model = MikamiRegression>
WetLawOf<Model> wet_law() {
    return WetLawOf<Model>{LinearSpringDashpot{800.0, 0.9}, Coulomb{0.3}, bridge<Model>()};
}
ViscousWetLaw viscous_wet_law() {
    return ViscousWetLaw{LinearSpringDashpot{800.0, 0.9}, Coulomb{0.3},
                         ViscousBridge<Bridge>{bridge(), 1.0e-3, 1e-7}};
}

std::vector<Contact<3>> contacts(bool all_touching) {
    std::mt19937_64 rng(42);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double reach = bridge().reach(radius, radius);
    const double mass = 2650.0 * 4.0 / 3.0 * 3.141592653589793 * radius * radius * radius;
    std::vector<Contact<3>> out;
    for (std::size_t k = 0; k < contact_count; ++k) {
        Vec<3> n{normal(rng), normal(rng), normal(rng)};
        n.normalize();
        const double gap = all_touching ? -1e-5 * unit(rng) : -1e-5 + (reach + 1e-5) * unit(rng);
        const Vec<3> vj{0.1 * normal(rng), 0.1 * normal(rng), 0.1 * normal(rng)};
        const Vec<3> w{10.0 * normal(rng), 10.0 * normal(rng), 10.0 * normal(rng)};
        out.push_back(sphere_sphere<3>(Vec<3>::Zero(), (2.0 * radius + gap) * n, Vec<3>::Zero(), vj,
                                       w, Vec<3>::Zero(), radius, radius, mass, mass));
    }
    return out;
}

// Histories with a live bridge on every pair (formed on touching, then moved to its gap).
template <class Law>
std::vector<typename Law::template History<3>> histories(const Law& law,
                                                         const std::vector<Contact<3>>& cs) {
    std::vector<typename Law::template History<3>> hs(cs.size());
    if constexpr (Law::has_cohesion) {
        LiquidFilms films(2 * cs.size(),
                          LiquidFilms::quantum_for(half_bridge_volume(radius, volume_hat)));
        for (std::size_t i = 0; i < films.size(); ++i)
            films.fill_half_bridges(i, radius, volume_hat, half_bridges_2d);
        for (std::size_t k = 0; k < cs.size(); ++k) {
            Contact<3> touching = cs[k];
            touching.gap = -1e-7;
            law.update(touching, hs[k], films, 2 * k, 2 * k + 1);
        }
    }
    return hs;
}

template <class Law>
void interact_all(benchmark::State& state, const Law& law, bool all_touching) {
    const auto cs = contacts(all_touching);
    auto hs = histories(law, cs);
    for (auto _ : state) {
        for (std::size_t k = 0; k < cs.size(); ++k) {
            const auto f = law.interact(cs[k], hs[k], dt);
            benchmark::DoNotOptimize(f.force.data());
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(cs.size()));
}

// A whole wet step per contact: update() (no event: the bridges live on) and interact().
template <class Law>
void update_and_interact_all(benchmark::State& state, const Law& law, bool all_touching) {
    const auto cs = contacts(all_touching);
    auto hs = histories(law, cs);
    LiquidFilms films(2 * cs.size(), 1e-24);
    for (auto _ : state) {
        for (std::size_t k = 0; k < cs.size(); ++k) {
            law.update(cs[k], hs[k], films, 2 * k, 2 * k + 1);
            const auto f = law.interact(cs[k], hs[k], dt);
            benchmark::DoNotOptimize(f.force.data());
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(cs.size()));
}

void BM_dry_touching(benchmark::State& s) {
    interact_all(s, dry_law(), true);
}
void BM_wet_touching(benchmark::State& s) {
    interact_all(s, wet_law(), true);
}
void BM_wet_update_touching(benchmark::State& s) {
    update_and_interact_all(s, wet_law(), true);
}
void BM_wet_viscous_touching(benchmark::State& s) {
    interact_all(s, viscous_wet_law(), true);
}
void BM_dry_candidates(benchmark::State& s) {
    interact_all(s, dry_law(), false);
}
void BM_wet_candidates(benchmark::State& s) {
    interact_all(s, wet_law(), false);
}
void BM_wet_update_candidates(benchmark::State& s) {
    update_and_interact_all(s, wet_law(), false);
}
void BM_wet_touching_unprepared(benchmark::State& s) {
    interact_all(s, wet_law<Unprepared<MikamiRegression>>(), true);
}
void BM_wet_touching_table(benchmark::State& s) {
    interact_all(s, wet_law<TabulatedExact>(), true);
}
void BM_wet_touching_table_unprepared(benchmark::State& s) {
    interact_all(s, wet_law<Unprepared<TabulatedExact>>(), true);
}
void BM_wet_candidates_table(benchmark::State& s) {
    interact_all(s, wet_law<TabulatedExact>(), false);
}
void BM_wet_candidates_table_unprepared(benchmark::State& s) {
    interact_all(s, wet_law<Unprepared<TabulatedExact>>(), false);
}

} // namespace

BENCHMARK(BM_dry_touching);
BENCHMARK(BM_wet_touching);
BENCHMARK(BM_wet_update_touching);
BENCHMARK(BM_wet_viscous_touching);
BENCHMARK(BM_dry_candidates);
BENCHMARK(BM_wet_candidates);
BENCHMARK(BM_wet_update_candidates);
BENCHMARK(BM_wet_touching_unprepared);
BENCHMARK(BM_wet_touching_table);
BENCHMARK(BM_wet_touching_table_unprepared);
BENCHMARK(BM_wet_candidates_table);
BENCHMARK(BM_wet_candidates_table_unprepared);

BENCHMARK_MAIN();
