// Reading and validating a scene's [gas] table (gas_scene.hpp).

#include "gas_scene.hpp"

#include "scene_table.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

namespace safire::gas {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

} // namespace

GasScene read_gas_scene(const Scene& scene) {
    const std::string file = scene.file.string();
    if (!scene.gas)
        throw scene_error(file + ": missing table [gas] (the gas phase: cells, inlet, ...)");
    // clang-format would put one key per line (it does for lists of 20 items or more).
    // clang-format off
    const TableReader k(&*scene.gas, "gas", file,
                        {"cells", "depth", "density", "viscosity", "drag", "inlet",
                         "superficial_velocity", "nozzle_count", "nozzle_width", "nozzle_placement",
                         "background_velocity", "step_ratio", "coupling", "start_up_time",
                         "min_voidage", "max_iterations", "tolerance", "pressure_relaxation",
                         "velocity_relaxation", "pulse", "umf", "averages"});
    // clang-format on
    GasScene g;
    const int dim = scene.dimension;

    const toml::node* cells = k.node("cells");
    const toml::array* list = cells ? cells->as_array() : nullptr;
    if (!cells)
        throw scene_error(file + ": missing key gas.cells (an array of " + std::to_string(dim) +
                          " cell counts, one per axis, x first)");
    if (!list || static_cast<int>(list->size()) != dim)
        k.fail("cells", *cells, "an array of " + std::to_string(dim) + " integers >= 1");
    for (int a = 0; a < dim; ++a) {
        const auto v = (*list)[static_cast<std::size_t>(a)].value<std::int64_t>();
        if (!v || *v < 1 || *v > 4096 || !(*list)[static_cast<std::size_t>(a)].is_integer())
            k.fail("cells", *cells,
                   "an array of " + std::to_string(dim) + " integers in [1, 4096]");
        g.cells[static_cast<std::size_t>(a)] = static_cast<int>(*v);
    }
    if (g.cells[static_cast<std::size_t>(dim - 1)] < 2)
        k.fail("cells", *cells, "at least 2 cells along the vertical");
    const std::array<double, 3> extent{scene.width, dim == 3 ? scene.depth : scene.height,
                                       scene.height};
    for (int a = 0; a < dim; ++a) {
        const double h = (a == dim - 1 ? scene.height : extent[static_cast<std::size_t>(a)]) /
                         g.cells[static_cast<std::size_t>(a)];
        if (h < scene.diameter)
            k.fail("cells", *cells,
                   "cells at least one particle diameter wide (axis " + std::to_string(a) +
                       " gives " + std::to_string(h) + " m)");
    }
    if (dim == 2)
        g.depth = k.number("depth", scene.diameter, 0.0, inf, true, "m");
    else
        k.forbid("depth", "a 3D bed's depth is bed.depth");
    g.gas.density = k.number("density", 1.15, 0.0, inf, true, "kg/m^3");
    g.gas.viscosity = k.number("viscosity", 1.75e-5, 0.0, inf, true, "Pa s");
    g.drag = k.choice("drag", "ergun_wen_yu", {"ergun_wen_yu", "di_felice"}) == "di_felice"
                 ? DragKind::di_felice
                 : DragKind::ergun_wen_yu;
    g.nozzles = k.choice("inlet", "distributor", {"distributor", "nozzles"}) == "nozzles";
    g.superficial_velocity = k.number("superficial_velocity", 0.0, 0.0, 100.0, false, "m/s");
    if (g.nozzles) {
        g.nozzle_count = static_cast<int>(k.integer("nozzle_count", 6, 1, 1000));
        g.nozzle_width = k.number("nozzle_width", scene.width / g.cells[0], 0.0,
                                  scene.width / g.nozzle_count, true, "m");
        g.background_velocity = k.number("background_velocity", 0.0, 0.0, 100.0, false, "m/s");
        g.nozzles_on_cells = k.choice("nozzle_placement", "even", {"even", "cells"}) == "cells";
    } else {
        for (const char* key :
             {"nozzle_count", "nozzle_width", "background_velocity", "nozzle_placement"})
            k.forbid(key, "only with inlet = \"nozzles\"");
    }
    g.step_ratio = static_cast<int>(k.integer("step_ratio", 10, 1, 100000));
    g.coupling = k.choice("coupling", "sequential", {"sequential", "lagged"}) == "lagged"
                     ? CouplingOrder::lagged
                     : CouplingOrder::sequential;
    g.start_up_time = k.number("start_up_time", 0.0, 0.0, inf, false, "s");
    g.min_voidage = k.number_open("min_voidage", 0.25, 0.0, 1.0, "(-)");
    g.solver.max_iterations =
        static_cast<int>(k.integer("max_iterations", g.solver.max_iterations, 1, 10000));
    g.solver.tolerance = k.number("tolerance", g.solver.tolerance, 0.0, 1.0, true, "(-)");
    g.solver.pressure_relaxation =
        k.number("pressure_relaxation", g.solver.pressure_relaxation, 0.0, 1.0, true, "(-)");
    g.solver.velocity_relaxation =
        k.number("velocity_relaxation", g.solver.velocity_relaxation, 0.0, 1.0, true, "(-)");

    if (const toml::table* p = k.table("pulse")) {
        const TableReader pk(p, "gas.pulse", file, {"velocity", "period", "duration", "width"});
        g.pulse = true;
        g.pulse_velocity =
            pk.number("velocity", std::nullopt, 0.0, 1000.0, true, "m/s in the opening");
        g.pulse_period = pk.number("period", 0.5, 0.0, inf, true, "s");
        g.pulse_duration = pk.number("duration", 0.1, 0.0, g.pulse_period, true, "s");
        g.pulse_width = pk.number("width", scene.width / g.cells[0], 0.0, scene.width, true, "m");
    }
    if (const toml::table* u = k.table("umf")) {
        const TableReader uk(u, "gas.umf", file, {"start_velocity", "hold", "ramp"});
        g.umf = true;
        g.umf_start_velocity = uk.number("start_velocity", 1.2, 0.0, 100.0, true, "m/s");
        g.umf_hold = uk.number("hold", 0.5, 0.0, inf, false, "s");
        g.umf_ramp = uk.number("ramp", 13.0, 0.0, inf, true, "s");
        if (g.start_up_time > g.umf_hold) {
            std::ostringstream why;
            why << file << ": gas.umf.hold = " << g.umf_hold
                << " s is shorter than gas.start_up_time = " << g.start_up_time
                << " s (the bed must reach start_velocity before the ramp down)";
            throw scene_error(why.str());
        }
    }
    if (const toml::table* a = k.table("averages")) {
        const TableReader ak(a, "gas.averages", file, {"from", "every"});
        g.averages.enabled = true;
        g.averages.from = ak.number("from", std::nullopt, 0.0, inf, false, "s");
        g.averages.every = static_cast<int>(ak.integer("every", 1, 1, 1'000'000));
    }
    return g;
}

} // namespace safire::gas
