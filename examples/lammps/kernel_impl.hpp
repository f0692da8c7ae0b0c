#pragma once
// KernelOf<Law>: the loops of kernel.hpp for one ContactLaw, compiled for it. Included by the
// kernel_*.cpp files: the dry laws, and the liquid models in three shares.

#include "../common/liquid_models.hpp"
#include "kernel.hpp"

#include <cohesive/cohesive.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <type_traits>
#include <typeinfo>

namespace cohesive::lammps {

namespace detail {
template <class P>
struct is_liquid : std::false_type {};
template <class M>
struct is_liquid<LiquidBridge<M>> : std::true_type {};
template <class P>
struct is_solid : std::false_type {};
template <class G>
struct is_solid<SolidBridge<G>> : std::true_type {};

// Index of Law's first part for which Is holds; the part count if none does.
template <template <class> class Is, class Law>
struct index_of;
template <template <class> class Is, class... P>
struct index_of<Is, ContactLaw<P...>> {
    static constexpr std::size_t value = [] {
        constexpr bool is[] = {Is<P>::value...};
        std::size_t k = 0;
        while (k < sizeof...(P) && !is[k])
            ++k;
        return k;
    }();
    static constexpr bool found = value < sizeof...(P);
};
} // namespace detail

// Law: ContactLaw<Normal, Coulomb[, LiquidBridge<Model> | SolidBridge<Growth>]>.
template <class Law>
class KernelOf final : public Kernel {
    using H = typename Law::template History<3>;
    static constexpr int history_doubles = static_cast<int>((sizeof(H) + 7) / 8);
    using Liquid = detail::index_of<detail::is_liquid, Law>;
    using Bond = detail::index_of<detail::is_solid, Law>;
    static constexpr bool Wet = Liquid::found;
    static constexpr bool Solid = Bond::found;

public:
    // temperature (K): of every contact, for a solid law's growth.
    KernelOf(Law pair_law, Law wall_law, double temperature)
        : pair_(std::move(pair_law)), wall_(std::move(wall_law)), temperature_(temperature) {
        if constexpr (Solid)
            require_positive("temperature", temperature);
    }

    int record_doubles() const override { return 1 + history_doubles; }
    // FNV-1a of the type's (mangled) name and its parts' history layouts
    // (cohesive/core/history_fields.hpp): a restart file's records are refused by a build whose
    // histories differ, even in a law of the same name.
    std::int64_t law_id() const override {
        std::string key = typeid(Law).name();
        for (const std::string& part : cohesive::part_layouts<H>())
            key += " " + part;
        std::uint64_t h = 14695981039346656037ull;
        for (const char c : key)
            h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        return static_cast<std::int64_t>(h >> 12);
    }
    bool wet() const override { return Wet; }
    double reach(double ri, double rj) const override {
        // A bond's reach (sigma_n n pi a^2 / k_b) can be metres for smooth necks on a soft
        // spring; the list follows bonds to one radius of gap, and one stretched further is
        // lost at a rebuild, which FixCohesiveHistory stops with an error.
        double r = 0.0;
        if constexpr (Wet)
            r = pair_.template part<Liquid::value>().reach(ri, rj);
        if constexpr (Solid)
            r = std::max(
                r, std::min(pair_.template part<Bond::value>().reach(ri, rj), std::max(ri, rj)));
        return r;
    }
    double drop_volume(double radius) const override {
        if constexpr (Wet)
            return half_bridge_volume(radius, pair_.template part<Liquid::value>().volume_hat());
        else
            return 0.0 * radius;
    }

    void mirror(const double* in, double* out) const override {
        out[0] = in[0];
        store(load(in).mirrored(), out);
    }

    Tally tally(const double* record) const override {
        Tally t;
        if (record[0] != 0.0)
            count_bridge(load(record), t);
        return t;
    }

    Tally pairs(const Atoms& a, const PairList& list, LiquidFilms* films,
                double dt) const override {
        Tally t;
        const SinteringStep step = sintering(pair_, dt);
        const int n = record_doubles();
        for (int ii = 0; ii < list.inum; ++ii) {
            const int i = list.ilist[ii];
            const int* jlist = list.firstneigh[i];
            double* rec = list.records + list.offset[ii] * static_cast<std::size_t>(n);
            for (int jj = 0; jj < list.numneigh[i]; ++jj, rec += n) {
                const int j = jlist[jj] & list.neighmask;
                const double dx = a.x[j][0] - a.x[i][0], dy = a.x[j][1] - a.x[i][1],
                             dz = a.x[j][2] - a.x[i][2];
                const double touch = a.radius[i] + a.radius[j];
                if (rec[0] == 0.0 && dx * dx + dy * dy + dz * dz >= touch * touch)
                    continue; // apart and unbridged: nothing acts, nothing to keep
                H h = rec[0] == 0.0 ? H{} : load(rec);
                const Contact<3> c = sphere_sphere<3>(
                    vec(a.x[i]), vec(a.x[j]), vec(a.v[i]), vec(a.v[j]), vec(a.omega[i]),
                    vec(a.omega[j]), a.radius[i], a.radius[j], a.rmass[i], a.rmass[j]);
                if constexpr (Wet) {
                    const bool was = std::get<Liquid::value>(h.parts).bridged();
                    pair_.update(c, h, *films, static_cast<std::size_t>(i),
                                 static_cast<std::size_t>(j));
                    t.ruptures += was && !std::get<Liquid::value>(h.parts).bridged();
                }
                const Interaction<3> out = pair_.interact(c, h, dt);
                grow(pair_, c, h, step, out, t);
                for (int k = 0; k < 3; ++k) {
                    a.f[i][k] += out.force[k];
                    a.f[j][k] -= out.force[k];
                    a.torque[i][k] += out.torque_i[k];
                    a.torque[j][k] += out.torque_j[k];
                }
                const std::int64_t bridges = t.bridges;
                keep(h, out.touching, rec, t);
                if (j >= list.nlocal)
                    t.ghost_bridges += t.bridges - bridges;
            }
        }
        return t;
    }

