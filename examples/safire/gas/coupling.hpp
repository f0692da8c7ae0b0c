#pragma once
// Two-way coupling of the gas grid and the particles (Mikami 1998, 3.2.2; Tsuji, Kawaguchi &
// Tanaka 1993). The force bookkeeping, stated once:
//   - the gas momentum equation carries -eps grad p - f, with f the drag ALONE summed over a
//     cell's particles per unit volume (simple_solver.hpp);
//   - each particle feels that drag's reaction plus -V_p grad p, and, because p is the pressure
//     in excess of the gas column's hydrostatic one, the gas column's buoyancy V_p rho_f g:
//         F_l = sum_c w_lc [K_lc (u_c - v_l) - V_p grad p_c] + V_p rho_f g e_up.
// The drag coefficient K (kg/s, drag = K (u - v)) comes from the closures of
// cohesive/fluidization (Ergun below voidage 0.8, Wen-Yu above, Eqs. 3.2-3.7, or Di Felice),
// evaluated per particle and cell with the cell's voidage and slip |u_c - <v>_c|. The gas sees
// beta_c = sum_l w_lc K_lc / V_cell and the K-weighted mean particle velocity, so the drag the
// particles take is exactly the drag the gas gives, evaluated with the same u_c. In a steady
// bed the sum of F_l over all particles then equals the pressure drop times the plate area,
// and a fluidized bed's pressure drop equals its weight less buoyancy per area.

#include "grid.hpp"
#include "inflow.hpp"
#include "simple_solver.hpp"
#include "voidage.hpp"

#include <cohesive/core/errors.hpp>
#include <cohesive/core/material.hpp>
#include <cohesive/core/vector.hpp>
#include <cohesive/fluidization/drag.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

namespace safire::gas {

struct CouplingSettings {
    double min_voidage = 0.25; // floor of a cell's voidage (-): overlapping spheres
    double gravity = 9.81;     // (m/s^2): the buoyancy of the gas column
};

template <int Dim, cohesive::fluidization::DragClosure Drag>
class GasCoupling {
public:
    using Vec = cohesive::Vec<Dim>;
    static constexpr int vertical = StaggeredGrid<Dim>::vertical;

    GasCoupling(SimpleSolver<Dim> solver, Inflow<Dim> inflow, Drag drag,
                CouplingSettings settings = {})
        : solver_(std::move(solver)), inflow_(std::move(inflow)), drag_(std::move(drag)),
          settings_(settings) {
        cohesive::require_in_open("gas.min_voidage", settings.min_voidage, 0.0, 1.0);
        cohesive::require_non_negative("gravity", settings.gravity);
        const std::size_t n = solver_.grid().cell_count();
        solid_volume_.assign(n, 0.0);
        temperature_.assign(n, 0.0);
        for (int a = 0; a < Dim; ++a)
            mean_velocity_[a].assign(n, 0.0);
    }

    SimpleSolver<Dim>& solver() { return solver_; }
    const SimpleSolver<Dim>& solver() const { return solver_; }
    const Inflow<Dim>& inflow() const { return inflow_; }
    const StaggeredGrid<Dim>& grid() const { return solver_.grid(); }

    // Throws invalid_parameter if a particle is wider than a cell (Eq. 3.1's split assumes a
    // sphere lies in at most two cells per axis).
    void check_particles(std::span<const double> radii) const {
        for (const double r : radii)
            for (int a = 0; a < Dim; ++a)
                if (2.0 * r > grid().spacing(a))
                    throw cohesive::invalid_parameter("gas cell size / particle diameter",
                                                      grid().spacing(a) / (2.0 * r), ">= 1");
    }

    // Voidage (Eq. 3.1), mean particle velocity and drag per cell from the particles' state;
    // then one gas step of dt (s) ending at time t (s); then the force on every particle.
    StepReport step(std::span<const Vec> x, std::span<const Vec> v, std::span<const double> r,
                    double t, double dt, std::span<Vec> force) {
        prepare(x, v, r, t);
        const StepReport report = solve(dt);
        particle_forces(v, r, force);
        return report;
    }

    // The same three parts apart, for a caller that solves the gas beside other work:
    // prepare() sets the solver's inputs from the particles and the inflow at time t; solve()
    // touches only the solver, so the particles may move meanwhile; particle_forces() reads
    // the cells' shares and drag of the last prepare() and the gas of the last solve().
    void prepare(std::span<const Vec> x, std::span<const Vec> v, std::span<const double> r,
                 double t) {
        update_cells(x, v, r);
        update_drag(v, r);
        inflow_.fill(t, solver_.inflow());
    }
    StepReport solve(double dt) { return solver_.step(dt); }

