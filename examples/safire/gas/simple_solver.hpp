#pragma once
// The gas phase of SAFIRE: the locally averaged continuity and momentum equations of an
// inviscid gas that exchanges momentum with the particles by drag only (Mikami 1998,
// Eqs. 3.11-3.12, after Anderson & Jackson 1967):
//   d(eps)/dt + div(eps u) = 0
//   rho_f [d(eps u)/dt + div(eps u u)] = -eps grad p - beta (u - v)
// on a staggered grid with first-order upwind convection and a fully implicit time step,
// solved by SIMPLE (Patankar 1980, Ch. 6; Mikami 1998, Appendix A, Eqs. A.1-A.16).
//
// u is the interstitial gas velocity, eps u the superficial one. p is the pressure in excess of
// the gas column's hydrostatic pressure (the thesis' momentum equation has no gas weight), so a
// particle's buoyancy is added apart (coupling.hpp). beta (kg/m^3/s) is the drag per unit volume
// and unit slip, given per cell by the coupling; the drag term is treated implicitly in u and
// split half-half onto the two faces of a cell (Eq. A.6: (F_ie + F_iw) / 2).
//
// Continuity (Eq. A.2) keeps d(eps)/dt: the voidage of the new time level comes from the
// particles' positions, the old one from the previous gas step, and their difference enters
// the pressure-correction source b (Eq. A.16) as gas displaced by the particles.
//
// Boundaries (Mikami 1998, 3.2.3): walls (normal velocity 0) on the sides, the plate's inflow
// (inflow.hpp) at the bottom, and at the top an outflow into a ghost row held at p = 0 whose
// velocity and voidage repeat the top cells (zero gradient).

#include "grid.hpp"

#include <cohesive/core/errors.hpp>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace safire::gas {

struct GasProperties {
    double density;   // rho_f (kg/m^3)
    double viscosity; // mu (Pa s)
};

// How the pressure-correction equation (symmetric positive definite) is solved: a sparse
// Cholesky factorization (its ordering computed once, the grid's pattern never changes) or
// conjugate gradients with a Jacobi or incomplete-Cholesky preconditioner
// (docs/performance.md, "Gas step", compares them). `automatic` takes the faster on the
// thesis' grids: Cholesky in 2D (little fill on a 41-wide grid), CG + Jacobi in 3D.
enum class PressureSolverKind { automatic, cholesky, cg_jacobi, cg_incomplete_cholesky };

struct SimpleSettings {
    PressureSolverKind pressure_solver = PressureSolverKind::automatic;
    int max_iterations = 50; // SIMPLE outer iterations per time step
    double tolerance = 1e-5; // mass residual / inflow at which a step has converged
    double pressure_relaxation = 0.8;
    double velocity_relaxation = 0.8;
    // Gauss-Seidel sweeps on the momentum equations per SIMPLE iteration. In a dense bed one
    // would do (drag makes them diagonal), but a jet into gas without particles needs more to
    // converge (tests/safire_gas/pulse.cpp fails with one).
    int momentum_sweeps = 4;
    double linear_tolerance = 1e-6; // relative residual of a CG pressure-correction solve
};

struct StepReport {
    int iterations = 0;
    double mass_residual = 0.0; // sum |continuity imbalance| / reference flow (-)
    bool converged = false;
};

template <int Dim>
class SimpleSolver {
public:
    static constexpr int vertical = StaggeredGrid<Dim>::vertical;
    using Grid = StaggeredGrid<Dim>;
    using Index = typename Grid::Index;

