#pragma once
// Coulomb slider on a tangential spring-dashpot (Cundall & Strack 1979; Mikami 1998,
// Eqs. 3.16-3.17). The history is the spring's force on i. Every step it is
//  1. scaled by the normal law's unloading factor (Mindlin springs soften as the overlap falls),
//  2. in 3D rotated into the current tangent plane, keeping its length, and turned about the
//     normal with the contact frame's spin (Contact::twist_rate): the contact frame turns with
//     the pair, so a rigid rotation of the pair turns the spring with it, its length unchanged,
//  3. incremented by -k_t v_t dt, and
//  4. with the dashpot -eta_t v_t, limited to mu F_ref: when the trial force exceeds it, the
//     contact slides, the force is mu F_ref along the trial force and the spring is truncated to
//     that force (the dashpot is idle while sliding).
// F_ref is the normal part's force (elastic + dashpot) plus any static bridge pull (given by
// ContactLaw). A bonded contact (a solid bridge) does not slide.
//
// In 2D the tangent plane is a line, and the spring is a number: its force along the contact's
// tangent t = n turned a quarter turn (in_plane_tangent). t turns with n, so step 2 is exact
// with nothing to compute, and step 4's limit is a clamp. A vector spring would need a square
// root and a division for each (the rescaled projection and |F|), on the force loop's critical
// path (the 2D law runs at 0.76-0.78 of a hand-written vector-spring kernel's time:
// docs/performance.md, "Dry contact laws").

#include <cohesive/core/concepts.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/inline.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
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

// The tangential spring's algebra, the same for a number (2D) and a vector (3D).
template <int Dim>
auto zero_spring() {
    if constexpr (Dim == 2)
        return 0.0;
    else
        return Vec<Dim>::Zero().eval();
}
inline double squared_norm(double x) {
    return x * x;
}
inline double squared_norm(const Vec<3>& x) {
    return x.squaredNorm();
}
inline double inner(double a, double b) {
    return a * b;
}
inline double inner(const Vec<3>& a, const Vec<3>& b) {
    return a.dot(b);
}
template <int Dim, class S>
Vec<Dim> spring_vector(const S& s, const Vec<Dim>& normal) {
    if constexpr (Dim == 2)
        return s * in_plane_tangent(normal);
    else
        return s;
}
// The trial force f limited to |f| <= limit, along f. Clamped, not branched to (see respond());
// a NaN trial stays NaN. On the 2D line that is a clamp. In 3D the scale limit / |f| is >= 1
// when not sliding (sqrt(fl(x^2)) = x) or NaN (0/0: no force and no limit), and the minimum
// with 1 then leaves f unchanged.
inline double limited(double f, double limit) {
    return std::min(std::max(f, -limit), limit);
}
inline Vec<3> limited(const Vec<3>& f, double limit) {
    return f * std::min(1.0, limit / std::sqrt(f.squaredNorm()));
}
} // namespace detail

class Coulomb {
public:
    using part_kind = tangential_part_tag;
    // The spring's force on i: a vector in the tangent plane in 3D, its component along
    // in_plane_tangent(n) in 2D (N).
    template <int Dim>
    using Spring = std::conditional_t<Dim == 2, double, Vec<Dim>>;

    template <int Dim>
    struct History {
        Spring<Dim> spring = detail::zero_spring<Dim>();

        // The spring's force on i as a vector, for a contact of normal n.
        Vec<Dim> force(const Vec<Dim>& normal) const {
            return detail::spring_vector<Dim>(spring, normal);
        }
        // The history whose spring exerts force f (in the tangent plane) at normal n.
        static History with_force(const Vec<Dim>& f, const Vec<Dim>& normal) {
            if constexpr (Dim == 2)
                return History{f.dot(in_plane_tangent(normal))};
            else
                return History{f};
        }
        // j's view: the force on j is -f, and in 2D j's tangent is -t too.
        History mirrored() const {
            if constexpr (Dim == 2)
                return *this;
            else
                return History{-spring};
        }

        static constexpr HistoryFormat format{"coulomb", 1};
        static constexpr auto fields() { return std::tuple{field("spring", &History::spring)}; }
    };

    explicit Coulomb(double friction) : mu_(require_non_negative("friction", friction)) {}

    double friction() const { return mu_; }

