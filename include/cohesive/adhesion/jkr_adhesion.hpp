#pragma once
// JkrAdhesion: the JKR adhesion of dry elastic spheres (Johnson, Kendall & Roberts 1971) as a
// ContactLaw cohesion part beside HertzMindlin, which it turns into the JKR curve
// (adhesion/jkr_curve.hpp):
//   const HertzMindlin hertz{material, material, e};
//   ContactLaw<HertzMindlin, Coulomb, JkrAdhesion> law{
//       hertz, Coulomb{mu}, JkrAdhesion{hertz.effective_youngs_modulus(), W}};
// Its pull is the Hertz force minus the JKR force at the same overlap, so that the law's sum is
// the JKR force, F_JKR(delta) = 4/3 E* sqrt(R*) delta^(3/2) - pull; it needs the E* of the
// HertzMindlin beside it. Hysteresis as under displacement control (Johnson 1985, Sec. 5.5):
//  - approaching, nothing acts until the surfaces meet; at zero overlap the contact snaps to
//    the JKR branch (F = -8/9 F_c, a = a_0);
//  - separating, the contact holds at negative overlap, pulling with -F_JKR, down to
//    delta_c = -(3/4) (pi^2 W^2 R* / E*^2)^(1/3) (F = -5/9 F_c), where it tears;
//    reach() = -delta_c, so neighbor lists cover the neck.
// The pair loses U_c = 7.09 (W^5 R*^4 / E*^2)^(1/3) per contact made and torn (Thornton &
// Ning 1998): an elastic head-on impact below jkr_sticking_velocity() sticks.
// Damping is the HertzMindlin dashpot while the surfaces overlap; the pull adds none. The
// friction limit is mu (F_n + pull) with F_n the normal part's force (contact_law.hpp), i.e.
// mu (F_JKR + 2 pull); at zero overlap pull = 8/9 F_c. The tangential spring is the Mindlin one
// of the Hertz contact radius, and idle in the neck (negative overlap).
// Energy: the pull's work along the path (adhesion/pull_path.hpp); the tear releases it.

#include <cohesive/adhesion/jkr_curve.hpp>
#include <cohesive/adhesion/pull_path.hpp>
#include <cohesive/core/concepts.hpp>
#include <cohesive/core/contact.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/interaction.hpp>

#include <cmath>

namespace cohesive {

class JkrAdhesion {
public:
    using part_kind = cohesion_part_tag;
    template <int Dim>
    struct History {
        PullPath path; // the same seen from i and j

        static constexpr HistoryFormat format{"jkr", 1};
        static constexpr auto fields() { return std::tuple{field("path", &History::path)}; }
    };

    // E* (Pa) of the pair, as the HertzMindlin beside it has it; W the work of adhesion (J/m^2).
    JkrAdhesion(double effective_youngs_modulus, double work_of_adhesion)
        : e_star_(require_positive("effective_youngs_modulus", effective_youngs_modulus)),
          w_(require_positive("work_of_adhesion", work_of_adhesion)) {}

    double effective_youngs_modulus() const { return e_star_; }
    double work_of_adhesion() const { return w_; }

    // The JKR curve of a pair of effective radius R* (m).
    JkrCurve curve(double effective_radius) const { return {e_star_, w_, effective_radius}; }

    // -delta_c (m) of spheres of radii ri and rj (rj = +infinity: a wall).
    double reach(double ri, double rj) const {
        return -curve(std::isinf(rj) ? ri : effective_radius(ri, rj)).critical_overlap();
    }

    template <int Dim>
    CohesionResponse respond(const Contact<Dim>& c, History<Dim>& h, double /*dt*/) const {
        return h.path.advance(c.gap, pull(c, h.path.pulling()));
    }

    // The pull (N) at this contact: 0 apart, Hertz - JKR once made (in_contact: the surfaces
    // met and have not torn since), 0 again below delta_c.
    template <int Dim>
    double pull(const Contact<Dim>& c, bool in_contact) const {
        const double delta = c.overlap();
        if (!(delta > 0.0) && !in_contact)
            return 0.0;
        const JkrCurve jkr = curve(c.effective_radius);
        if (delta < jkr.critical_overlap())
            return 0.0;
        // Hertz 1882: 4/3 E* sqrt(R*) delta^(3/2), what HertzMindlin pushes with.
        const double hertz =
            delta > 0.0 ? 4.0 / 3.0 * e_star_ * std::sqrt(c.effective_radius * delta) * delta : 0.0;
        return hertz - jkr.force(delta);
    }

private:
    double e_star_, w_;
};

static_assert(Cohesion<JkrAdhesion>);

} // namespace cohesive
