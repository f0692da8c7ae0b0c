#pragma once
// Fields per gas cell as a legacy VTK file (ASCII STRUCTURED_POINTS, CELL_DATA; opens in
// ParaView): the gas maps of a run and its time averages (gas_output.hpp, average_output.hpp).
// A 2D grid is one layer of cells, gas.depth thick; a 2D vector's third component is 0.

#include "../dem/errors.hpp"
#include "../gas/grid.hpp"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>

namespace safire::gas {

template <int Dim>
class CellVtk {
public:
    // Writes the header; numbers are printed to `precision` significant digits.
    CellVtk(const std::filesystem::path& file, const StaggeredGrid<Dim>& g, const char* title,
            int precision)
        : out_(file), cells_(g.cell_count()) {
        if (!out_)
            throw run_error("cannot write '" + file.string() + "'");
        out_.precision(precision);
        out_ << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET STRUCTURED_POINTS\n";
        out_ << "DIMENSIONS " << g.cells(0) + 1 << " " << g.cells(1) + 1 << " "
             << (Dim == 3 ? g.cells(2) + 1 : 2) << "\n";
        out_ << "ORIGIN " << g.origin(0) << " " << g.origin(1) << " "
             << (Dim == 3 ? g.origin(2) : 0.0) << "\n";
        out_ << "SPACING " << g.spacing(0) << " " << g.spacing(1) << " "
             << (Dim == 3 ? g.spacing(2) : g.depth()) << "\n";
        out_ << "CELL_DATA " << cells_ << "\n";
    }

    // value(k) for every cell k.
    template <class F>
    void scalar(const char* name, F&& value) {
        out_ << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
        for (std::size_t k = 0; k < cells_; ++k)
            out_ << value(k) << "\n";
    }
    // value(k, axis) for every cell k and axis < Dim.
    template <class F>
    void vector(const char* name, F&& value) {
        out_ << "VECTORS " << name << " double\n";
        for (std::size_t k = 0; k < cells_; ++k)
            out_ << value(k, 0) << " " << value(k, 1) << " " << (Dim == 3 ? value(k, 2) : 0.0)
                 << "\n";
    }

private:
    std::ofstream out_;
    std::size_t cells_;
};

} // namespace safire::gas