    SimpleSolver(Grid grid, GasProperties gas, SimpleSettings settings = {})
        : grid_(std::move(grid)), gas_(gas), settings_(settings) {
        cohesive::require_positive("gas.density", gas.density);
        cohesive::require_positive("gas.viscosity", gas.viscosity);
        if (settings.max_iterations < 1)
            throw cohesive::invalid_parameter("gas.max_iterations", settings.max_iterations,
                                              ">= 1");
        cohesive::require_positive("gas.tolerance", settings.tolerance);
        if (settings.momentum_sweeps < 1)
            throw cohesive::invalid_parameter("gas.momentum_sweeps", settings.momentum_sweeps,
                                              ">= 1");
        cohesive::require_in_left_open("gas.pressure_relaxation", settings.pressure_relaxation, 0.0,
                                       1.0);
        cohesive::require_in_left_open("gas.velocity_relaxation", settings.velocity_relaxation, 0.0,
                                       1.0);
        if (settings_.pressure_solver == PressureSolverKind::automatic)
            settings_.pressure_solver =
                Dim == 2 ? PressureSolverKind::cholesky : PressureSolverKind::cg_jacobi;
        if (grid_.cells(vertical) < 2)
            throw cohesive::invalid_parameter("gas.cells (vertical)", grid_.cells(vertical),
                                              ">= 2");
        const std::size_t n = grid_.cell_count();
        for (int a = 0; a < Dim; ++a) // face ids are stored in 32 bits
            if (grid_.face_count(a) > UINT32_MAX)
                throw cohesive::invalid_parameter(
                    "gas faces per axis", static_cast<double>(grid_.face_count(a)), "<= 2^32 - 1");
        pressure_.assign(n, 0.0);
        voidage_.assign(n, 1.0);
        voidage_old_.assign(n, 1.0);
        beta_.assign(n, 0.0);
        for (int a = 0; a < Dim; ++a) {
            velocity_[a].assign(grid_.face_count(a), 0.0);
            velocity_old_[a].assign(grid_.face_count(a), 0.0);
            particle_velocity_[a].assign(n, 0.0);
            face_voidage_[a].assign(grid_.face_count(a), 1.0);
            pressure_coefficient_[a].assign(grid_.face_count(a), 0.0);
        }
        std::size_t bottom = 1;
        for (int a = 0; a < Dim - 1; ++a)
            bottom *= static_cast<std::size_t>(grid_.cells(a));
        inflow_.assign(bottom, 0.0);
        build_pressure_pattern();
        build_topology();
        for (int a = 0; a < Dim; ++a)
            equations_[a].resize(solved_faces_[a].size());
    }

    const Grid& grid() const { return grid_; }
    const GasProperties& gas() const { return gas_; }

    // Inputs set before each step (cell-centred): voidage at the new time level, drag
    // coefficient beta (kg/m^3/s) and mean particle velocity per cell; the plate's superficial
    // inflow per bottom face (m/s).
    std::vector<double>& voidage() { return voidage_; }
    std::vector<double>& drag_coefficient() { return beta_; }
    std::vector<double>& particle_velocity(int axis) { return particle_velocity_[axis]; }
    std::vector<double>& inflow() { return inflow_; }
    const std::vector<double>& voidage() const { return voidage_; }
    const std::vector<double>& drag_coefficient() const { return beta_; }
    const std::vector<double>& particle_velocity(int axis) const {
        return particle_velocity_[axis];
    }
    const std::vector<double>& inflow() const { return inflow_; }

    // Outputs: interstitial velocity on the faces normal to `axis`, pressure per cell (Pa).
    const std::vector<double>& velocity(int axis) const { return velocity_[axis]; }
    const std::vector<double>& pressure() const { return pressure_; }

    // Start from the current voidage as the old time level (no d(eps)/dt in the first step).
    void reset_time_level() { voidage_old_ = voidage_; }

    // What the next step() starts from: the gas velocity and pressure the last step left, and
    // its voidage as the old time level (the inputs are set anew before every step). A
    // checkpoint with these continues the run bit for bit.
    template <class Archive>
    void save(Archive& a) const {
        const std::uint8_t started = started_;
        a(started, pressure_, voidage_old_);
        for (int axis = 0; axis < Dim; ++axis)
            a(velocity_[axis]);
    }
    // Returns false, with the solver unchanged, if the archive's fields are of another grid.
    template <class Archive>
    bool load(Archive& a) {
        std::uint8_t started = 0;
        std::vector<double> pressure, voidage_old;
        std::array<std::vector<double>, Dim> velocity;
        a(started, pressure, voidage_old);
        bool fits = pressure.size() == pressure_.size() && voidage_old.size() == pressure_.size();
        for (int axis = 0; axis < Dim; ++axis) {
            a(velocity[axis]);
            fits = fits && velocity[axis].size() == velocity_[axis].size();
        }
        if (!fits)
            return false;
        started_ = started != 0;
        pressure_ = std::move(pressure);
        voidage_old_ = std::move(voidage_old);
        velocity_ = std::move(velocity);
        return true;
    }

