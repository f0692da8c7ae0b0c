#pragma once
// What a fluidized-bed run leaves for its user (Mikami 1998, 3.2.3, "Outputs"): the bed
// pressure drop over time (CSV, and a PNG chart drawn by gnuplot when it is installed), and
// maps of voidage, gas pressure, gas velocity, mean particle velocity and granular temperature
// (Eq. 3.22) per gas cell as legacy VTK files for ParaView, and the voidage map as a PNG.

#include "../gas/coupling.hpp"
#include "../gas/fluidized_bed.hpp"
#include "cell_vtk.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace safire::gas {

// time, superficial velocity and pressure drop, one row per gas step.
void write_pressure_csv(const std::filesystem::path& file, const std::vector<PressureSample>& s);

// A PNG chart of column `y` against column `x` of a CSV written above (1-based columns), with
// an optional horizontal reference line; returns false (and writes nothing) without gnuplot.
bool plot_csv(const std::filesystem::path& csv, const std::filesystem::path& png, int x, int y,
              const std::string& x_label, const std::string& y_label, const std::string& title,
              double reference = 0.0, const std::string& reference_label = "");

// A grey-scale PNG of a cell field over a 2D grid (or the centre slice of a 3D one): black at
// `lo`, white at `hi`, each cell drawn as a square of `scale` pixels, the top of the bed up.
void write_cell_png(const std::filesystem::path& file, const std::vector<double>& field,
                    const std::array<int, 3>& cells, int dimension, double lo, double hi,
                    int scale = 8);

// The gas fields of the coupling's last step as a legacy VTK file (cell_vtk.hpp), to 6 digits.
template <int Dim, class Drag>
void write_gas_vtk(const std::filesystem::path& file, const GasCoupling<Dim, Drag>& c) {
    const auto& s = c.solver();
    CellVtk<Dim> vtk(file, c.grid(), "safire gas cells", 6);
    vtk.scalar("voidage", [&](std::size_t k) { return s.voidage()[k]; });
    vtk.scalar("pressure_Pa", [&](std::size_t k) { return s.pressure()[k]; });
    vtk.scalar("granular_temperature_m2_s2",
               [&](std::size_t k) { return c.granular_temperature()[k]; });
    vtk.vector("gas_velocity_m_s", [&](std::size_t k, int a) { return s.cell_velocity(a, k); });
    vtk.vector("particle_velocity_m_s",
               [&](std::size_t k, int a) { return c.mean_particle_velocity(a, k); });
}

} // namespace safire::gas
