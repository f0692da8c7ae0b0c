#pragma once
// VanDerWaals: the van der Waals attraction of two spheres across a gap (Hamaker 1937,
// Physica 4:1058-1072) as a ContactLaw cohesion part, in Derjaguin's approximation for gaps
// small against the radii (Israelachvili 2011, Intermolecular and Surface Forces, Ch. 13):
//   F(D) = A R* / (6 D^2),  the potential -A R* / (6 D),
// A the Hamaker constant (J), D the surface gap, R* the effective radius (the sphere's for a
// wall). Two cut-offs: below the minimum separation D_0 (contact and overlap) the pull stays at
// A R* / (6 D_0^2), which is DMT's 2 pi W R* with W = A / (12 pi D_0^2) (Israelachvili's
// 0.165 nm gives the measured surface energies of most solids); beyond the cut-off distance
// D_max it is 0, and reach() = D_max. Beside HertzMindlin it is DMT with the attraction across
// the gap; beside JkrAdhesion or DmtAdhesion it would count the contact's adhesion twice.
// Valid for D_max << R* and unretarded gaps (below ~5 nm). Energy: the pull's work along the
// path (adhesion/pull_path.hpp); the jump at D_max leaves a step's share, A R* v dt / (12 D_max^2).

#include <cohesive/adhesion/pull_path.hpp>
#include <cohesive/core/concepts.hpp>
#include <cohesive/core/contact.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/interaction.hpp>

#include <algorithm>
#include <cmath>

namespace cohesive {

struct VanDerWaalsParameters {
    double hamaker_constant;              // A (J)
    double cutoff_distance;               // D_max (m): no pull beyond
    double minimum_separation = 1.65e-10; // D_0 (m) (Israelachvili 2011, Ch. 13)
};

class VanDerWaals {
public:
    using part_kind = cohesion_part_tag;
    template <int Dim>
    struct History {
        PullPath path; // the same seen from i and j

        static constexpr HistoryFormat format{"van-der-waals", 1};
        static constexpr auto fields() { return std::tuple{field("path", &History::path)}; }
    };

    explicit VanDerWaals(const VanDerWaalsParameters& p)
        : a_(require_positive("hamaker_constant", p.hamaker_constant)),
          d_0_(require_positive("minimum_separation", p.minimum_separation)),
          d_max_(p.cutoff_distance) {
        // A finite cut-off: it is the part's reach, which sizes the neighbor lists.
        if (!(d_max_ > d_0_) || !std::isfinite(d_max_))
            throw invalid_parameter("cutoff_distance", d_max_,
                                    "finite and > minimum_separation (m)");
    }

    double hamaker_constant() const { return a_; }
    double minimum_separation() const { return d_0_; }
    double cutoff_distance() const { return d_max_; }

    double reach(double /*ri*/, double /*rj*/) const { return d_max_; }

    // The pull (N) of a pair of effective radius R* (m) at gap D (m).
    double pull(double effective_radius, double gap) const {
        if (!(gap < d_max_))
            return 0.0;
        const double d = std::max(gap, d_0_);
        return a_ * effective_radius / (6.0 * d * d);
    }

    template <int Dim>
    CohesionResponse respond(const Contact<Dim>& c, History<Dim>& h, double /*dt*/) const {
        return h.path.advance(c.gap, pull(c.effective_radius, c.gap));
    }

private:
    double a_, d_0_, d_max_;
};

static_assert(Cohesion<VanDerWaals>);

} // namespace cohesive