    Tally walls(const Atoms& a, const WallList& list, LiquidFilms* films,
                double dt) const override {
        Tally t;
        const SinteringStep step = sintering(wall_, dt);
        const auto nw = static_cast<std::size_t>(list.count);
        const auto n = static_cast<std::size_t>(record_doubles());
        for (int i = 0; i < list.nlocal; ++i) {
            if (!(list.mask[i] & list.groupbit))
                continue;
            double* rec = list.records + static_cast<std::size_t>(i) * nw * n;
            for (std::size_t w = 0; w < nw; ++w, rec += n) {
                const WallPlane& p = list.walls[w];
                if (rec[0] == 0.0 && (a.x[i][p.axis] - p.coordinate) * p.side >= a.radius[i])
                    continue; // apart and unbridged
                wall(a, i, p, rec, films, dt, step, t);
            }
        }
        return t;
    }

private:
    // One wall against atom i, whose record is rec.
    void wall(const Atoms& a, int i, const WallPlane& p, double* rec, LiquidFilms* films, double dt,
              const SinteringStep& step, Tally& t) const {
        Wall<3> plane;
        plane.point = Vec<3>::Zero();
        plane.point[p.axis] = p.coordinate;
        plane.normal = Vec<3>::Zero();
        plane.normal[p.axis] = p.side;
        H h = rec[0] == 0.0 ? H{} : load(rec);
        const Contact<3> c = sphere_wall<3>(vec(a.x[i]), vec(a.v[i]), vec(a.omega[i]), a.radius[i],
                                            a.rmass[i], plane);
        if constexpr (Wet) {
            const bool was = std::get<Liquid::value>(h.parts).bridged();
            wall_.update(c, h, *films, static_cast<std::size_t>(i), LiquidFilms::no_particle);
            t.ruptures += was && !std::get<Liquid::value>(h.parts).bridged();
        } else {
            (void)films;
        }
        const Interaction<3> out = wall_.interact(c, h, dt);
        grow(wall_, c, h, step, out, t);
        for (int k = 0; k < 3; ++k) {
            a.f[i][k] += out.force[k];
            a.torque[i][k] += out.torque_i[k];
        }
        keep(h, out.touching, rec, t);
    }

    static Vec<3> vec(const double* p) { return Vec<3>(p[0], p[1], p[2]); }
    static H load(const double* rec) {
        H h;
        std::memcpy(static_cast<void*>(&h), rec + 1, sizeof(H));
        return h;
    }
    static void store(const H& h, double* rec) {
        std::memcpy(static_cast<void*>(rec + 1), static_cast<const void*>(&h), sizeof(H));
    }
    // The step's sintering conditions (validated) for a solid law; unused otherwise.
    SinteringStep sintering(const Law& law, double dt) const {
        if constexpr (Solid)
            return law.template part<Bond::value>().step(dt, temperature_);
        else
            return SinteringStep{dt, 0.0, 0.0};
    }
    // A solid bond's life after the step's interaction (Mikami 1998, 3.5.1): grows, breaks.
    static void grow([[maybe_unused]] const Law& law, [[maybe_unused]] const Contact<3>& c,
                     [[maybe_unused]] H& h, [[maybe_unused]] const SinteringStep& step,
                     [[maybe_unused]] const Interaction<3>& out, [[maybe_unused]] Tally& t) {
        if constexpr (Solid) {
            const bool was = std::get<Bond::value>(h.parts).bonded();
            law.update(c, h, step, out);
            t.breakages += was && !std::get<Bond::value>(h.parts).bonded();
        }
    }
    // Adds h's live bridge and bond to t; whether it holds either.
    static bool count_bridge([[maybe_unused]] const H& h, [[maybe_unused]] Tally& t) {
        bool held = false;
        if constexpr (Wet) {
            const auto& b = std::get<Liquid::value>(h.parts);
            t.bridges += b.bridged();
            t.held_units += b.from_i + b.from_j;
            held = b.bridged();
        }
        if constexpr (Solid) {
            const auto& b = std::get<Bond::value>(h.parts);
            t.bonds += b.bonded();
            t.largest_neck = std::max(t.largest_neck, b.neck_radius);
            held = held || b.bonded();
        }
        return held;
    }
    // Keeps the record of a pair that touches or holds a bridge or bond; clears any other, so
    // an inactive record is all zeros.
    static void keep(const H& h, bool touching, double* rec, Tally& t) {
        const bool held = count_bridge(h, t);
        t.contacts += touching;
        if (touching || held) {
            rec[0] = 1.0;
            store(h, rec);
        } else {
            std::memset(static_cast<void*>(rec), 0, sizeof(double) * (1 + history_doubles));
        }
    }

