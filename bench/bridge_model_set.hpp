#pragma once
// The liquid-bridge force models (examples/common/liquid_models.hpp) and the inputs their cost is
// measured on, shared by bench_bridge_models (Google Benchmark) and bench_bridge_report
// (docs/bridge-models.md).

#include "liquid_models.hpp"

#include <cohesive/bridge/liquid/lian_rupture.hpp>

#include <benchmark/benchmark.h>

#include <numbers>
#include <string>
#include <vector>

namespace bridge_models {

using cohesive::BridgeGeometry;

struct Input {
    double volume_hat, contact_angle, gap_hat;
};

// The standard grid: V^ in {1e-5 .. 1e-2}, theta in {0 .. max} deg by 10, 20 gaps from 0 to
// (excluding) the Lian et al. rupture gap (the exact one is not known to the timed models).
inline std::vector<Input> standard_inputs(double max_angle_deg) {
    std::vector<Input> in;
    for (const double v : {1e-5, 1e-4, 1e-3, 1e-2})
        for (double deg = 0.0; deg <= max_angle_deg + 1e-9; deg += 10.0) {
            const double theta = deg * std::numbers::pi / 180.0;
            const double hc = cohesive::lian_rupture_gap_hat(v, theta);
            for (int k = 0; k < 20; ++k)
                in.push_back({v, theta, hc * k / 20.0});
        }
    return in;
}

// Registers "<model>/<geometry>": force_hat over the inputs; items = evaluations.
template <class M>
void register_force_benchmark(const std::string& name, const M& model, BridgeGeometry g,
                              std::vector<Input> inputs) {
    benchmark::RegisterBenchmark(
        (name + "/" + cohesive::to_string(g)).c_str(), [model, g, inputs](benchmark::State& state) {
            for (auto _ : state)
                for (const Input& p : inputs)
                    benchmark::DoNotOptimize(
                        model.force_hat(g, p.volume_hat, p.contact_angle, p.gap_hat));
            state.SetItemsProcessed(state.iterations() * static_cast<long>(inputs.size()));
        });
}

// Every model on both geometries (the exact solver on a few inputs: it takes milliseconds).
inline void register_all() {
    for (const auto g : {BridgeGeometry::sphere_sphere, BridgeGeometry::sphere_wall}) {
        const double max_deg = g == BridgeGeometry::sphere_sphere ? 50.0 : 30.0;
        const auto in = standard_inputs(max_deg);
        std::vector<Input> few;
        for (std::size_t i = 0; i < in.size(); i += in.size() / 6)
            few.push_back(in[i]);
        cohesive_examples::for_each_liquid_model([&](const auto& m) {
            register_force_benchmark(m.name, m.make(cohesive::Extrapolation::allow), g,
                                     m.uses & cohesive_examples::reference ? few : in);
        });
    }
}

} // namespace bridge_models