    // One implicit time step of length dt (s).
    StepReport step(double dt) {
        cohesive::require_positive("gas time step", dt);
        if (!started_) {
            voidage_old_ = voidage_;
            started_ = true;
        }
        for (int a = 0; a < Dim; ++a)
            velocity_old_[a] = velocity_[a];
        apply_inflow();
        update_face_voidage();
        StepReport report;
        for (int it = 1; it <= settings_.max_iterations; ++it) {
            for (int a = 0; a < Dim; ++a) {
                assemble_momentum(a, dt);
                sweep_momentum(a);
            }
            report.iterations = it;
            report.mass_residual = correct_pressure(dt, it == 1);
            if (report.mass_residual < settings_.tolerance) {
                report.converged = true;
                break;
            }
        }
        report.mass_residual = continuity_residual(dt);
        voidage_old_ = voidage_;
        return report;
    }

    // Interstitial gas velocity along `axis` at the centre of cell `c`: the mean of its faces.
    double cell_velocity(int axis, std::size_t c) const {
        const auto& faces = cell_faces_[c][axis];
        return 0.5 * (velocity_[axis][faces[0]] + velocity_[axis][faces[1]]);
    }

    // dp/dx_axis at the centre of cell c (Pa/m): the mean of the gradients across its faces
    // that join it to another cell or to the ghost row on top; one-sided at walls and plate.
    double pressure_gradient(int axis, std::size_t c) const {
        const Index i = grid_.cell_index(c);
        const double h = grid_.spacing(axis);
        double sum = 0.0;
        int n = 0;
        if (i[axis] > 0) {
            Index l = i;
            l[axis] -= 1;
            sum += (pressure_[c] - pressure_[grid_.cell(l)]) / h;
            ++n;
        }
        if (i[axis] + 1 < grid_.cells(axis)) {
            Index u = i;
            u[axis] += 1;
            sum += (pressure_[grid_.cell(u)] - pressure_[c]) / h;
            ++n;
        } else if (axis == vertical) {
            sum += (0.0 - pressure_[c]) / h;
            ++n;
        }
        return n > 0 ? sum / n : 0.0;
    }

    // Bed pressure drop (Pa): the pressure at the plate, extrapolated linearly from the two
    // lowest cell rows and averaged over the plate, less the outlet's p = 0.
    double pressure_drop() const {
        double sum = 0.0;
        for (std::size_t k = 0; k < inflow_.size(); ++k) {
            const std::size_t c0 = k;
            const std::size_t c1 = k + inflow_.size();
            sum += 1.5 * pressure_[c0] - 0.5 * pressure_[c1];
        }
        return sum / static_cast<double>(inflow_.size());
    }

    // Net volume flux out of the top (m^3/s) and into the bottom.
    double outflow() const {
        double q = 0.0;
        const auto& v = velocity_[vertical];
        const std::size_t top0 = v.size() - inflow_.size();
        for (std::size_t k = 0; k < inflow_.size(); ++k)
            q += voidage_[grid_.cell_count() - inflow_.size() + k] * v[top0 + k];
        return q * grid_.face_area(vertical);
    }
    double inflow_rate() const {
        double q = 0.0;
        for (double f : inflow_)
            q += f;
        return q * grid_.face_area(vertical);
    }

private:
    // One solved face's momentum equation, aP u_P = sum a_nb u_nb + b, and its velocity
    // correction coefficient d (Eq. A.15). A neighbour that is no unknown has a_nb = 0 and
    // points at the face itself, so the sweep needs no branch.
    struct MomentumEquation {
        double inverse_ap = 0.0; // 1 / aP
        double b = 0.0;
        double d = 0.0;
        std::array<double, 2 * Dim> a{};
        std::array<std::uint32_t, 2 * Dim> nb{};
    };

    bool solved_face(int axis, const Index& f) const {
        if (axis == vertical)
            return f[axis] >= 1; // bottom prescribed; the top one is an outflow unknown
        return f[axis] >= 1 && f[axis] < grid_.cells(axis); // walls at 0 and n
    }
    void apply_inflow() {
        // Interstitial velocity on the plate's faces from the superficial inflow.
        auto& v = velocity_[vertical];
        for (std::size_t k = 0; k < inflow_.size(); ++k)
            v[k] = inflow_[k] / std::max(voidage_[k], 1e-12);
    }