    Law pair_;
    Law wall_;
    double temperature_;
};

// The normal part of spec, against a particle or against a rigid wall.
inline LinearSpringDashpot linear_part(const LawSpec& s) {
    return LinearSpringDashpot{s.stiffness, s.restitution};
}
inline HertzMindlin hertz_part(const LawSpec& s, bool wall) {
    const ElasticMaterial m{s.youngs_modulus, s.poisson_ratio, 1.0};
    return HertzMindlin{m, wall ? rigid_wall : m, s.restitution};
}

inline LiquidBridgeParameters liquid_parameters(const LawSpec& s) {
    LiquidBridgeParameters p;
    p.surface_tension = s.surface_tension;
    p.volume_hat = s.volume_hat;
    p.contact_angle = s.contact_angle;
    return p;
}

// The bond of spec with necks grown by Growth, of iron (sintering_material.hpp). k_b defaults
// to the linear spring's k (Mikami 1998, 3.5.1, assumption 1: the bond's spring is the
// contact's); collisions are credited with iron's real Hertz duration (assumption 3) unless
// collision_time is dem.
template <class Growth>
SolidBridge<Growth> solid_part(const LawSpec& s) {
    const SinteringMaterial fe = iron();
    SolidBridgeParameters p;
    p.roughness =
        s.necks > 0 ? Roughness::asperities(s.necks, s.neck_curvature) : Roughness::smooth();
    p.normal_strength = s.normal_strength;
    p.shear_strength = s.shear_strength;
    p.friction = s.bond_friction;
    p.tensile_stiffness = s.bond_stiffness > 0.0 ? s.bond_stiffness : s.stiffness;
    if (!s.real_collision_time)
        p.clock = CollisionClock::real_time();
    else if (s.normal == LawSpec::Normal::linear)
        p.clock = CollisionClock::linear_spring(fe.elastic, s.stiffness);
    else
        p.clock = CollisionClock::soft_hertz(
            fe.elastic, ElasticMaterial{s.youngs_modulus, s.poisson_ratio, 1.0});
    return SolidBridge<Growth>{Growth{fe}, p};
}

// The kernel of spec's normal part and Coulomb friction with the given bridge parts.
template <class... Bridges>
std::unique_ptr<Kernel> make_law(const LawSpec& s, const Bridges&... bridges) {
    const Coulomb friction{s.friction};
    if (s.normal == LawSpec::Normal::linear) {
        using L = ContactLaw<LinearSpringDashpot, Coulomb, Bridges...>;
        return std::make_unique<KernelOf<L>>(L{linear_part(s), friction, bridges...},
                                             L{linear_part(s), friction, bridges...},
                                             s.temperature);
    }
    using L = ContactLaw<HertzMindlin, Coulomb, Bridges...>;
    return std::make_unique<KernelOf<L>>(L{hertz_part(s, false), friction, bridges...},
                                         L{hertz_part(s, true), friction, bridges...},
                                         s.temperature);
}

// The kernel of spec with liquid bridges of Model.
template <class Model>
std::unique_ptr<Kernel> make_kernel_with(const LawSpec& s, Model model) {
    return make_law(s, LiquidBridge<Model>{std::move(model), liquid_parameters(s)});
}

// The kernel of spec's liquid model if it is in share File of the registry's models
// (examples/common/liquid_models.hpp), else null. kernel_liquid_<a, b, c>.cpp compile one share
// each, side by side in a parallel build.
inline constexpr std::size_t liquid_kernel_files = 3;
template <std::size_t File>
std::unique_ptr<Kernel> make_liquid_kernel(const LawSpec& s) {
    std::unique_ptr<Kernel> kernel;
    cohesive_examples::for_each_liquid_model_in_share<File, liquid_kernel_files>(
        [&](const auto& m) {
            if (s.model == m.name)
                kernel = make_kernel_with(s, m.make(Extrapolation::forbid));
        });
    return kernel;
}

std::unique_ptr<Kernel> make_dry_kernel(const LawSpec& s); // no bridge, or a solid one alone
std::unique_ptr<Kernel> make_liquid_kernel_a(const LawSpec& s);
std::unique_ptr<Kernel> make_liquid_kernel_b(const LawSpec& s);
std::unique_ptr<Kernel> make_liquid_kernel_c(const LawSpec& s);

} // namespace cohesive::lammps
