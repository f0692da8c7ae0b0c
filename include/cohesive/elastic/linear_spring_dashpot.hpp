#pragma once
// Linear spring-dashpot normal law with a linear tangential spring (Cundall & Strack 1979;
// Tsuji, Kawaguchi & Tanaka 1993; Mikami 1998, Eqs. 3.15-3.16):
//   F_n = k_n delta + eta_n d(delta)/dt,   eta_n = 2 zeta sqrt(k_n m*),
// with zeta derived from the restitution e (elastic/restitution.hpp): the thesis' Eq. 3.18
// prints zeta^2 in place of zeta. The tangential spring k_t (default k_n, as Tsuji 1993) gets
// the same damping ratio: eta_t = 2 zeta sqrt(k_t m*).

#include <cohesive/core/concepts.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/inline.hpp>
#include <cohesive/elastic/attraction.hpp>
#include <cohesive/elastic/restitution.hpp>

#include <cmath>
#include <numbers>

namespace cohesive {

class LinearSpringDashpot {
public:
    using part_kind = normal_part_tag;
    template <int Dim>
    struct History {
        static constexpr HistoryFormat format{"linear-spring-dashpot", 1};
        static constexpr auto fields() { return std::tuple{}; }
    };

    // Normal stiffness k_n (N/m) and restitution e in (0, 1]; the tangential spring gets k_n.
    LinearSpringDashpot(double stiffness, double restitution)
        : LinearSpringDashpot(stiffness, restitution, stiffness) {}

    LinearSpringDashpot(double stiffness, double restitution, double tangential_stiffness,
                        Attraction attraction = Attraction::forbid)
        : k_n_(require_positive("stiffness", stiffness)),
          k_t_(require_positive("tangential_stiffness", tangential_stiffness)),
          e_(require_in_left_open("restitution", restitution, 0.0, 1.0)),
          zeta_(linear_damping_ratio(restitution, attraction)),
          damping_n_(2.0 * zeta_ * std::sqrt(k_n_)), damping_t_(2.0 * zeta_ * std::sqrt(k_t_)),
          attraction_(attraction) {}

    double stiffness() const { return k_n_; }
    double tangential_stiffness() const { return k_t_; }
    double restitution() const { return e_; }
    double damping_ratio() const { return zeta_; }
    Attraction attraction() const { return attraction_; }

    template <int Dim>
    COHESIVE_HOT_INLINE NormalResponse respond(const Contact<Dim>& c, History<Dim>&) const {
        const double delta = c.overlap();
        const double m = c.effective_mass;
        NormalResponse r;
        r.elastic = k_n_ * delta;
        r.stored_energy = 0.5 * k_n_ * delta * delta;
        const double sqrt_m = std::sqrt(m); // eta = 2 zeta sqrt(k m*), one root per contact
        r.dissipative = damping_n_ * sqrt_m * c.normal_velocity();
        if (attraction_ == Attraction::forbid && r.elastic + r.dissipative < 0.0)
            r.dissipative = -r.elastic;
        r.tangential_stiffness = k_t_;
        r.tangential_damping = damping_t_ * sqrt_m;
        return r;
    }

    // Undamped half period pi sqrt(m*/k_n) (Mikami 1998, Eq. 3.19, with the pair's reduced
    // mass); damping only lengthens the contact, so this bounds the duration from below.
    double contact_duration(double effective_mass, double /*effective_radius*/,
                            double /*speed*/) const {
        return std::numbers::pi * std::sqrt(effective_mass / k_n_);
    }

private:
    double k_n_, k_t_, e_, zeta_;
    double damping_n_, damping_t_; // 2 zeta sqrt(k_n), 2 zeta sqrt(k_t)
    Attraction attraction_;
};

static_assert(NormalElastic<LinearSpringDashpot>);

} // namespace cohesive