    static constexpr std::ptrdiff_t known_zero = -1;    // a wall, or gas from the plate
    static constexpr std::ptrdiff_t known_inflow = -3;  // the plate's prescribed velocity
    static constexpr std::ptrdiff_t zero_gradient = -2; // the top: inflow adds nothing
    static constexpr std::size_t none = static_cast<std::size_t>(-1);

    // Where a face sits, computed once: its cells and its momentum control volume's neighbours.
    struct FaceTopology {
        bool solved = false;
        std::size_t lower = none, upper = none;                // cells below / above along the axis
        std::ptrdiff_t below = known_zero, above = known_zero; // faces along the axis
        std::size_t below_id = 0, above_id = 0;
        // Per transverse axis (in order, skipping the face's own) and side: the transverse
        // faces of the lower and upper cells, and the neighbour face along the same axis.
        std::array<std::array<std::size_t, 2>, 2 * (Dim - 1)> transverse{};
        std::array<std::ptrdiff_t, 2 * (Dim - 1)> across{};
    };

    void build_topology() {
        for (int a = 0; a < Dim; ++a) {
            topology_[a].resize(grid_.face_count(a));
            for (std::size_t id = 0; id < topology_[a].size(); ++id) {
                FaceTopology& t = topology_[a][id];
                const Index f = grid_.face_index(a, id);
                Index lower = f;
                lower[a] -= 1;
                if (f[a] > 0)
                    t.lower = grid_.cell(lower);
                if (f[a] < grid_.cells(a))
                    t.upper = grid_.cell(f);
                t.solved = solved_face(a, f);
                if (!t.solved)
                    continue;
                solved_faces_[a].push_back(id);
                Index below = f, above = f;
                below[a] -= 1;
                above[a] += 1;
                t.below_id = grid_.face(a, below);
                t.below = solved_face(a, below) ? static_cast<std::ptrdiff_t>(t.below_id)
                          : (a == vertical && below[a] == 0) ? known_inflow
                                                             : known_zero;
                if (t.upper == none) {
                    t.above = zero_gradient;
                } else {
                    t.above_id = grid_.face(a, above);
                    t.above = solved_face(a, above) ? static_cast<std::ptrdiff_t>(t.above_id)
                                                    : known_zero;
                }
                int slot = 0;
                for (int b = 0; b < Dim; ++b) {
                    if (b == a)
                        continue;
                    for (int side = 0; side < 2; ++side, ++slot) {
                        Index fl = lower, fu = f;
                        fl[b] += side;
                        fu[b] += side;
                        t.transverse[slot][0] = grid_.face(b, fl);
                        t.transverse[slot][1] =
                            t.upper == none ? t.transverse[slot][0] : grid_.face(b, fu);
                        Index nb = f;
                        nb[b] += side == 1 ? 1 : -1;
                        if (nb[b] >= 0 && nb[b] < grid_.cells(b))
                            t.across[slot] = static_cast<std::ptrdiff_t>(grid_.face(a, nb));
                        else if (b == vertical && side == 1)
                            t.across[slot] = zero_gradient;
                        else
                            t.across[slot] = known_zero; // side wall (no flux) or the plate
                    }
                }
            }
        }
    }