    template <int Dim>
    COHESIVE_HOT_INLINE TangentialResponse<Dim>
    respond(const Contact<Dim>& c, History<Dim>& h, const NormalResponse& n,
            double reference_normal_force, bool bonded, double dt) const {
        const Vec<Dim>& normal = c.normal;
        const Spring<Dim> vt = tangential_velocity(c);
        const double k = n.tangential_stiffness;
        TangentialResponse<Dim> r;

        // 1. unloading scales the spring force down. A spring whose stiffness changes with the
        //    overlap (Mindlin) is not hyperelastic: the energy F^2 / (2 k_t) no longer holds
        //    after the change (unloading, or stiffening at a held force) counts as dissipated,
        //    so the contact's energy balance closes.
        Spring<Dim> spring = h.spring * n.tangential_history_scale;
        const double k_before =
            n.previous_tangential_stiffness > 0.0 ? n.previous_tangential_stiffness : k;
        if (k_before != k && k > 0.0)
            r.dissipated_energy += detail::squared_norm(h.spring) / (2.0 * k_before) -
                                   detail::squared_norm(spring) / (2.0 * k);
        if constexpr (Dim == 3) {
            // 2. rotate into the tangent plane, keeping the length. Here and in 4. the scale
            //    is clamped, not branched to: in a bed whether a contact is new or slides is a
            //    coin toss per contact, and a mispredicted branch costs more than the square
            //    root and division it would skip (docs/performance.md, "Engine design choices,
            //    measured"). A spring with nothing left in the plane is zero, and the clamp keeps
            //    its scale finite (for 0/0 and x/0 it gives largest_scale), so it stays zero, as
            //    without the scale.
            const double length2 = spring.squaredNorm();
            spring -= spring.dot(normal) * normal;
            const double projected2 = spring.squaredNorm();
            spring *= std::min(largest_scale, std::sqrt(length2 / projected2));
            // Twist about the normal with the contact frame (Rodrigues; the spring is normal
            // to n).
            const double twist = c.twist_rate * dt;
            if (twist != 0.0) {
                const auto [s, co] = detail::sin_cos(twist);
                spring = co * spring + s * normal.cross(spring);
            }
        }
        const double stored_before = k > 0.0 ? detail::squared_norm(spring) / (2.0 * k) : 0.0;
        const Spring<Dim> spring_before = spring;
        // 3. increment.
        spring -= k * dt * vt;
        // 4. dashpot and the Coulomb limit.
        const double limit = bonded ? std::numeric_limits<double>::infinity()
                                    : mu_ * std::max(0.0, reference_normal_force);
        const Spring<Dim> dashpot = -n.tangential_damping * vt;
        const Spring<Dim> trial = spring + dashpot;
        r.sliding = detail::squared_norm(trial) > limit * limit;
        const Spring<Dim> force = detail::limited(trial, limit);
        // The spring truncated to the force while sliding: a select, or in 3D a blend by 1
        // and 0 (exact), so that no branch depends on whether the contact slides.
        if constexpr (Dim == 2) {
            spring = r.sliding ? force : spring;
        } else {
            const double slide = r.sliding ? 1.0 : 0.0;
            spring = slide * force + (1.0 - slide) * spring;
        }
        h.spring = spring;
        r.force = detail::spring_vector<Dim>(force, normal);
        r.elastic = detail::spring_vector<Dim>(spring, normal);
        r.stored_energy = k > 0.0 ? detail::squared_norm(spring) / (2.0 * k) : 0.0;
        // Work done on the contact by the particles this step, less what it now stores. The
        // spring's force counts at its mean over the step (the trapezoidal rule: exact for a
        // spring that sticks, and the mean of the step's two forces that velocity Verlet
        // applies); the dashpot's at the step's end. With the end force alone, a sticking
        // spring would book k dt^2 |v_t|^2 / 2 a step as dissipated: pi^2 / N of the energy of
        // a contact lasting N steps.
        const Spring<Dim> mean_force = 0.5 * (spring_before + spring) + (force - spring);
        r.dissipated_energy +=
            -detail::inner(mean_force, vt) * dt - (r.stored_energy - stored_before);
        return r;
    }

private:
    // The relative velocity of the contact point in the tangent plane (along t in 2D).
    template <int Dim>
    static Spring<Dim> tangential_velocity(const Contact<Dim>& c) {
        if constexpr (Dim == 2)
            return c.relative_velocity.dot(in_plane_tangent(c.normal));
        else
            return c.tangential_velocity();
    }

    static constexpr double largest_scale = 0x1p512; // above the root of the largest double
    double mu_;
};

static_assert(Tangential<Coulomb>);

} // namespace cohesive
