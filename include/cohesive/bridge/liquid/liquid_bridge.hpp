#pragma once
// LiquidBridge<ForceModel>: the pendular liquid bridge as a ContactLaw cohesion part, living as
// the thesis' DEM model has it (Mikami 1998, 3.4.1):
//  - forms when the surfaces meet (gap <= 0), in ContactLaw::update (a step of its own), with
//    one half-bridge drop V^ r^3 / 2 from each particle's film (LiquidFilms); a film holding less
//    gives what it has, an empty one nothing, so the bridge is smaller; no bridge forms when the
//    pair's liquid is below the model's smallest fitted V^ (or is zero, when the model allows
//    extrapolation); a sphere-wall bridge takes one drop from the particle and, with a wet wall
//    (the default: "treated in the same manner", assumption 7), an equal drop from the wall;
//  - pulls at every gap below its rupture gap h_c: in contact (the elastic repulsion is added by
//    the law) and apart. At a negative gap (overlap) the pull is the contact value F(h = 0): the
//    meniscus sits around the contact, and the overlap is the elastic part's business;
//  - ruptures in update() once gap >= h_c; each particle gets back exactly the units it gave
//    (a wet wall's drop is drawn from no film: the wall never runs dry).
// The force is the model's, in its dimensionless form F = pi R gamma F^(V / R^3, h / R, theta),
// with the pair's radius R = 2 ri rj / (ri + rj) (twice the effective radius: R = r for equal
// spheres, and for unequal spheres the equal pair with the same Derjaguin contact force
// 2 pi R* gamma (cos theta_i + cos theta_j): the Derjaguin radius), and for a wall R = r with the
// model's wall form. The contact angle of unlike surfaces follows
// pair_contact_angle.hpp.
//
// A model with a preparation (PreparedForceModel, force_model.hpp) is asked for it once, when
// the bridge forms; the history keeps it, and each evaluation pays for the gap only.
//
// Energy: stored_energy is the work done against the pull since the bridge formed (trapezoidal
// along the gaps the contact visits, so it is path-independent to second order in the step);
// at rupture it is released as dissipated_energy (the next respond() reports it), so a
// form-stretch-rupture cycle dissipates the integral of F over the gap.
//
// A DEM step, per candidate pair within law.reach(ri, rj) (+ skin); a wall contact passes
// j = LiquidFilms::no_particle and asks law.reach(ri, +infinity):
//   auto c = sphere_sphere(...);           // or sphere_wall(...)
//   law.update(c, history, films, i, j);   // forms / ruptures
//   auto f = law.interact(c, history, dt); // forces
// Before dropping a pair's history (it left the neighbor list), call update() once more with its
// current contact: its gap is beyond reach >= h_c, so the bridge ruptures and its liquid returns.

#include <cohesive/bridge/liquid/force_model.hpp>
#include <cohesive/bridge/liquid/liquid_film.hpp>
#include <cohesive/bridge/liquid/pair_contact_angle.hpp>
#include <cohesive/core/concepts.hpp>
#include <cohesive/core/contact.hpp>
#include <cohesive/core/errors.hpp>
#include <cohesive/core/history_fields.hpp>
#include <cohesive/core/interaction.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <utility>

namespace cohesive {

// Whether the walls carry liquid of their own.
enum class WallFilm {
    wet, // a wall bridge holds the particle's drop plus an equal one from the wall (default)
    dry, // a wall bridge holds the particle's drop only
};

struct LiquidBridgeParameters {
    double surface_tension;     // gamma (N/m)
    double volume_hat;          // V^ = V / r^3 of a bridge from two full drops of equal spheres
    double contact_angle = 0.0; // theta of the particles' surface (rad); the thesis uses 0
    std::optional<double> partner_contact_angle{}; // particle j's surface (rad); default: same
    std::optional<double> wall_contact_angle{};    // the wall's surface (rad); default: same
    WallFilm wall_film = WallFilm::wet;
};

namespace detail {
// What a bridge keeps of its force model's preparation: nothing for a model without one.
template <class Model>
struct PreparedOf {
    struct type {};
};
template <PreparedForceModel Model>
struct PreparedOf<Model> {
    using type = typename Model::Prepared;
};
} // namespace detail

template <LiquidBridgeForceModel Model>
class LiquidBridge {
public:
    using part_kind = cohesion_part_tag;
    using Units = LiquidFilms::Units;
    using Prepared = typename detail::PreparedOf<Model>::type;

