#pragma once
// The exact Laplace-Young bridge (laplace_young.hpp) tabulated ahead of time and interpolated:
// h_c^ on a (ln V^, theta) grid, and F^ on a (ln V^, theta, q) grid with
// h^ / h_c^ = 1 - (1 - q^2)^2. In q the force is smooth up to the fold (in h^ it has a
// square-root singularity there), the nodes crowd near contact, where the force falls fastest,
// and q = sqrt(u / (1 + sqrt(1 - u))) costs two square roots. Interpolation: of h_c^, 4-point
// Lagrange (cubic) in ln V^ and theta (the force near the fold is sensitive to h_c^); of F^,
// linear in ln V^ and theta and cubic in q: 16 + 16 table values per force. The
// data header detail/tabulated_exact_data.hpp is written by
// detail/tabulated_exact_generate.cpp (bench_tabulated_exact_generate > the header). Domain (inside
// the exact solver's): sphere-sphere V^ in [1e-5, 0.1], theta in [0, 60 deg]; sphere-wall V^ in
// [1e-5, 0.1], theta in [0, 60 deg]. With Extrapolation::allow, (V^, theta) outside is clamped to
// the box. Accuracy and cost against the solver and the regressions: docs/bridge-models.md.

#include <cohesive/bridge/liquid/detail/tabulated_exact_data.hpp>
#include <cohesive/bridge/liquid/force_model.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace cohesive {

namespace bridge_table {

// A uniform axis: node i at start + i * step, i in [0, count). A lookup multiplies by
// per_step = 1 / step instead of dividing by step: a bridge force in a bed looks up its gap
// every step, and a division there costs several multiplications' time.
struct Axis {
    constexpr Axis(double start_, double step_, int count_)
        : start(start_), step(step_), per_step(1.0 / step_), count(count_) {}
    double start, step, per_step;
    int count;
};

// The node below x (clamped to the axis) and the fraction of a step above it.
struct Linear {
    int first;
    double t;
};

inline Linear linear(const Axis& a, double x) {
    const double s = (x - a.start) * a.per_step;
    const int first = std::clamp(static_cast<int>(s), 0, a.count - 2);
    return {first, s - first};
}

// The first of the 4 nodes around x (clamped to the axis) and their Lagrange weights.
struct Cubic {
    int first;
    std::array<double, 4> weight;
};

inline Cubic cubic(const Axis& a, double x) {
    const double s = (x - a.start) * a.per_step;
    const int first = std::clamp(static_cast<int>(s) - 1, 0, a.count - 4);
    const double t0 = s - first, t1 = t0 - 1.0, t2 = t0 - 2.0, t3 = t0 - 3.0;
    constexpr double sixth = 1.0 / 6.0; // a multiplication: x / 6 would stay a division
    return {first,
            {-t1 * t2 * t3 * sixth, t0 * t2 * t3 * 0.5, -t0 * t1 * t3 * 0.5, t0 * t1 * t2 * sixth}};
}

// One geometry's table: rupture[iv][it], force[iv][it][iq] and filling[iv][it][iq] (the
// filling angle on the sphere, rad), row-major.
struct Table {
    Axis ln_volume, angle, gap; // gap: q, with h / h_c = 1 - (1 - q^2)^2
    const double* rupture;
    const double* force;
    const double* filling;
};

inline constexpr Table sphere_table{
    {bridge_table_data::ln_volume_start, bridge_table_data::ln_volume_step,
     bridge_table_data::volume_count},
    {0.0, bridge_table_data::angle_step, bridge_table_data::sphere_angle_count},
    {0.0, 1.0 / (bridge_table_data::gap_count - 1), bridge_table_data::gap_count},
    bridge_table_data::sphere_rupture,
    bridge_table_data::sphere_force,
    bridge_table_data::sphere_filling_angle};

inline constexpr Table wall_table{
    {bridge_table_data::ln_volume_start, bridge_table_data::ln_volume_step,
     bridge_table_data::volume_count},
    {0.0, bridge_table_data::angle_step, bridge_table_data::wall_angle_count},
    {0.0, 1.0 / (bridge_table_data::gap_count - 1), bridge_table_data::gap_count},
    bridge_table_data::wall_rupture,
    bridge_table_data::wall_force,
    bridge_table_data::wall_filling_angle};

} // namespace bridge_table

class TabulatedExact {
public:
    explicit TabulatedExact(Extrapolation extrapolation = Extrapolation::forbid)
        : extrapolation_(extrapolation) {}
    TabulatedExact(BridgeGeometry g, double volume_hat, double contact_angle,
                   Extrapolation extrapolation = Extrapolation::forbid)
        : extrapolation_(extrapolation) {
        check_in_range(validity(g), volume_hat, contact_angle, extrapolation, name());
    }

    static constexpr const char* name() { return "table"; }
    // The sphere-sphere box (the larger); validity(g) gives each geometry's.
    static ValidityRange validity() { return validity(BridgeGeometry::sphere_sphere); }
    static ValidityRange validity(BridgeGeometry g) {
        const bridge_table::Table& t = table(g);
        return {std::exp(t.ln_volume.start),
                std::exp(t.ln_volume.start + (t.ln_volume.count - 1) * t.ln_volume.step),
                t.angle.start, t.angle.start + (t.angle.count - 1) * t.angle.step};
    }
    Extrapolation extrapolation() const { return extrapolation_; }