    void assemble_momentum(int a, double dt) {
        const double rho = gas_.density;
        const double volume = grid_.cell_volume();
        const double area_a = grid_.face_area(a);
        const double alpha = settings_.velocity_relaxation;
        auto& uf = velocity_[a];
        const auto& solved = solved_faces_[a];
        for (std::size_t k_face = 0; k_face < solved.size(); ++k_face) {
            const std::size_t id = solved[k_face];
            const FaceTopology& t = topology_[a][id];
            MomentumEquation& fc = equations_[a][k_face];
            const bool ghost = t.upper == none;
            const std::size_t cl = t.lower, cu = ghost ? t.lower : t.upper;
            const double eps_l = voidage_[cl], eps_u = voidage_[cu];
            const double eps_f = face_voidage_[a][id];
            double ap = 0.0, b = 0.0;
            int slot = 0;
            // Upwind flux through one face of the control volume: `out` is the mass flux
            // leaving it (kg/s); the neighbour is an unknown face (nb >= 0), a known value, or
            // a zero gradient (inflow adds nothing).
            const auto add_flux = [&](double out, std::ptrdiff_t nb, double known) {
                ap += std::max(out, 0.0);
                const double in = std::max(-out, 0.0);
                fc.a[slot] = nb >= 0 ? in : 0.0;
                fc.nb[slot] =
                    static_cast<std::uint32_t>(nb >= 0 ? static_cast<std::size_t>(nb) : id);
                if (nb == known_inflow || nb == known_zero)
                    b += in * known;
                ++slot;
            };
            // Along a: the control volume's faces are the centres of the lower and upper cells.
            const double u_below = uf[t.below_id];
            add_flux(-rho * eps_l * 0.5 * (u_below + uf[id]) * area_a, t.below,
                     t.below == known_inflow ? u_below : 0.0);
            if (ghost)
                add_flux(rho * eps_l * uf[id] * area_a, zero_gradient, 0.0);
            else
                add_flux(rho * eps_u * 0.5 * (uf[id] + uf[t.above_id]) * area_a, t.above, 0.0);
            // Across b != a: the transverse velocity averaged over the lower and upper cells.
            int k = 0;
            for (int bx = 0; bx < Dim; ++bx) {
                if (bx == a)
                    continue;
                const double area_b = grid_.face_area(bx);
                const auto& vb = velocity_[bx];
                for (int side = 0; side < 2; ++side, ++k) {
                    const auto& tf = t.transverse[k];
                    const double mass = rho * eps_f * 0.5 * (vb[tf[0]] + vb[tf[1]]) * area_b;
                    const std::ptrdiff_t nb = t.across[k];
                    // A side wall has no flux; gas from the plate carries no sideways motion.
                    const bool wall = nb == known_zero && !(bx == vertical && side == 0);
                    add_flux(wall ? 0.0 : (side == 1 ? mass : -mass), nb, 0.0);
                }
            }
            // Transient (Eq. A.7), drag (Eq. A.6, implicit in u), pressure (Eq. A.9).
            const double eps_old_f = 0.5 * (voidage_old_[cl] + voidage_old_[cu]);
            ap += rho * eps_f * volume / dt;
            b += rho * eps_old_f * velocity_old_[a][id] * volume / dt;
            const double beta_l = beta_[cl];
            const double beta_u = ghost ? 0.0 : beta_[cu];
            ap += 0.5 * (beta_l + beta_u) * volume;
            b += 0.5 * volume *
                 (beta_l * particle_velocity_[a][cl] + beta_u * particle_velocity_[a][cu]);
            const double p_u = ghost ? 0.0 : pressure_[cu];
            b += eps_f * area_a * (pressure_[cl] - p_u);
            // Under-relaxation (Patankar 1980, Eq. 6.36).
            const double ap_relaxed = ap / alpha;
            fc.b = b + (1.0 - alpha) * ap_relaxed * uf[id];
            fc.inverse_ap = 1.0 / ap_relaxed;
            fc.d = eps_f * area_a / ap_relaxed;
            pressure_coefficient_[a][id] = eps_f * fc.d * area_a;
            // The face just before this one in memory was updated last: its term goes last,
            // so that the sweep's chain of dependent updates is as short as it can be.
            for (int j = 0; j + 1 < 2 * Dim; ++j)
                if (fc.nb[j] + 1 == id) {
                    std::swap(fc.a[j], fc.a[2 * Dim - 1]);
                    std::swap(fc.nb[j], fc.nb[2 * Dim - 1]);
                }
        }
    }

    // Gauss-Seidel in face order.
    void sweep_momentum(int a) {
        auto& uf = velocity_[a];
        const auto& solved = solved_faces_[a];
        const auto& equations = equations_[a];
        for (int s = 0; s < settings_.momentum_sweeps; ++s)
            for (std::size_t k_face = 0; k_face < solved.size(); ++k_face) {
                const MomentumEquation& fc = equations[k_face];
                double rhs = fc.b;
                for (int k = 0; k < 2 * Dim; ++k)
                    rhs += fc.a[k] * uf[fc.nb[k]];
                uf[solved[k_face]] = rhs * fc.inverse_ap;
            }
    }

