#pragma once
// Hertz normal law with Mindlin-Deresiewicz tangential stiffness and Tsuji's dashpot:
//   F_n = 4/3 E* sqrt(R*) delta^(3/2) + alpha sqrt(m* k_n) delta^(1/4) d(delta)/dt,
//   k_n = 4/3 E* sqrt(R*),  k_t = 8 G* a,  a = sqrt(R* delta)
// (Hertz 1882; Mindlin & Deresiewicz 1953; Mikami 1998, Appendix B, Eqs. B.1-B.2, which is
// this for equal spheres; Tsuji, Tanaka & Ishida 1992 for the dashpot). alpha follows from
// the restitution e exactly (elastic/restitution.hpp), because the damped Hertzian impact is
// scale free: the restitution does not depend on the impact speed, size or material.
// The tangential dashpot is eta_t = alpha sqrt(m* k_t).
//
// When the overlap shrinks, the stored tangential spring force is scaled with k_t (the
// "no-slip unloading" of Di Renzo & Di Maio 2005), so a Mindlin spring never returns more
// energy than it stored.

#include <cohesive/core/concepts.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/inline.hpp>
#include <cohesive/core/material.hpp>
#include <cohesive/elastic/attraction.hpp>
#include <cohesive/elastic/restitution.hpp>

#include <boost/math/special_functions/beta.hpp>

#include <cmath>

namespace cohesive {

class HertzMindlin {
public:
    using part_kind = normal_part_tag;
    template <int Dim>
    struct History {
        double tangential_stiffness = 0.0; // k_t at the previous step (N/m)

        static constexpr HistoryFormat format{"hertz-mindlin", 1};
        static constexpr auto fields() {
            return std::tuple{field("tangential_stiffness", &History::tangential_stiffness)};
        }
    };

    // From the two materials (use rigid_wall for a rigid plane) and the pair's restitution.
    HertzMindlin(const ElasticMaterial& i, const ElasticMaterial& j, double restitution,
                 Attraction attraction = Attraction::forbid)
        : HertzMindlin(cohesive::effective_youngs_modulus(i.validate(), j.validate()),
                       cohesive::effective_shear_modulus(i, j), restitution, attraction) {}

    // From the effective moduli E* and G* directly.
    HertzMindlin(double effective_youngs_modulus, double effective_shear_modulus,
                 double restitution, Attraction attraction = Attraction::forbid)
        : e_star_(require_positive("effective_youngs_modulus", effective_youngs_modulus)),
          g_star_(require_positive("effective_shear_modulus", effective_shear_modulus)),
          e_(require_in_left_open("restitution", restitution, 0.0, 1.0)),
          alpha_(hertz_damping_alpha(restitution, attraction)), attraction_(attraction) {}

    double effective_youngs_modulus() const { return e_star_; }
    double effective_shear_modulus() const { return g_star_; }
    double restitution() const { return e_; }
    double damping_alpha() const { return alpha_; }
    Attraction attraction() const { return attraction_; }

    template <int Dim>
    COHESIVE_HOT_INLINE NormalResponse respond(const Contact<Dim>& c, History<Dim>& h) const {
        const double delta = c.overlap();
        const double m = c.effective_mass;
        const double a = std::sqrt(c.effective_radius * delta); // contact radius
        const double k_secant = 4.0 / 3.0 * e_star_ * a;        // F / delta
        NormalResponse r;
        r.elastic = k_secant * delta;
        r.stored_energy = 0.4 * r.elastic * delta; // 8/15 E* sqrt(R*) delta^(5/2)
        r.dissipative = alpha_ * std::sqrt(m * k_secant) * c.normal_velocity();
        if (attraction_ == Attraction::forbid && r.elastic + r.dissipative < 0.0)
            r.dissipative = -r.elastic;
        const double k_t = 8.0 * g_star_ * a;
        r.tangential_stiffness = k_t;
        r.tangential_damping = alpha_ * std::sqrt(m * k_t);
        if (k_t < h.tangential_stiffness)
            r.tangential_history_scale = k_t / h.tangential_stiffness;
        r.previous_tangential_stiffness = h.tangential_stiffness;
        h.tangential_stiffness = k_t;
        return r;
    }

    // Hertz's impact duration for approach speed v, undamped (Johnson 1985, Sec. 11.4):
    //   t_c = 2 (2/5) B(2/5, 1/2) delta_max / v = 2.943 delta_max / v,
    //   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
    double contact_duration(double effective_mass, double effective_radius, double speed) const {
        return 2.0 * 0.4 * boost::math::beta(0.4, 0.5) *
               max_overlap(effective_mass, effective_radius, speed) / speed;
    }

    // Hertz's maximum overlap of an undamped impact at approach speed v.
    double max_overlap(double effective_mass, double effective_radius, double speed) const {
        return std::pow(15.0 * effective_mass * speed * speed /
                            (16.0 * e_star_ * std::sqrt(effective_radius)),
                        0.4);
    }

private:
    double e_star_, g_star_, e_, alpha_;
    Attraction attraction_;
};

static_assert(NormalElastic<HertzMindlin>);

} // namespace cohesive