    template <int Dim>
    struct History {
        Units from_i = 0;           // liquid lent by i's film (units)
        Units from_j = 0;           // liquid lent by j's film (units); 0 for a wall
        double volume_hat = 0.0;    // V / R^3 of the live bridge; 0 = no bridge
        double rupture_gap = 0.0;   // h_c (m)
        double stored_energy = 0.0; // work done against the pull since it formed (J)
        double last_gap = 0.0;      // gap (m) and pull (N) at the last evaluation
        double last_pull = 0.0;
        double released_energy = 0.0; // freed at the last rupture, not yet reported (J)
        [[no_unique_address]] Prepared prepared{}; // the model's look-up of (V^, theta)

        // Without `prepared`: a reader remakes it from V^ (restore()).
        static constexpr HistoryFormat format{"liquid-bridge", 1};
        static constexpr auto fields() {
            return std::tuple{field("from_i", &History::from_i),
                              field("from_j", &History::from_j),
                              field("volume_hat", &History::volume_hat),
                              field("rupture_gap", &History::rupture_gap),
                              field("stored_energy", &History::stored_energy),
                              field("last_gap", &History::last_gap),
                              field("last_pull", &History::last_pull),
                              field("released_energy", &History::released_energy)};
        }

        bool bridged() const { return volume_hat > 0.0; }
        History mirrored() const {
            History m = *this;
            std::swap(m.from_i, m.from_j);
            return m;
        }
    };

    // Throws invalid_parameter for non-physical values, and when the bridges it will form
    // (equal spheres: V^; a wall: V^, or V^ / 2 with a dry wall) lie outside the model's range
    // and the model does not allow extrapolation.
    LiquidBridge(Model model, const LiquidBridgeParameters& p)
        : model_(std::move(model)), gamma_(require_positive("surface_tension", p.surface_tension)),
          volume_hat_(require_positive("volume_hat", p.volume_hat)),
          wall_drops_(p.wall_film == WallFilm::wet ? 2.0 : 1.0) {
        const double theta = checked_angle("contact_angle", p.contact_angle);
        const double partner =
            checked_angle("partner_contact_angle", p.partner_contact_angle.value_or(theta));
        const double wall =
            checked_angle("wall_contact_angle", p.wall_contact_angle.value_or(theta));
        angle_sphere_ = pair_contact_angle(theta, partner);
        angle_wall_ = pair_contact_angle(theta, wall);
        check_model_range(BridgeGeometry::sphere_sphere, volume_hat_, angle_sphere_);
        check_model_range(BridgeGeometry::sphere_wall, 0.5 * wall_drops_ * volume_hat_,
                          angle_wall_);
        smallest_volume_hat_ = extrapolates() ? 0.0 : model_.validity().volume_hat_min;
    }

    const Model& model() const { return model_; }
    double surface_tension() const { return gamma_; }
    double volume_hat() const { return volume_hat_; }
    double pair_contact_angle_sphere() const { return angle_sphere_; } // (rad)
    double pair_contact_angle_wall() const { return angle_wall_; }     // (rad)

    // The rupture gap (m) of the largest bridge two spheres of radii ri, rj can hold (two full
    // drops); rj = +infinity asks for a sphere-wall bridge. Neighbor lists must cover it.
    double reach(double ri, double rj) const {
        if (std::isinf(rj)) {
            const double v = wall_drops_ * half_bridge_volume(ri, volume_hat_);
            return ri * model_.rupture_gap_hat(BridgeGeometry::sphere_wall, v / (ri * ri * ri),
                                               angle_wall_);
        }
        const double r = pair_radius(ri, rj);
        const double v = half_bridge_volume(ri, volume_hat_) + half_bridge_volume(rj, volume_hat_);
        return r * model_.rupture_gap_hat(BridgeGeometry::sphere_sphere, v / (r * r * r),
                                          angle_sphere_);
    }