    // Volume imbalance of cell c (m^3/s): old minus new voidage over dt, plus inflow minus
    // outflow through its faces (the source b of Eq. A.16).
    double imbalance(std::size_t c, double dt) const {
        double b = (voidage_old_[c] - voidage_[c]) * grid_.cell_volume() / dt;
        for (int a = 0; a < Dim; ++a) {
            const auto& faces = cell_faces_[c][a];
            const auto& eps = face_voidage_[a];
            b += (eps[faces[0]] * velocity_[a][faces[0]] - eps[faces[1]] * velocity_[a][faces[1]]) *
                 grid_.face_area(a);
        }
        return b;
    }
    // Voidage on every face, fixed within a step: the mean of the cells either side (a wall or
    // the plate takes the inner cell's, the top ghost repeats the top cell).
    void update_face_voidage() {
        for (int a = 0; a < Dim; ++a)
            for (std::size_t face = 0; face < topology_[a].size(); ++face) {
                const FaceTopology& t = topology_[a][face];
                face_voidage_[a][face] = t.lower == none ? voidage_[t.upper]
                                         : t.upper == none
                                             ? voidage_[t.lower]
                                             : 0.5 * (voidage_[t.lower] + voidage_[t.upper]);
            }
    }

    double reference_flow(double dt) const {
        const double q_in = inflow_rate();
        const double floor = 1e-3 * grid_.cross_section(); // 1 mm/s
        (void)dt;
        return std::max(q_in, floor);
    }

    double continuity_residual(double dt) const {
        double sum = 0.0;
        for (std::size_t c = 0; c < grid_.cell_count(); ++c)
            sum += std::abs(imbalance(c, dt));
        return sum / reference_flow(dt);
    }

    // Pressure-correction equation (Eq. A.16) and the velocity correction (Eq. A.15).
    // Returns the mass residual before the correction.
    double correct_pressure(double dt, bool first_iteration) {
        const std::size_t n = grid_.cell_count();
        double residual = 0.0;
        for (std::size_t c = 0; c < n; ++c) {
            double ap = 0.0;
            const double bc = imbalance(c, dt);
            residual += std::abs(bc);
            rhs_[static_cast<Eigen::Index>(c)] = bc;
            for (int a = 0; a < Dim; ++a) {
                for (int side = 0; side < 2; ++side) {
                    // Zero on a face with a prescribed velocity.
                    const double coef = pressure_coefficient_[a][cell_faces_[c][a][side]];
                    ap += coef;
                    const std::ptrdiff_t slot = neighbor_slot_[c][2 * a + side];
                    if (slot >= 0)
                        matrix_.valuePtr()[slot] = -coef;
                }
            }
            matrix_.valuePtr()[diagonal_slot_[c]] = ap;
        }
        solve_pressure_correction(first_iteration);
        for (std::size_t c = 0; c < n; ++c)
            pressure_[c] +=
                settings_.pressure_relaxation * correction_[static_cast<Eigen::Index>(c)];
        for (int a = 0; a < Dim; ++a) {
            auto& uf = velocity_[a];
            const auto& solved = solved_faces_[a];
            for (std::size_t k_face = 0; k_face < solved.size(); ++k_face) {
                const std::size_t id = solved[k_face];
                const FaceTopology& t = topology_[a][id];
                const double p_l = correction_[static_cast<Eigen::Index>(t.lower)];
                const double p_u =
                    t.upper == none ? 0.0 : correction_[static_cast<Eigen::Index>(t.upper)];
                uf[id] += equations_[a][k_face].d * (p_l - p_u);
            }
        }
        return residual / reference_flow(dt);
    }

    // The Cholesky factor is computed at a step's first iteration and reused by the others:
    // SIMPLE's correction is approximate anyway (Eq. A.14 drops sum a_nb u'_nb), and the
    // coefficients change little within a step; the mass residual still has to converge.
    void solve_pressure_correction(bool first_iteration) {
        switch (settings_.pressure_solver) {
        case PressureSolverKind::automatic: // resolved in the constructor
        case PressureSolverKind::cholesky:
            if (!analyzed_) {
                solvers_->cholesky.analyzePattern(matrix_);
                analyzed_ = true;
            }
            if (first_iteration)
                solvers_->cholesky.factorize(matrix_);
            correction_ = solvers_->cholesky.solve(rhs_);
            break;
        case PressureSolverKind::cg_jacobi:
            solvers_->jacobi.setTolerance(settings_.linear_tolerance);
            solvers_->jacobi.compute(matrix_);
            correction_ = solvers_->jacobi.solveWithGuess(rhs_, Eigen::VectorXd::Zero(rhs_.size()));
            break;
        case PressureSolverKind::cg_incomplete_cholesky:
            solvers_->ic.setTolerance(settings_.linear_tolerance);
            solvers_->ic.compute(matrix_);
            correction_ = solvers_->ic.solve(rhs_);
            break;
        }
    }