    // A bridge's (V^, theta) looked up once (LiquidBridge does it when the bridge forms): its
    // h_c^ and the nodes and weights of the (ln V^, theta) cell it lies in, so that a force
    // evaluation interpolates along the gap only (force_model.hpp, PreparedForceModel).
    struct Prepared {
        double rupture_gap_hat = 0.0;                   // h_c^
        double volume_weight = 0.0, angle_weight = 0.0; // fractions of a step above the nodes
        int first = 0;                                  // offset of the low corner's q row
    };

    static Prepared prepare(BridgeGeometry g, double volume_hat, double contact_angle) {
        const bridge_table::Table& t = table(g);
        const double x = clamp(t.ln_volume, std::log(volume_hat));
        const double a = clamp(t.angle, contact_angle);
        const auto sv = bridge_table::linear(t.ln_volume, x);
        const auto sa = bridge_table::linear(t.angle, a);
        return {rupture_gap(t, x, a), sv.t, sa.t,
                (sv.first * t.angle.count + sa.first) * t.gap.count};
    }

    double force_hat(BridgeGeometry g, double volume_hat, double contact_angle,
                     double gap_hat) const {
        return force_hat(g, prepare(g, volume_hat, contact_angle), gap_hat);
    }
    // p must come from prepare() with the same geometry g.
    double force_hat(BridgeGeometry g, const Prepared& p, double gap_hat) const {
        const bridge_table::Table& t = table(g);
        return interpolate(t, t.force, p, gap_hat);
    }

    // The filling angle on the sphere (rad), interpolated like the force; 0 when ruptured.
    double filling_angle(BridgeGeometry g, double volume_hat, double contact_angle,
                         double gap_hat) const {
        const bridge_table::Table& t = table(g);
        return interpolate(t, t.filling, prepare(g, volume_hat, contact_angle), gap_hat);
    }

    double rupture_gap_hat(BridgeGeometry g, double volume_hat, double contact_angle) const {
        const bridge_table::Table& t = table(g);
        return rupture_gap(t, clamp(t.ln_volume, std::log(volume_hat)),
                           clamp(t.angle, contact_angle));
    }

private:
    static const bridge_table::Table& table(BridgeGeometry g) {
        return g == BridgeGeometry::sphere_sphere ? bridge_table::sphere_table
                                                  : bridge_table::wall_table;
    }

    static double clamp(const bridge_table::Axis& a, double x) {
        return std::clamp(x, a.start, a.start + (a.count - 1) * a.step);
    }

    // values[iv][it][iq] at the prepared (V^, theta) and h^: linear in ln V^ and theta, cubic in
    // q; 0 at and beyond the rupture gap.
    static double interpolate(const bridge_table::Table& t, const double* values, const Prepared& p,
                              double gap_hat) {
        const double hc = p.rupture_gap_hat;
        if (gap_hat >= hc)
            return 0.0;
        const int nq = t.gap.count, next_angle = nq, next_volume = t.angle.count * nq;
        const auto across_cell = [&](const auto& along_gap) {
            const double low =
                along_gap(0) + p.angle_weight * (along_gap(next_angle) - along_gap(0));
            const double high =
                along_gap(next_volume) +
                p.angle_weight * (along_gap(next_volume + next_angle) - along_gap(next_volume));
            return low + p.volume_weight * (high - low);
        };
        // In contact (h^ <= 0, most of a packed wet bed's bridges) q = 0 is the rows' first
        // node, where the cubic's weights are exactly 1, 0, 0, 0: the same value without the
        // division, the two square roots and 12 of the 16 reads.
        if (!(gap_hat > 0.0))
            return across_cell([&](int offset) { return values[p.first + offset]; });
        // A division, not a prepared reciprocal: 1 / h_c^ in Prepared would bring padding into
        // the wet contact history (after Prepared's int, before the 16-byte aligned spring),
        // and padding carries stray bytes into a state file, different from run to run (the
        // restart test compares files).
        const double u = gap_hat / hc;
        const auto sq = bridge_table::cubic(t.gap, std::sqrt(u / (1.0 + std::sqrt(1.0 - u))));
        return across_cell([&](int offset) {
            const double* r = values + p.first + offset + sq.first;
            return sq.weight[0] * r[0] + sq.weight[1] * r[1] + sq.weight[2] * r[2] +
                   sq.weight[3] * r[3];
        });
    }

    // h_c^ at (ln V^, theta), bicubic.
    static double rupture_gap(const bridge_table::Table& t, double ln_volume, double angle) {
        const auto sv = bridge_table::cubic(t.ln_volume, ln_volume);
        const auto sa = bridge_table::cubic(t.angle, angle);
        double hc = 0.0;
        for (int i = 0; i < 4; ++i) {
            const double* r = t.rupture + (sv.first + i) * t.angle.count + sa.first;
            hc += sv.weight[i] * (sa.weight[0] * r[0] + sa.weight[1] * r[1] + sa.weight[2] * r[2] +
                                  sa.weight[3] * r[3]);
        }
        return hc;
    }

    Extrapolation extrapolation_;
};

} // namespace cohesive