    // Forms a bridge when the surfaces meet, ruptures it beyond h_c. i and j index films (j is
    // ignored for a wall contact: pass LiquidFilms::no_particle).
    template <int Dim>
    void update(const Contact<Dim>& c, History<Dim>& h, LiquidFilms& films, std::size_t i,
                std::size_t j) const {
        if (h.bridged()) {
            if (c.gap >= h.rupture_gap)
                rupture(c, h, films, i, j);
            return;
        }
        if (c.gap <= 0.0)
            form(c, h, films, i, j);
    }

    // The static pull (> 0 draws the surfaces together) and the energy bookkeeping.
    template <int Dim>
    CohesionResponse respond(const Contact<Dim>& c, History<Dim>& h, double /*dt*/) const {
        CohesionResponse r;
        r.dissipated_energy = h.released_energy;
        h.released_energy = 0.0;
        if (!h.bridged())
            return r;
        const double f = pull(c, h);
        h.stored_energy += path_work(h.last_gap, h.last_pull, c.gap, f, h.rupture_gap);
        h.last_gap = c.gap;
        h.last_pull = f;
        r.elastic_pull = f;
        r.stored_energy = h.stored_energy;
        return r;
    }

    // The pull (N) a bridge of V^ = volume_hat (scaled by this contact's pair radius) exerts at
    // this contact's gap: 0 at or beyond rupture_gap, the contact value in overlap.
    template <int Dim>
    double pull(const Contact<Dim>& c, double volume_hat, double rupture_gap) const {
        return pull_at(c, rupture_gap, [&](BridgeGeometry g, double gap_hat) {
            return model_.force_hat(g, volume_hat, angle(c), gap_hat);
        });
    }
    // The same for the live bridge of h, through the model's preparation when it has one (the
    // same value to the bit).
    template <int Dim>
    double pull(const Contact<Dim>& c, const History<Dim>& h) const {
        if constexpr (PreparedForceModel<Model>)
            return pull_at(c, h.rupture_gap, [&](BridgeGeometry g, double gap_hat) {
                return model_.force_hat(g, h.prepared, gap_hat);
            });
        else
            return pull(c, h.volume_hat, h.rupture_gap);
    }

    // A history read back from a file (a restart): makes its look-up again from its V^, as
    // form() made it (the same bits for a history this code wrote; a corrupt file's could
    // point outside the model's table). False if its V^ is neither 0 (no bridge) nor a finite
    // positive number.
    template <int Dim>
    bool restore(History<Dim>& h, bool wall) const {
        if (h.volume_hat == 0.0)
            return true;
        if (!(h.volume_hat > 0.0) || !std::isfinite(h.volume_hat))
            return false;
        if constexpr (PreparedForceModel<Model>) {
            const BridgeGeometry g =
                wall ? BridgeGeometry::sphere_wall : BridgeGeometry::sphere_sphere;
            h.prepared = model_.prepare(g, h.volume_hat, wall ? angle_wall_ : angle_sphere_);
        }
        return true;
    }

    // The live bridge's liquid volume (m^3); 0 without a bridge.
    template <int Dim>
    double bridge_volume(const Contact<Dim>& c, const History<Dim>& h) const {
        const double r = pair_radius(c);
        return h.volume_hat * r * r * r;
    }
    // Particle liquid the bridge holds (units): add it to LiquidFilms::total_units() to get
    // LiquidFilms::assigned_units().
    template <int Dim>
    static Units held_units(const History<Dim>& h) {
        return h.from_i + h.from_j;
    }

