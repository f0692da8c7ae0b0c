#pragma once
// Coulomb slider on a tangential spring-dashpot (Cundall & Strack 1979; Mikami 1998,
// Eqs. 3.16-3.17). The history is the spring's force on i. Every step it is
//  1. scaled by the normal law's unloading factor (Mindlin springs soften as the overlap falls),
//  2. rotated into the current tangent plane, keeping its length, and in 3D turned about the
//     normal with the contact frame's spin (Contact::twist_rate): the contact frame turns with
//     the pair, so a rigid rotation of the pair turns the spring with it, its length unchanged,
//  3. incremented by -k_t v_t dt, and
//  4. with the dashpot -eta_t v_t, limited to mu F_ref: when the trial force exceeds it, the
//     contact slides, the force is mu F_ref along the trial force and the spring is truncated to
//     that force (the dashpot is idle while sliding).
// F_ref is the normal part's force (elastic + dashpot) plus any static bridge pull (given by
// ContactLaw). A bonded contact (a solid bridge) does not slide.

#include <cohesive/core/concepts.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/inline.hpp>

#include <cmath>
#include <limits>
#include <utility>

namespace cohesive {

namespace detail {
// sin and cos of the small angle a contact turns through in one step. Below |x| = 1e-2 the
// Taylor series to x^7 / x^8 is exact in double precision (next terms < 1e-18 relative), and
// costs a few multiplications instead of a libm sincos call (13 % of a bed's run time).
inline std::pair<double, double> sin_cos(double x) {
    if (std::abs(x) < 1e-2) {
        const double x2 = x * x;
        const double s = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040))));
        const double c =
            1.0 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320))));
        return {s, c};
    }
    return {std::sin(x), std::cos(x)};
}
} // namespace detail

class Coulomb {
public:
    using part_kind = tangential_part_tag;
    template <int Dim>
    struct History {
        Vec<Dim> spring = Vec<Dim>::Zero(); // tangential spring force on i (N)
        History mirrored() const { return History{-spring}; }
    };

    explicit Coulomb(double friction) : mu_(require_non_negative("friction", friction)) {}

    double friction() const { return mu_; }

    template <int Dim>
    COHESIVE_HOT_INLINE TangentialResponse<Dim>
    respond(const Contact<Dim>& c, History<Dim>& h, const NormalResponse& n,
            double reference_normal_force, bool bonded, double dt) const {
        const Vec<Dim>& normal = c.normal;
        const Vec<Dim> vt = c.tangential_velocity();
        const double k = n.tangential_stiffness;
        TangentialResponse<Dim> r;

        // 1. unloading scales the spring force down. A spring whose stiffness changes with the
        //    overlap (Mindlin) is not hyperelastic: the energy F^2 / (2 k_t) no longer holds
        //    after the change (unloading, or stiffening at a held force) counts as dissipated,
        //    so the contact's energy balance closes.
        Vec<Dim> spring = h.spring * n.tangential_history_scale;
        const double k_before =
            n.previous_tangential_stiffness > 0.0 ? n.previous_tangential_stiffness : k;
        if (k_before != k && k > 0.0)
            r.dissipated_energy +=
                h.spring.squaredNorm() / (2.0 * k_before) - spring.squaredNorm() / (2.0 * k);
        // 2. rotate into the tangent plane, keeping the length. Here and in 4. the scale is
        //    clamped, not branched to: in a bed whether a contact is new or slides is a coin
        //    toss per contact, and a mispredicted branch costs more than the square root and
        //    division it would skip (docs/performance.md, safire-gas, "Day 9"). A spring with
        //    nothing left in the plane is zero, and the clamp keeps its scale finite (for 0/0
        //    and x/0 it gives largest_scale), so it stays zero, as without the scale.
        const double length2 = spring.squaredNorm();
        spring -= spring.dot(normal) * normal;
        const double projected2 = spring.squaredNorm();
        spring *= std::min(largest_scale, std::sqrt(length2 / projected2));
        if constexpr (Dim == 3) {
            // Twist about the normal with the contact frame (Rodrigues; the spring is normal
            // to n).
            const double twist = c.twist_rate * dt;
            if (twist != 0.0) {
                const auto [s, co] = detail::sin_cos(twist);
                spring = co * spring + s * normal.cross(spring);
            }
        }
        const double stored_before = k > 0.0 ? spring.squaredNorm() / (2.0 * k) : 0.0;
        // 3. increment.
        spring -= k * dt * vt;
        // 4. dashpot and the Coulomb limit.
        const Vec<Dim> dashpot = -n.tangential_damping * vt;
        const double limit = bonded ? std::numeric_limits<double>::infinity()
                                    : mu_ * std::max(0.0, reference_normal_force);
        r.force = spring + dashpot;
        const double trial2 = r.force.squaredNorm();
        // Sliding, the scale is limit / |trial| <= 1; not sliding, it is >= 1, as
        // sqrt(fl(x^2)) = x, or NaN (0/0, no force and no limit): the minimum is then 1, the
        // force unchanged.
        r.sliding = trial2 > limit * limit;
        r.force *= std::min(1.0, limit / std::sqrt(trial2));
        // The spring truncated to the force while sliding: a blend by 1 and 0, exact.
        const double slide = r.sliding ? 1.0 : 0.0;
        spring = slide * r.force + (1.0 - slide) * spring;
        h.spring = spring;
        r.elastic = spring;
        r.stored_energy = k > 0.0 ? spring.squaredNorm() / (2.0 * k) : 0.0;
        // Work done on the contact by the particles this step, less what it now stores.
        r.dissipated_energy += -r.force.dot(vt) * dt - (r.stored_energy - stored_before);
        return r;
    }

private:
    static constexpr double largest_scale = 0x1p512; // above the root of the largest double
    double mu_;
};

static_assert(Tangential<Coulomb>);

} // namespace cohesive
