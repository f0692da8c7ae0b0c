// The particle side of one gas step of safire (examples/safire/gas/coupling.hpp): voidage and
// mean particle velocity per cell (Mikami 1998, Eq. 3.1, spheres split across cell borders),
// the Ergun / Wen-Yu drag (Eqs. 3.2-3.7) per particle and cell, and the fluid force on every
// particle. Two beds: the thesis' 2D bed (Table 3.1: 14 000 particles of 1 mm, 41 x 105 cells
// of 3.76 x 3.64 mm, one diameter deep) and 3D bed A (Table 3.3: 150 000 particles of 1 mm in a
// 0.05 x 0.05 x 0.12 m column, 12 x 12 x 30 cells). The particles sit on a jittered lattice of
// pitch 1.1 d_p from the plate up, each with a random velocity of ~0.1 m/s. The gas step itself
// is bench_safire_gas_pressure.

#include "../examples/safire/gas/coupling.hpp"

#include <cohesive/fluidization/drag_ergun_wen_yu.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using namespace safire::gas;
namespace fl = cohesive::fluidization;

template <int Dim>
void coupling_step(benchmark::State& state, const typename StaggeredGrid<Dim>::Index& cells,
                   const typename StaggeredGrid<Dim>::Lengths& box, int count) {
    using Vec = cohesive::Vec<Dim>;
    const double d = 1e-3, pitch = 1.1 * d;
    const StaggeredGrid<Dim> grid(cells, box, {}, d);
    const GasProperties air{1.15, 1.75e-5};
    InflowPlan<Dim> plan;
    plan.distributor.initial = 1.2;
    GasCoupling<Dim, fl::ErgunWenYuDrag> coupling(SimpleSolver<Dim>(grid, air),
                                                  Inflow<Dim>(grid, plan),
                                                  fl::ErgunWenYuDrag(fl::Gas{1.15, 1.75e-5}));
    std::array<int, Dim> per_row{};
    for (int a = 0; a + 1 < Dim; ++a)
        per_row[a] = static_cast<int>(box[a] / pitch);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> jitter(-0.04 * d, 0.04 * d), speed(-0.1, 0.1);
    std::vector<Vec> x, v, force(count);
    std::vector<double> r(count, 0.5 * d);
    for (int p = 0; p < count; ++p) {
        Vec at, u;
        int rest = p;
        for (int a = 0; a < Dim; ++a) {
            const int i = a + 1 < Dim ? rest % per_row[a] : rest;
            rest = a + 1 < Dim ? rest / per_row[a] : 0;
            at[a] = (i + 0.5) * pitch + jitter(gen);
            u[a] = speed(gen);
        }
        x.push_back(at);
        v.push_back(u);
    }
    for (auto _ : state) {
        coupling.update_cells(x, v, r);
        coupling.update_drag(v, r);
        coupling.particle_forces(v, r, force);
        benchmark::DoNotOptimize(force.data());
    }
    state.counters["particles"] = count;
}

void thesis_2d_coupling(benchmark::State& state) {
    coupling_step<2>(state, {41, 105}, {0.154, 0.3825}, 14000);
}
void bed_a_coupling(benchmark::State& state) {
    coupling_step<3>(state, {12, 12, 30}, {0.05, 0.05, 0.12}, 150000);
}

BENCHMARK(thesis_2d_coupling)->Unit(benchmark::kMillisecond);
BENCHMARK(bed_a_coupling)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
