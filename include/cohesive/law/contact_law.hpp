#pragma once
// ContactLaw<Parts...>: a contact law composed at compile time from one normal elastic part,
// at most one tangential part and any number of cohesion (bridge) parts. It adds the parts'
// forces in a fixed order, holds their histories side by side (empty ones take no bytes) and
// makes no virtual calls: a dry law compiles to the same code as a hand-written kernel.
//
// Order inside interact():
//   1. cohesion parts: their pulls (a bridge acts in contact and beyond);
//   2. normal part: elastic repulsion and damping (only while the surfaces overlap);
//   3. tangential part: spring, dashpot and slider, limited by mu F_ref with
//      F_ref = the normal part's total force (elastic + dashpot, as Mikami 1998, Eq. 3.17 takes
//      |F_n| of Eq. 3.15, and LAMMPS's granular styles do; so a sliding impact's tangential
//      impulse is mu times its normal impulse) + the static bridge pull (the pull presses the
//      surfaces together, as LAMMPS does for JKR with |F_n + 2 F_pulloff|); engaged while the
//      surfaces overlap or a bond holds;
//   4. the sum, the torques and the energy bookkeeping.
// Forming, rupturing and growing bridges happen in update(), a step of its own.

#include <cohesive/core/concepts.hpp>
#include <cohesive/core/contact.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/inline.hpp>
#include <cohesive/core/interaction.hpp>

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace cohesive {

namespace detail {
template <class P>
constexpr bool is_normal = NormalElastic<P>;
template <class P>
constexpr bool is_tangential = Tangential<P>;
template <class P>
constexpr bool is_cohesion = Cohesion<P>;

template <template <class> class Pred, class... Ps>
constexpr std::size_t count_parts() {
    return (std::size_t{0} + ... + (Pred<Ps>::value ? 1 : 0));
}
template <class P>
struct normal_pred : std::bool_constant<NormalElastic<P>> {};
template <class P>
struct tangential_pred : std::bool_constant<Tangential<P>> {};

// Whether P declares a member named update (any signature, template or overloaded): naming it
// through a class that also inherits a probe's update is ambiguous exactly then.
struct update_probe {
    void update();
};
template <class P>
struct update_lookup : P, update_probe {};
template <class P>
concept has_update_member = std::is_class_v<P> && !requires {
    &update_lookup<P>::update;
};

// Whether part P's update() takes (contact, P's history, args...).
template <class P, int Dim, class... Args>
concept updates_with = requires(const P& p, const Contact<Dim>& c,
                                typename P::template History<Dim>& h, Args&... args) {
    p.update(c, h, args...);
};

// Index of the first part satisfying Pred (or sizeof...(Ps) when none does).
template <template <class> class Pred, class... Ps>
constexpr std::size_t index_of() {
    std::size_t i = 0;
    bool found = false;
    ((found ? void() : (Pred<Ps>::value ? void(found = true) : void(++i))), ...);
    return i;
}
} // namespace detail

template <AnyPart... Parts>
class ContactLaw {
    static constexpr std::size_t normal_index = detail::index_of<detail::normal_pred, Parts...>();
    static constexpr std::size_t tangential_index =
        detail::index_of<detail::tangential_pred, Parts...>();

    static_assert(detail::count_parts<detail::normal_pred, Parts...>() == 1,
                  "a ContactLaw needs exactly one normal elastic part");
    static_assert(detail::count_parts<detail::tangential_pred, Parts...>() <= 1,
                  "a ContactLaw takes at most one tangential part");

public:
    static constexpr bool has_tangential = tangential_index < sizeof...(Parts);
    static constexpr bool has_cohesion = (Cohesion<Parts> || ...);

    // The per-contact state of exactly these parts, in the order the parts are listed.
    template <int Dim>
    struct History {
        [[no_unique_address]] std::tuple<typename Parts::template History<Dim>...> parts{};

        // The same contact seen from j: what j's side of the pair must store.
        History mirrored() const {
            History m;
            m.parts = std::apply(
                [](const auto&... h) { return std::make_tuple(mirrored_history(h)...); }, parts);
            return m;
        }
    };

    explicit ContactLaw(Parts... parts) : parts_(std::move(parts)...) {}

    template <std::size_t I>
    const auto& part() const {
        return std::get<I>(parts_);
    }
    template <class P>
    const P& part() const {
        return std::get<P>(parts_);
    }

    // Overlaps above this fraction of the smaller diameter set Interaction::overlap_exceeded
    // (Mikami 1998, 3.3.2: beyond ~10 % of d_p the soft-sphere physics breaks down).
    ContactLaw& set_overlap_guard(double fraction_of_diameter) {
        guard_ = require_positive("overlap_guard", fraction_of_diameter);
        return *this;
    }
    double overlap_guard() const { return guard_; }

    // How far apart (gap, m) the law still acts between spheres of radii ri and rj: 0 for a dry
    // law, the rupture distance for a liquid bridge. Neighbor lists must cover it.
    double reach(double ri, double rj) const {
        double r = 0.0;
        for_each_part([&](const auto& p) {
            if constexpr (Cohesion<std::decay_t<decltype(p)>>)
                r = std::max(r, static_cast<double>(p.reach(ri, rj)));
        });
        return r;
    }

    // Duration of a head-on impact (s) at the given approach speed, from the normal part.
    double contact_duration(double effective_mass, double effective_radius, double speed) const {
        return normal().contact_duration(effective_mass, effective_radius, speed);
    }

    // A stable time step: a fraction of the contact duration (Mikami 1998 and Tsuji 1993 use
    // 1/5, Eq. 3.19). Pass the pair's reduced mass m* = m/2 for equal spheres: with one
    // particle's mass the step is sqrt(2) too long.
    double stable_time_step(double effective_mass, double effective_radius, double speed,
                            double fraction = 0.2) const {
        return fraction * contact_duration(effective_mass, effective_radius, speed);
    }

    // The force on i (j gets the exact reaction) and the torques on both, advancing the
    // history by dt.
    template <int Dim>
    COHESIVE_HOT_INLINE Interaction<Dim> interact(const Contact<Dim>& c, History<Dim>& h,
                                                  double dt) const {
        Interaction<Dim> out;
        const bool touching = c.gap < 0.0;
        out.touching = touching;

        CohesionResponse pull;
        if constexpr (has_cohesion)
            pull = cohesion(c, h, dt);
        if constexpr (!has_cohesion) {
            if (!touching) {
                reset_contact_history(h);
                return out;
            }
        }

        // Each response is initialised from its part's return value (no copy through memory).
        const NormalResponse n = normal_response(c, h, touching);
        out.overlap_exceeded =
            touching && c.overlap() > guard_ * 2.0 * std::min(c.radius_i, c.radius_j);
        const TangentialResponse<Dim> t = tangential_response(c, h, n, pull, touching, dt);

        const double normal_elastic = n.elastic - pull.elastic_pull;
        const double normal_dissipative = n.dissipative - pull.dissipative_pull;
        // The total first, as a hand-written kernel does (the split below is dead code to a
        // caller that reads only force and torques).
        const Vec<Dim>& ft = t.force;
        out.normal_force = normal_elastic + normal_dissipative;
        out.force = ft - out.normal_force * c.normal;
        out.elastic_force = t.elastic - normal_elastic * c.normal;
        out.dissipative_force = (ft - t.elastic) - normal_dissipative * c.normal;
        if constexpr (has_tangential) {
            out.torque_i = moment(Vec<Dim>(c.lever_i * c.normal), ft);
            out.torque_j = moment(Vec<Dim>(c.lever_j * c.normal), ft);
        }
        out.sliding = t.sliding;
        out.stored_energy = n.stored_energy + t.stored_energy + pull.stored_energy;
        out.dissipated_energy =
            n.dissipative * c.normal_velocity() * dt + t.dissipated_energy + pull.dissipated_energy;
        return out;
    }

    // Whether update(contact, history, args...) reaches a part: true when some part's update()
    // takes these arguments, or when no part has an update() (a dry law: nothing to do).
    template <int Dim, class... Args>
    static constexpr bool update_accepts = (detail::updates_with<Parts, Dim, Args...> || ...) ||
                                           !(detail::has_update_member<Parts> || ...);

    // Bridge life: forms, ruptures, grows. Each part with an update(contact, history, args...)
    // member gets the call; dry parts are skipped at compile time. A call that no part's
    // update() accepts is a compile-time error (it would silently form no bridge).
    template <int Dim, class... Args>
    void update(const Contact<Dim>& c, History<Dim>& h, Args&&... args) const {
        static_assert(update_accepts<Dim, std::remove_reference_t<Args>...>,
                      "ContactLaw::update(contact, history, args...): no part's update() accepts "
                      "these arguments, so no bridge would form or rupture; pass what the "
                      "bridge part's update() takes (e.g. LiquidBridge: films, i, j)");
        update_parts(c, h, std::index_sequence_for<Parts...>{}, args...);
    }

private:
    const auto& normal() const { return std::get<normal_index>(parts_); }

    template <int Dim>
    COHESIVE_HOT_INLINE NormalResponse normal_response(const Contact<Dim>& c, History<Dim>& h,
                                                       bool touching) const {
        auto& hn = std::get<normal_index>(h.parts);
        if (touching)
            return normal().respond(c, hn);
        hn = {};
        return NormalResponse{};
    }

    template <int Dim>
    COHESIVE_HOT_INLINE TangentialResponse<Dim>
    tangential_response(const Contact<Dim>& c, History<Dim>& h, const NormalResponse& n,
                        const CohesionResponse& pull, bool touching, double dt) const {
        if constexpr (has_tangential) {
            auto& ht = std::get<tangential_index>(h.parts);
            if (touching) {
                double reference = n.elastic + n.dissipative;
                if constexpr (has_cohesion) // a dry law has no pull: no "+ 0.0" in its kernel
                    reference += pull.elastic_pull;
                return std::get<tangential_index>(parts_).respond(c, ht, n, reference, pull.bonded,
                                                                  dt);
            }
            if constexpr (has_cohesion)
                if (pull.bonded) { // apart, held by a bond: the bond's spring, undamped
                    NormalResponse bond;
                    bond.tangential_stiffness = pull.shear_stiffness;
                    return std::get<tangential_index>(parts_).respond(c, ht, bond, 0.0, true, dt);
                }
            ht = {};
        }
        return TangentialResponse<Dim>{};
    }

    template <class F>
    void for_each_part(F&& f) const {
        std::apply([&](const auto&... p) { (f(p), ...); }, parts_);
    }

    template <int Dim>
    CohesionResponse cohesion(const Contact<Dim>& c, History<Dim>& h, double dt) const {
        CohesionResponse sum;
        cohesion_parts(c, h, dt, sum, std::index_sequence_for<Parts...>{});
        return sum;
    }
    template <int Dim, std::size_t... I>
    void cohesion_parts(const Contact<Dim>& c, History<Dim>& h, double dt, CohesionResponse& sum,
                        std::index_sequence<I...>) const {
        (
            [&] {
                using P = std::tuple_element_t<I, std::tuple<Parts...>>;
                if constexpr (Cohesion<P>) {
                    const CohesionResponse r =
                        std::get<I>(parts_).respond(c, std::get<I>(h.parts), dt);
                    sum.elastic_pull += r.elastic_pull;
                    sum.dissipative_pull += r.dissipative_pull;
                    sum.stored_energy += r.stored_energy;
                    sum.dissipated_energy += r.dissipated_energy;
                    sum.bonded = sum.bonded || r.bonded;
                    sum.shear_stiffness += r.shear_stiffness;
                }
            }(),
            ...);
    }

    template <int Dim>
    static void reset_contact_history(History<Dim>& h) {
        std::get<normal_index>(h.parts) = {};
        if constexpr (has_tangential)
            std::get<tangential_index>(h.parts) = {};
    }

    template <int Dim, std::size_t... I, class... Args>
    void update_parts(const Contact<Dim>& c, History<Dim>& h, std::index_sequence<I...>,
                      Args&... args) const {
        (
            [&] {
                using P = std::tuple_element_t<I, std::tuple<Parts...>>;
                if constexpr (detail::updates_with<P, Dim, Args...>)
                    std::get<I>(parts_).update(c, std::get<I>(h.parts), args...);
            }(),
            ...);
    }

    std::tuple<Parts...> parts_;
    double guard_ = 0.1;
};

} // namespace cohesive