    // R = 2 R* for a sphere pair, the sphere's radius for a wall. Both forms go through the
    // core's effective_radius, so reach() and the per-contact rupture test agree to the bit.
    static double pair_radius(double ri, double rj) { return 2.0 * effective_radius(ri, rj); }
    template <int Dim>
    static double pair_radius(const Contact<Dim>& c) {
        return c.wall ? c.effective_radius : 2.0 * c.effective_radius;
    }

private:
    static double checked_angle(const char* name, double theta) {
        return require_in_closed(name, theta, 0.0, std::numbers::pi / 2.0);
    }
    bool extrapolates() const {
        if constexpr (RangeCheckedForceModel<Model>)
            return model_.extrapolation() == Extrapolation::allow;
        else
            return false;
    }
    void check_model_range(BridgeGeometry g, double volume_hat, double theta) const {
        if constexpr (GeometryCheckedForceModel<Model>)
            model_.check(g, volume_hat, theta);
        else if constexpr (RangeCheckedForceModel<Model>)
            check_in_range(model_, volume_hat, theta);
        else
            check_in_range(model_.validity(), volume_hat, theta, Extrapolation::forbid,
                           "the liquid bridge's force model");
    }

    // F = pi R gamma F^(h / R), with F^ = force_hat(geometry, h^); 0 at or beyond rupture_gap.
    template <int Dim, class ForceHat>
    double pull_at(const Contact<Dim>& c, double rupture_gap, ForceHat&& force_hat) const {
        if (c.gap >= rupture_gap)
            return 0.0;
        const double r = pair_radius(c);
        const double gap_hat = c.gap > 0.0 ? c.gap / r : 0.0;
        return std::numbers::pi * r * gamma_ * force_hat(geometry(c), gap_hat);
    }

    template <int Dim>
    static BridgeGeometry geometry(const Contact<Dim>& c) {
        return c.wall ? BridgeGeometry::sphere_wall : BridgeGeometry::sphere_sphere;
    }
    template <int Dim>
    double angle(const Contact<Dim>& c) const {
        return c.wall ? angle_wall_ : angle_sphere_;
    }

    template <int Dim>
    void form(const Contact<Dim>& c, History<Dim>& h, LiquidFilms& films, std::size_t i,
              std::size_t j) const {
        const Units from_i = films.draw(i, films.drop_units(c.radius_i, volume_hat_));
        const Units from_j = c.wall ? 0 : films.draw(j, films.drop_units(c.radius_j, volume_hat_));
        const double volume =
            c.wall ? wall_drops_ * films.to_volume(from_i) : films.to_volume(from_i + from_j);
        const double r = pair_radius(c);
        const double volume_hat = volume / (r * r * r);
        if (!(volume_hat > 0.0) || volume_hat < smallest_volume_hat_) {
            films.give_back(i, from_i);
            if (!c.wall)
                films.give_back(j, from_j);
            return;
        }
        h.from_i = from_i;
        h.from_j = from_j;
        h.volume_hat = volume_hat;
        h.rupture_gap = r * model_.rupture_gap_hat(geometry(c), volume_hat, angle(c));
        if constexpr (PreparedForceModel<Model>)
            h.prepared = model_.prepare(geometry(c), volume_hat, angle(c));
        h.stored_energy = 0.0;
        h.last_gap = c.gap;
        h.last_pull = pull(c, h);
    }

    template <int Dim>
    void rupture(const Contact<Dim>& c, History<Dim>& h, LiquidFilms& films, std::size_t i,
                 std::size_t j) const {
        // The pull acts up to h_c and vanishes beyond: the last stretch of the path counts.
        h.released_energy +=
            h.stored_energy + path_work(h.last_gap, h.last_pull, c.gap, 0.0, h.rupture_gap);
        films.give_back(i, h.from_i);
        if (!c.wall)
            films.give_back(j, h.from_j);
        const double released = h.released_energy;
        h = History<Dim>{};
        h.released_energy = released;
    }

    // Work (J) done against a pull that is f_a at gap a, f_b at gap b and 0 at gaps >= h_c, from
    // a to b: the trapezoid below h_c, the rectangle of the last pull up to h_c across it.
    static double path_work(double a, double f_a, double b, double f_b, double h_c) {
        if (a < h_c && b < h_c)
            return 0.5 * (f_a + f_b) * (b - a);
        if (a < h_c)
            return f_a * (h_c - a);
        if (b < h_c)
            return f_b * (b - h_c);
        return 0.0;
    }

    Model model_;
    double gamma_;
    double volume_hat_;
    double wall_drops_;
    double angle_sphere_ = 0.0;
    double angle_wall_ = 0.0;
    double smallest_volume_hat_ = 0.0;
};

} // namespace cohesive