    void build_pressure_pattern() {
        const std::size_t n = grid_.cell_count();
        std::vector<Eigen::Triplet<double>> t;
        for (std::size_t c = 0; c < n; ++c) {
            const Index i = grid_.cell_index(c);
            t.emplace_back(c, c, 1.0);
            for (int a = 0; a < Dim; ++a)
                for (int side = 0; side < 2; ++side) {
                    Index j = i;
                    j[a] += side == 1 ? 1 : -1;
                    if (j[a] >= 0 && j[a] < grid_.cells(a))
                        t.emplace_back(c, grid_.cell(j), 0.0);
                }
        }
        const auto ne = static_cast<Eigen::Index>(n);
        matrix_.resize(ne, ne);
        matrix_.setFromTriplets(t.begin(), t.end());
        matrix_.makeCompressed();
        diagonal_slot_.assign(n, 0);
        neighbor_slot_.assign(n, {});
        const auto slot_of = [&](std::size_t row, std::size_t col) {
            return static_cast<std::ptrdiff_t>(
                &matrix_.coeffRef(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(col)) -
                matrix_.valuePtr());
        };
        for (std::size_t c = 0; c < n; ++c) {
            const Index i = grid_.cell_index(c);
            diagonal_slot_[c] = slot_of(c, c);
            neighbor_slot_[c].fill(-1);
            for (int a = 0; a < Dim; ++a)
                for (int side = 0; side < 2; ++side) {
                    Index j = i;
                    j[a] += side == 1 ? 1 : -1;
                    if (j[a] >= 0 && j[a] < grid_.cells(a))
                        neighbor_slot_[c][2 * a + side] = slot_of(c, grid_.cell(j));
                }
        }
        rhs_.setZero(ne);
        correction_.setZero(ne);
        cell_faces_.resize(n);
        for (std::size_t c = 0; c < n; ++c)
            for (int a = 0; a < Dim; ++a) {
                Index f = grid_.cell_index(c);
                cell_faces_[c][a][0] = grid_.face(a, f);
                f[a] += 1;
                cell_faces_[c][a][1] = grid_.face(a, f);
            }
    }

    Grid grid_;
    GasProperties gas_;
    SimpleSettings settings_;
    bool started_ = false;
    bool analyzed_ = false;
    std::array<std::vector<double>, Dim> velocity_;
    std::array<std::vector<double>, Dim> velocity_old_;
    std::array<std::vector<double>, Dim> particle_velocity_;
    std::vector<double> pressure_, voidage_, voidage_old_, beta_, inflow_;
    std::array<std::vector<FaceTopology>, Dim> topology_;
    std::array<std::vector<std::size_t>, Dim> solved_faces_;   // ids, ascending
    std::array<std::vector<MomentumEquation>, Dim> equations_; // one per solved face
    std::array<std::vector<double>, Dim> face_voidage_;
    // Per face: the pressure-correction coupling eps_f d A (Eq. A.16), 0 where prescribed.
    std::array<std::vector<double>, Dim> pressure_coefficient_;
    std::vector<std::array<std::array<std::size_t, 2>, Dim>> cell_faces_;
    Eigen::SparseMatrix<double> matrix_;
    std::vector<std::ptrdiff_t> diagonal_slot_;
    std::vector<std::array<std::ptrdiff_t, 2 * Dim>> neighbor_slot_;
    Eigen::VectorXd rhs_, correction_;
    using Matrix = Eigen::SparseMatrix<double>;
    struct PressureSolvers {
        Eigen::SimplicialLDLT<Matrix> cholesky;
        Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper,
                                 Eigen::DiagonalPreconditioner<double>>
            jacobi;
        Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper,
                                 Eigen::IncompleteCholesky<double>>
            ic;
    };
    std::unique_ptr<PressureSolvers> solvers_ = std::make_unique<PressureSolvers>(); // movable
};

} // namespace safire::gas