    // Steps 1-2 alone (the drag uses the gas velocity of the last step).
    void update_cells(std::span<const Vec> x, std::span<const Vec> v, std::span<const double> r) {
        const auto& g = grid();
        const double cell_volume = g.cell_volume();
        shares_.resize(x.size());
        std::fill(solid_volume_.begin(), solid_volume_.end(), 0.0);
        std::fill(temperature_.begin(), temperature_.end(), 0.0);
        for (int a = 0; a < Dim; ++a)
            std::fill(mean_velocity_[a].begin(), mean_velocity_[a].end(), 0.0);
        for (std::size_t p = 0; p < x.size(); ++p) {
            shares_[p] = cell_shares(g, x[p], r[p]);
            const double vp = cohesive::sphere_volume(r[p]);
            for (int k = 0; k < shares_[p].count; ++k) {
                const std::size_t c = shares_[p].cell[k];
                const double w = shares_[p].weight[k] * vp;
                solid_volume_[c] += w;
                for (int a = 0; a < Dim; ++a)
                    mean_velocity_[a][c] += w * v[p][a];
            }
        }
        auto& eps = solver_.voidage();
        for (std::size_t c = 0; c < eps.size(); ++c) {
            eps[c] = std::max(settings_.min_voidage, 1.0 - solid_volume_[c] / cell_volume);
            if (solid_volume_[c] > 0.0)
                for (int a = 0; a < Dim; ++a)
                    mean_velocity_[a][c] /= solid_volume_[c];
        }
        // Granular temperature (Mikami 1998, Eq. 3.22): <(v - <v>)^2> / Dim, volume-weighted.
        for (std::size_t p = 0; p < x.size(); ++p) {
            const double vp = cohesive::sphere_volume(r[p]);
            for (int k = 0; k < shares_[p].count; ++k) {
                const std::size_t c = shares_[p].cell[k];
                double d2 = 0.0;
                for (int a = 0; a < Dim; ++a) {
                    const double d = v[p][a] - mean_velocity_[a][c];
                    d2 += d * d;
                }
                temperature_[c] += shares_[p].weight[k] * vp * d2;
            }
        }
        for (std::size_t c = 0; c < temperature_.size(); ++c)
            temperature_[c] =
                solid_volume_[c] > 0.0 ? temperature_[c] / (Dim * solid_volume_[c]) : 0.0;
    }

    void update_drag(std::span<const Vec> v, std::span<const double> r) {
        const auto& eps = solver_.voidage();
        auto& beta = solver_.drag_coefficient();
        const std::size_t n = eps.size();
        slip_.resize(n);
        for (std::size_t c = 0; c < n; ++c) {
            double s2 = 0.0;
            for (int a = 0; a < Dim; ++a) {
                const double s = solver_.cell_velocity(a, c) - mean_velocity_[a][c];
                s2 += s * s;
            }
            slip_[c] = std::sqrt(s2);
        }
        std::fill(beta.begin(), beta.end(), 0.0);
        for (int a = 0; a < Dim; ++a)
            std::fill(solver_.particle_velocity(a).begin(), solver_.particle_velocity(a).end(),
                      0.0);
        coefficient_.resize(shares_.size());
        for (std::size_t p = 0; p < shares_.size(); ++p)
            for (int k = 0; k < shares_[p].count; ++k) {
                const std::size_t c = shares_[p].cell[k];
                const double kc =
                    shares_[p].weight[k] * drag_.coefficient(eps[c], slip_[c], 2.0 * r[p]);
                coefficient_[p][k] = kc;
                beta[c] += kc;
                for (int a = 0; a < Dim; ++a)
                    solver_.particle_velocity(a)[c] += kc * v[p][a];
            }
        const double cell_volume = grid().cell_volume();
        for (std::size_t c = 0; c < n; ++c) {
            if (beta[c] > 0.0)
                for (int a = 0; a < Dim; ++a)
                    solver_.particle_velocity(a)[c] /= beta[c];
            beta[c] /= cell_volume;
        }
    }

    // The fluid force on every particle (N): drag + pressure gradient + gas-column buoyancy.
    void particle_forces(std::span<const Vec> v, std::span<const double> r,
                         std::span<Vec> force) const {
        const double rho = solver_.gas().density;
        const std::size_t n = grid().cell_count();
        gradient_.resize(n);
        gas_velocity_.resize(n);
        for (std::size_t c = 0; c < n; ++c)
            for (int a = 0; a < Dim; ++a) {
                gradient_[c][a] = solver_.pressure_gradient(a, c);
                gas_velocity_[c][a] = solver_.cell_velocity(a, c);
            }
        for (std::size_t p = 0; p < shares_.size(); ++p) {
            const double vp = cohesive::sphere_volume(r[p]);
            Vec f = Vec::Zero();
            for (int k = 0; k < shares_[p].count; ++k) {
                const std::size_t c = shares_[p].cell[k];
                f += coefficient_[p][k] * (gas_velocity_[c] - v[p]) -
                     shares_[p].weight[k] * vp * gradient_[c];
            }
            f[vertical] += vp * rho * settings_.gravity;
            force[p] = f;
        }
    }

    // Fields for output, per cell.
    const std::vector<double>& voidage() const { return solver_.voidage(); }
    const std::vector<double>& granular_temperature() const { return temperature_; }
    const std::vector<double>& solid_volume() const { return solid_volume_; }
    double mean_particle_velocity(int axis, std::size_t c) const { return mean_velocity_[axis][c]; }

private:
    SimpleSolver<Dim> solver_;
    Inflow<Dim> inflow_;
    Drag drag_;
    CouplingSettings settings_;
    std::vector<CellShares<Dim>> shares_;
    std::vector<std::array<double, CellShares<Dim>::max_cells>> coefficient_;
    std::vector<double> solid_volume_, temperature_, slip_;
    std::array<std::vector<double>, Dim> mean_velocity_;
    mutable std::vector<Vec> gradient_, gas_velocity_;
};

} // namespace safire::gas
