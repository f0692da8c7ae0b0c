#pragma once
// DmtAdhesion: the DMT adhesion of dry, stiff spheres (Derjaguin, Muller & Toporov 1975,
// J. Colloid Interface Sci. 53:314-326; Maugis 2000, Sec. 5.3) as a ContactLaw cohesion part
// beside HertzMindlin: while the surfaces overlap the contact keeps its Hertz shape and the
// surface forces around it pull with the constant
//   F_c = 2 pi W R*,   so   F_DMT = 4/3 E* sqrt(R*) delta^(3/2) - 2 pi W R*,
// W the work of adhesion (2 gamma for like surfaces). The pull starts and stops at zero overlap
// (no hysteresis: the contact is conservative, and a pair sticks only when the HertzMindlin
// dashpot takes the approach energy); the attraction across a gap is not part of DMT's contact
// law (pair it with a van der Waals part for that). The friction limit is mu (F_n + F_c) with
// F_n the normal part's force (contact_law.hpp): mu (F_DMT + 2 F_c), the |F_n + 2 F_pulloff| of
// LAMMPS's granular styles. Energy: the pull's work along the path (adhesion/pull_path.hpp).

#include <cohesive/adhesion/pull_path.hpp>
#include <cohesive/core/concepts.hpp>
#include <cohesive/core/contact.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/interaction.hpp>

#include <numbers>

namespace cohesive {

class DmtAdhesion {
public:
    using part_kind = cohesion_part_tag;
    template <int Dim>
    struct History {
        PullPath path; // the same seen from i and j

        static constexpr HistoryFormat format{"dmt", 1};
        static constexpr auto fields() { return std::tuple{field("path", &History::path)}; }
    };

    // W: the work of adhesion (J/m^2).
    explicit DmtAdhesion(double work_of_adhesion)
        : w_(require_positive("work_of_adhesion", work_of_adhesion)) {}

    double work_of_adhesion() const { return w_; }

    // F_c = 2 pi W R* (N) of a pair of effective radius R* (m).
    double pull_off_force(double effective_radius) const {
        return 2.0 * std::numbers::pi * w_ * effective_radius;
    }

    // DMT acts in contact only.
    double reach(double /*ri*/, double /*rj*/) const { return 0.0; }

    template <int Dim>
    CohesionResponse respond(const Contact<Dim>& c, History<Dim>& h, double /*dt*/) const {
        return h.path.advance(c.gap, c.touching() ? pull_off_force(c.effective_radius) : 0.0);
    }

private:
    double w_;
};

static_assert(Cohesion<DmtAdhesion>);

} // namespace cohesive
