#pragma once
// The contact laws safire supports, built from a scene. The choice is made once: every engine
// is an instantiation for one law, so the inner loops are static (engine_variant.hpp).

#include "../../common/liquid_models.hpp"
#include "../io/scene.hpp"
#include "bridge_parts.hpp"

#include <cohesive/cohesive.hpp>

#include <string>
#include <variant>

namespace safire {

// Mikami 1998, Eqs. 3.15-3.17: linear spring-dashpot with a Coulomb slider.
using DryLinearLaw = cohesive::ContactLaw<cohesive::LinearSpringDashpot, cohesive::Coulomb>;
// Mikami 1998, Appendix B: Hertz-Mindlin with Tsuji's dashpot and a Coulomb slider.
using DryHertzLaw = cohesive::ContactLaw<cohesive::HertzMindlin, cohesive::Coulomb>;

// Mikami 1998, 3.4.1: the linear spring with a pendular liquid bridge of a chosen force model.
template <class Model>
using WetLaw = cohesive::ContactLaw<cohesive::LinearSpringDashpot, cohesive::Coulomb,
                                    cohesive::LiquidBridge<Model>>;
// Mikami 1998, 3.5.1: the linear spring with sintered iron necks (Kuczynski's surface diffusion).
using SolidLaw = cohesive::ContactLaw<cohesive::LinearSpringDashpot, cohesive::Coulomb,
                                      cohesive::SolidBridge<cohesive::SurfaceDiffusion>>;

// A law for particle-particle contacts and one for particle-wall contacts (a rigid wall changes
// the Hertzian moduli; the thesis' linear spring is the same for both).
template <class Law>
struct LawPair {
    using law_type = Law;
    Law particle;
    Law wall;
};

// A part's word in a law's name: the scene's, the model's registry name for a liquid bridge,
// and "iron" for safire's sintered necks, which are iron's.
template <class Part>
inline constexpr const char* part_name = nullptr;
template <>
inline constexpr const char* part_name<cohesive::LinearSpringDashpot> = "linear";
template <>
inline constexpr const char* part_name<cohesive::HertzMindlin> = "hertz";
template <class Model>
inline constexpr const char*
    part_name<cohesive::LiquidBridge<Model>> = cohesive_examples::liquid_model_name<Model>();
template <>
inline constexpr const char* part_name<cohesive::SolidBridge<cohesive::SurfaceDiffusion>> = "iron";

// The name a state file records, so a bed is not read into an engine of another law: the
// bridge kind, the normal part and the bridge ("dry-hertz", "wet-linear-table").
template <class Law>
struct LawName;
template <class Normal, class... Bridge>
struct LawName<cohesive::ContactLaw<Normal, cohesive::Coulomb, Bridge...>> {
    static std::string get() {
        using Parts = BridgeParts<cohesive::ContactLaw<Normal, cohesive::Coulomb, Bridge...>>;
        std::string name = Parts::liquid ? "wet" : Parts::solid ? "solid" : "dry";
        name = name + "-" + part_name<Normal>;
        ((name = name + "-" + part_name<Bridge>), ...);
        return name;
    }
};
template <class Law>
std::string law_name() {
    return LawName<Law>::get();
}

namespace detail {
template <class Models>
struct AnyLawsOf;
template <class... Models>
struct AnyLawsOf<cohesive_examples::TypeList<Models...>> {
    using type = std::variant<LawPair<DryLinearLaw>, LawPair<DryHertzLaw>,
                              LawPair<WetLaw<Models>>..., LawPair<SolidLaw>>;
};
} // namespace detail

// Every law safire has engines for: the dry ones, a wet one per model type of the registry's
// engine entries, the sintering one.
using AnyLaws =
    detail::AnyLawsOf<cohesive_examples::liquid_model_types<cohesive_examples::engine>>::type;

namespace detail {
// The particle and wall laws of a wet scene with the force model `model`.
template <class Model>
LawPair<WetLaw<Model>> wet_laws(const cohesive::LinearSpringDashpot& spring,
                                const cohesive::Coulomb& friction, Model model, const Scene& s) {
    cohesive::LiquidBridgeParameters p{s.liquid.surface_tension, s.liquid.volume_hat,
                                       s.liquid.contact_angle};
    p.wall_film = s.liquid.wet_walls ? cohesive::WallFilm::wet : cohesive::WallFilm::dry;
    WetLaw<Model> law{spring, friction, cohesive::LiquidBridge<Model>{std::move(model), p}};
    law.set_overlap_guard(s.overlap_guard);
    return {law, law};
}

inline LawPair<SolidLaw> solid_laws(const cohesive::LinearSpringDashpot& spring,
                                    const cohesive::Coulomb& friction, const Scene& s) {
    using namespace cohesive;
    const SinteringSettings& t = s.sintering;
    SolidBridgeParameters p;
    p.roughness = t.asperities > 0 ? Roughness::asperities(t.asperities, t.asperity_radius)
                                   : Roughness::smooth();
    p.normal_strength = t.normal_strength;
    p.shear_strength = t.shear_strength;
    p.friction = t.bond_friction;
    p.tensile_stiffness = s.stiffness; // 3.5.1, assumption 1: the bond's spring is the contact's
    p.clock = t.real_collision_time ? CollisionClock::linear_spring(iron().elastic, s.stiffness)
                                    : CollisionClock::real_time();
    SolidLaw law{spring, friction, SolidBridge<SurfaceDiffusion>{SurfaceDiffusion{iron()}, p}};
    law.set_overlap_guard(s.overlap_guard);
    return {law, law};
}
} // namespace detail

inline AnyLaws make_laws(const Scene& s) {
    using namespace cohesive;
    const Coulomb friction{s.friction};
    if (s.law == LawKind::hertz) {
        const ElasticMaterial m{s.youngs_modulus, s.poisson_ratio, s.density};
        m.validate();
        const auto law = [&](const ElasticMaterial& other) {
            return DryHertzLaw{HertzMindlin{effective_youngs_modulus(m, other),
                                            effective_shear_modulus(m, other), s.restitution},
                               friction}
                .set_overlap_guard(s.overlap_guard);
        };
        return LawPair<DryHertzLaw>{law(m), law(rigid_wall)};
    }
    const LinearSpringDashpot spring{s.stiffness, s.restitution, s.tangential_stiffness};
    if (s.bridge == BridgeKind::solid)
        return detail::solid_laws(spring, friction, s);
    if (s.bridge == BridgeKind::liquid)
        return cohesive_examples::with_liquid_model<cohesive_examples::engine>(
            s.liquid.model, [&](const auto& m) -> AnyLaws {
                return detail::wet_laws(spring, friction, m.make(Extrapolation::forbid), s);
            });
    DryLinearLaw law{spring, friction};
    law.set_overlap_guard(s.overlap_guard);
    return LawPair<DryLinearLaw>{law, law};
}

// The stable step of the scene's particles: 1/5 of a pair's contact duration with the reduced
// mass m* = m/2 and R* = R/2 (equal spheres), the tighter of pair and wall contacts.
inline double stable_step(const AnyLaws& laws, const Scene& s) {
    const double m = s.particle_mass(), r = s.particle_radius();
    return std::visit(
        [&](const auto& l) {
            return std::min(l.particle.stable_time_step(0.5 * m, 0.5 * r, s.impact_speed),
                            l.wall.stable_time_step(m, r, s.impact_speed));
        },
        laws);
}

} // namespace safire
