#pragma once
// A run's time averages per gas cell (gas/time_averages.hpp) as it leaves them at its end:
// averages.vtk (cell_vtk.hpp) and averages.csv, one row per cell: its indices, its centre, the
// mean voidage, the mean particle velocity, the granular temperature, the number of samples and
// the solid volume summed over them. Numbers to 17 digits: they read back as the same doubles.

#include "../gas/grid.hpp"
#include "../gas/time_averages.hpp"
#include "cell_vtk.hpp"

#include <filesystem>
#include <fstream>
#include <limits>

namespace safire::gas {

inline constexpr int average_digits = std::numeric_limits<double>::max_digits10;

template <int Dim>
void write_average_vtk(const std::filesystem::path& file, const StaggeredGrid<Dim>& g,
                       const TimeAverages<Dim>& avg) {
    CellVtk<Dim> vtk(file, g, "safire time averages per gas cell", average_digits);
    vtk.scalar("mean_voidage", [&](std::size_t k) { return avg.voidage(k); });
    vtk.vector("mean_particle_velocity_m_s",
               [&](std::size_t k, int a) { return avg.velocity(a, k); });
    vtk.scalar("granular_temperature_m2_s2",
               [&](std::size_t k) { return avg.granular_temperature(k); });
    vtk.scalar("solid_volume_sum_m3", [&](std::size_t k) { return avg.solid_volume(k); });
}

template <int Dim>
void write_average_csv(const std::filesystem::path& file, const StaggeredGrid<Dim>& g,
                       const TimeAverages<Dim>& avg) {
    std::ofstream o(file);
    if (!o)
        throw run_error("cannot write '" + file.string() + "'");
    o.precision(average_digits);
    constexpr const char* index[] = {"i", "j", "k"};
    constexpr const char* axis[] = {"x", "y", "z"}; // the last axis is up: y in 2D
    for (int a = 0; a < Dim; ++a)
        o << index[a] << ",";
    for (int a = 0; a < Dim; ++a)
        o << axis[a] << "_m,";
    o << "mean_voidage,";
    for (int a = 0; a < Dim; ++a)
        o << "particle_velocity_" << axis[a] << "_m_s,";
    o << "granular_temperature_m2_s2,samples,solid_volume_sum_m3\n";
    for (std::size_t k = 0; k < g.cell_count(); ++k) {
        const auto c = g.cell_index(k);
        for (int a = 0; a < Dim; ++a)
            o << c[a] << ",";
        for (int a = 0; a < Dim; ++a)
            o << g.cell_center(a, c[a]) << ",";
        o << avg.voidage(k) << ",";
        for (int a = 0; a < Dim; ++a)
            o << avg.velocity(a, k) << ",";
        o << avg.granular_temperature(k) << "," << avg.samples() << "," << avg.solid_volume(k)
          << "\n";
    }
    if (!o)
        throw run_error("writing '" + file.string() + "' failed");
}

} // namespace safire::gas
