#pragma once
// Exact static liquid bridge at constant volume (Mikami 1998, Eqs. 2.1-2.7): equal spheres, or
// a sphere and a plane wall, with contact angle theta on every surface. Lengths / R, V^ = V / R^3,
// F^ = F / (pi R gamma) = 2 C (Eq. 2.7 with Eq. 2.2 at the neck).
//
// Method. A bridge is one profile (laplace_young_profile.hpp), measured from its extremum of
// radius y_m: a neck, or the bulge of a barrel-shaped bridge (phi + theta > 90 deg, the
// sphere-sphere profile bulges between the spheres), that meets the sphere at filling angle phi
// with contact angle theta, and, for the wall, meets the plane x = 0 at theta (cos(alpha) =
// sin(theta) on the falling side of the neck). At constant V^ the static bridges form a
// one-parameter family; its extremum radius y_m is monotone along it, through the fold and
// through the crossover from barrel (y_m > cos(theta)) to neck (y_m < cos(theta)) via the
// cylinder y_m = cos(theta). For a given y_m one root search (Boost TOMS 748) on phi closes the
// volume condition (Eq. 2.6), and the gap follows from the geometry. The rupture gap h_c^ is the
// fold, the maximum of the gap over the family (Boost Brent); the stable branch is the one with
// the larger neck (Lian et al. 1993), y_m above the fold's.
//
// Sphere-wall bridges whose waist leaves the liquid. At large V^ and theta the wall bridge near
// contact has phi + theta > 90 deg: its meridian falls monotonically from the wall to the sphere
// and its waist lies beyond the sphere's contact line, so no neck radius names it. Those are
// built in the tangent-angle chart (laplace_young_profile.hpp, TangentAngleProfile): phi and
// H^ give C at the contact line, the profile runs from psi = phi + theta there to pi - theta at
// the wall, and at fixed phi one root search in H^ closes the volume (angle_member). The family
// parameter beyond the transition is the contact radius sin(phi); it equals the neck radius at
// the transition (the waist on the contact line, sin(phi) = cos(theta)), so y_m stays one
// continuous, monotone parameter through it. Near it, where the (neck, filling angle) chart is
// singular, the member of neck y_m is found in the tangent-angle chart too (wall_neck_member).
//
// Domain: sphere-sphere bridges that the family follows from contact (a barrel or a neck) to a
// fold with a neck: every V^ in [1e-5, 0.1] for theta <= 62.5 deg (bench_bridge_domain: 65
// volumes per angle); beyond, some volumes are refused (e.g. V^ = 0.075 at 65 deg, or V^ = 0.1 at
// 85 deg, whose fold would be a barrel); sphere-wall bridges from contact (the waist in the
// liquid or beyond the sphere's contact line) to a fold with a neck, the wall met before or past
// the profile's steepest point (wall_member): every V^ for theta <= 70 deg (bench_bridge_domain;
// tested to 60 deg: tests/bridge/liquid_models/wall_waist.cpp), some large V^ refused from
// 72.5 deg; unequal spheres (unequal_member): necks, every V^ in [1e-5, 0.03] for theta <= 60
// deg and R2 / R1 in [1, 6] (a scan by 5 deg and half decades), V^ = 0.1 to 52.5 deg (from 55
// deg refused near contact); every geometry: V^ >= 1e-11. Outside,
// the constructor throws invalid_parameter rather than answering wrongly.
//
// Negative gap (overlap): the solver has no geometry for interpenetrating spheres; at_gap()
// returns the bridge at contact (h^ = 0) for h^ < 0, the convention of the closed forms too.

#include <cohesive/bridge/liquid/force_model.hpp>
#include <cohesive/bridge/liquid/laplace_young_profile.hpp>
#include <cohesive/core/errors.hpp>

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

namespace cohesive {

enum class BridgeStatus {
    bridge,  // a stable static bridge exists at this gap
    ruptured // the gap is at or beyond the rupture gap: no bridge, no force
};

// One static bridge (lengths / R). When status == ruptured only gap_hat is meaningful and the
// others are 0.
struct LaplaceYoungBridge {
    BridgeStatus status = BridgeStatus::ruptured;
    double gap_hat = 0.0;
    double force_hat = 0.0;          // F^ = F / (pi R gamma), > 0 attractive
    double filling_angle = 0.0;      // phi on the sphere(s) (rad)
    double wall_radius_hat = 0.0;    // radius of the wetted disc on the wall / R (sphere-wall)
    double mean_curvature_hat = 0.0; // H^ = H R (> 0: liquid pressure below ambient)
    double neck_radius_hat = 0.0;    // y_0 / R (a wall bridge whose waist lies beyond the
                                     // sphere's contact line: that line's radius sin(phi))
    double volume_hat = 0.0;         // the volume of the computed profile (equals V^)
    double filling_angle_2 = 0.0;    // phi on the second sphere (unequal spheres; else = phi)
};

// The quadrature of the profile integrals: standard (Gauss-Kronrod 31, error estimate 1e-10)
// or fine (Gauss-Kronrod 61, 1e-12), the reference of the self-convergence study.
enum class Quadrature { standard, fine };

// Which of the two points of a profile of negative curvature whose slope meets the wall at
// theta: before the profile's steepest point (near the neck) or past it.
enum class WallRoot { near, far };

class LaplaceYoungSolver {
public:
    LaplaceYoungSolver(BridgeGeometry geometry, double volume_hat, double contact_angle,
                       Quadrature quadrature = Quadrature::standard)
        : geometry_(geometry), volume_hat_(checked_volume_hat(volume_hat)),
          theta_(require_in_closed("contact_angle", contact_angle, 0.0, 0.5 * std::numbers::pi)),
          quadrature_(quadrature) {
        find_fold();
    }

    // Unequal spheres, radii R1 and R2 = radius_ratio R1 >= R1: the same profile meets both
    // with contact angle theta (Mikami 1998, Eqs. 2.1-2.7; the second contact fixes the second
    // filling angle). Lengths / R1, V^ = V / R1^3, F^ = F / (pi R1 gamma); filling_angle is on
    // sphere 1, filling_angle_2 on sphere 2. Bridges with a neck between the spheres, both met on
    // the neck's rising side (no barrels, no meridian whose neck leaves the liquid). At R2 = R1
    // from about 35 deg the rupture gap is the point where the asymmetric family branches off
    // the equal solver's symmetric one, short of its fold (unequal_member).
    static LaplaceYoungSolver unequal_spheres(double radius_ratio, double volume_hat,
                                              double contact_angle,
                                              Quadrature quadrature = Quadrature::standard) {
        return LaplaceYoungSolver(require_in_closed("radius_ratio", radius_ratio, 1.0, 1e12),
                                  volume_hat, contact_angle, quadrature);
    }

    BridgeGeometry geometry() const { return geometry_; }
    // R2 / R1 of an unequal pair (0 when built for equal spheres or a wall).
    double radius_ratio() const { return radius_ratio_; }
    double volume_hat() const { return volume_hat_; }
    double contact_angle() const { return theta_; }
    double rupture_gap_hat() const { return fold_.gap_hat; }
    // The bridge at the fold (the last one before rupture).
    const LaplaceYoungBridge& fold() const { return fold_; }

    // The stable bridge at gap h^ (h^ < 0: the bridge at contact); ruptured at h^ >= h_c^.
    LaplaceYoungBridge at_gap(double gap_hat) const {
        require_finite("gap_hat", gap_hat);
        const double h = gap_hat > 0.0 ? gap_hat : 0.0;
        if (h >= fold_.gap_hat) {
            LaplaceYoungBridge none;
            none.gap_hat = gap_hat;
            return none;
        }
        // Bracket on the stable side: the fold's neck and a larger neck with a gap below h.
        const double lo = fold_.neck_radius_hat;
        const double hi = neck_with_gap_below(h);
        const auto f = [&](double y) {
            return family(y).gap_hat - h;
        };
        std::uintmax_t iterations = 200;
        const auto r = boost::math::tools::toms748_solve(
            f, lo, hi, fold_.gap_hat - h, family(hi).gap_hat - h,
            boost::math::tools::eps_tolerance<double>(52), iterations);
        LaplaceYoungBridge b = family(0.5 * (r.first + r.second));
        if (gap_hat < 0.0)
            b.gap_hat = gap_hat;
        return b;
    }

    // The member of the constant-volume family with neck radius y_m (stable or not), or
    // nothing when no bridge of the domain has that neck.
    std::optional<LaplaceYoungBridge> member(double neck_radius_hat) const {
        const double y_m = neck_radius_hat;
        if (!(y_m > 0.0) || y_m >= 1.0)
            return std::nullopt;
        // A neck meets the sphere at y_c = sin(phi) > y_m on its rising side only while
        // phi + theta <= pi/2, so y_m < cos(theta); a larger extremum is a barrel's bulge, and
        // for the wall a larger parameter is the contact radius sin(phi) of a bridge whose
        // waist lies beyond the contact line.
        if (geometry_ == BridgeGeometry::sphere_wall)
            return y_m > std::cos(theta_) ? angle_member(std::asin(y_m)) : wall_neck_member(y_m);
        if (radius_ratio_ > 0.0)
            return unequal_member(y_m);
        if (y_m > std::cos(theta_))
            return barrel_member(y_m);
        return neck_member(y_m);
    }

    // The sphere-wall bridge of filling angle phi and mean curvature H^ in the tangent-angle
    // chart (laplace_young_profile.hpp): C from the sphere's contact line (Eq. 2.3), where
    // psi = phi + theta, to the plane, where the profile meets it at theta: sin(psi) = sin(theta)
    // on the far side of pi/2, psi = pi - theta (Eq. 2.2). Its neck_radius_hat is the liquid's
    // narrowest radius: the waist (psi = pi/2) when the liquid holds it, else the contact line
    // sin(phi) (the waist lies beyond the sphere contact: phi + theta > pi/2). Nothing when the
    // chart's branch does not cover the range or the contact point is not on it.
    std::optional<LaplaceYoungBridge> angle_shape(double phi, double mean_curvature_hat) const {
        const double h = mean_curvature_hat, y_c = std::sin(phi);
        const double psi_c = phi + theta_, psi_w = std::numbers::pi - theta_;
        const laplace_young::TangentAngleProfile p(y_c * std::sin(psi_c) + h * y_c * y_c, h);
        if (!p.covers(psi_c, psi_w) || !(std::sin(psi_c) + 2.0 * h * y_c > 0.0))
            return std::nullopt;
        const auto in = integrals(p, psi_c, psi_w);
        LaplaceYoungBridge b;
        b.status = BridgeStatus::bridge;
        b.filling_angle = b.filling_angle_2 = phi;
        b.mean_curvature_hat = h;
        b.neck_radius_hat = psi_c < 0.5 * std::numbers::pi ? p.radius(0.5 * std::numbers::pi) : y_c;
        b.force_hat = 2.0 * p.first_integral(); // Eq. 2.7
        b.wall_radius_hat = p.radius(psi_w);
        b.gap_hat = in.length - laplace_young::one_minus_cos(phi);
        b.volume_hat = in.volume - laplace_young::cap_volume(phi);
        return b;
    }

    // The sphere-wall bridge of volume V^ at filling angle phi in the tangent-angle chart. At
    // fixed phi the volume falls with H^ along the chart's branch, from its end (D = 0 at the
    // end of the range of smaller sin(psi)) to -cap as H^ -> infinity (seen in scans of H^ at
    // 50-60 deg, phi 5-55 deg; the family's continuity in h^ is tested), so one root search
    // (TOMS 748) in H^ closes Eq. 2.6; nothing when even the branch's end holds less.
    std::optional<LaplaceYoungBridge> angle_member(double phi) const {
        const double y_c = std::sin(phi), s_c = std::sin(phi + theta_);
        const double m = std::min(s_c, std::sin(theta_));
        if (!(s_c > 0.0) || !(m > 0.0))
            return std::nullopt;
        // The branch's end: sin(psi)^2 + 4 H^ C = 0 at the smaller sine m, C = y_c s_c + H^ y_c^2.
        const double h_end = -m * m / (2.0 * y_c * (s_c + std::sqrt((s_c - m) * (s_c + m))));
        const auto excess = [&](double h) {
            const auto b = angle_shape(phi, h);
            return b ? b->volume_hat - volume_hat_ : std::numeric_limits<double>::quiet_NaN();
        };
        double lo = h_end + 1e-9 * (1.0 + std::abs(h_end)), f_lo = excess(lo);
        if (!(f_lo > 0.0))
            return std::nullopt;
        double hi = std::max(1.0, 2.0 * std::abs(h_end)), f_hi = excess(hi);
        for (int i = 0; i < 60 && f_hi >= 0.0; ++i) {
            lo = hi;
            f_lo = f_hi;
            hi *= 2.0;
            f_hi = excess(hi);
        }
        if (!(f_hi < 0.0))
            return std::nullopt;
        std::uintmax_t iterations = 200;
        const auto r = boost::math::tools::toms748_solve(
            excess, lo, hi, f_lo, f_hi, boost::math::tools::eps_tolerance<double>(53), iterations);
        return angle_shape(phi, 0.5 * (r.first + r.second));
    }

    // The sphere-wall member whose neck is y_m. Where the curvature is negative the wall meets
    // the profile at two points of slope theta, before or past its steepest point (WallRoot);
    // the two sheets of shapes join where those points merge. Along the family (contact to
    // fold and beyond) the filling angle falls continuously and the wall point crosses from the
    // near sheet to the far one near the fold (from about 35 deg); the other roots at the same
    // neck, of much larger filling angle, belong to other families. So the member is the root of
    // smallest filling angle over both sheets (its continuity in h^ is tested).
    std::optional<LaplaceYoungBridge> wall_member(double y_m) const {
        const double lo = std::asin(y_m), hi = phi_max();
        if (!(hi > lo))
            return std::nullopt;
        std::optional<LaplaceYoungBridge> best = neck_member(y_m);
        double limit = best ? best->filling_angle : hi;
        // A sheet can end and start again between two samples of the scan (at V^ = 1e-5, 55 deg
        // the far root near the fold lies on a sheet 0.1 deg wide): where the coarse scan finds
        // no root, a dense one looks again.
        for (const int samples : {32, 512}) {
            for (const auto root : {WallRoot::near, WallRoot::far}) {
                if (auto b = first_volume_root(y_m, lo, limit, root, samples)) {
                    limit = b->filling_angle;
                    best = b;
                }
            }
            if (best)
                break;
        }
        return best;
    }

    // The sphere-wall member of neck y_m <= cos(theta). As y_m nears cos(theta) the neck nears
    // the sphere's contact line, where the (neck, filling angle) chart is singular: its volume
    // residual grows from 1e-13 at 5 % below cos(theta) to 1e-8 at 2e-4 below, and closer it
    // misses the member. Within those 5 % the member is the tangent-angle chart's bridge whose
    // waist is y_m, found by a root search in phi between asin(y_m) (the waist below y_m) and
    // pi/2 - theta (the waist on the contact line, cos(theta) > y_m).
    std::optional<LaplaceYoungBridge> wall_neck_member(double y_m) const {
        if (y_m > std::cos(theta_) * (1.0 - 0.05)) {
            const auto excess = [&](double phi) {
                const auto a = angle_member(phi);
                return a ? a->neck_radius_hat - y_m : std::numeric_limits<double>::quiet_NaN();
            };
            const double lo = std::asin(y_m), hi = 0.5 * std::numbers::pi - theta_;
            const double f_lo = excess(lo), f_hi = excess(hi);
            if (f_lo < 0.0 && f_hi > 0.0) {
                std::uintmax_t iterations = 200;
                const auto r = boost::math::tools::toms748_solve(
                    excess, lo, hi, f_lo, f_hi, boost::math::tools::eps_tolerance<double>(53),
                    iterations);
                if (auto b = angle_member(0.5 * (r.first + r.second)))
                    return b;
            }
        }
        return wall_member(y_m);
    }

    // The member whose neck y_m meets the sphere, the wall (if any) at the nearer root.
    std::optional<LaplaceYoungBridge> neck_member(double y_m) const {
        // phi from just above the neck (the volume is then about minus the caps, < V^) up to
        // the domain's end or to where the wall can no longer be met.
        const double lo = std::asin(y_m);
        if (!(phi_max() > lo))
            return std::nullopt;
        // At phi -> asin(y_m) the bridge shrinks to the contact line: volume -> minus the caps.
        const double caps = (geometry_ == BridgeGeometry::sphere_sphere ? 2.0 : 1.0) *
                            laplace_young::cap_volume(lo);
        // First up to the rising-side end phi + theta = pi/2, then past the cylinder.
        double hi = std::max(0.5 * std::numbers::pi - theta_, lo);
        auto top = shape(y_m, hi);
        if (top && top->volume_hat < volume_hat_) {
            hi = phi_max();
            top = shape(y_m, hi);
        }
        if (!top) {
            double valid = lo;
            while (hi - valid > 1e-12 * hi) {
                const double mid = 0.5 * (valid + hi);
                (has_shape(y_m, mid) ? valid : hi) = mid;
            }
            hi = valid;
            top = shape(y_m, hi);
        }
        if (!top || top->volume_hat < volume_hat_)
            return std::nullopt;
        const auto f = [&](double phi) {
            const auto s = shape(y_m, phi);
            if (s)
                return s->volume_hat - volume_hat_;
            return (std::sin(phi) <= y_m * (1.0 + 1e-9) ? -caps : top->volume_hat) - volume_hat_;
        };
        std::uintmax_t iterations = 200;
        const auto r = boost::math::tools::toms748_solve(
            f, lo, hi, -caps - volume_hat_, top->volume_hat - volume_hat_,
            boost::math::tools::eps_tolerance<double>(53), iterations);
        // A root if both ends of the final bracket are bridges, else a jump where the wall can
        // no longer be met.
        const auto a = shape(y_m, r.first), b = shape(y_m, r.second);
        if (!a || !b)
            return std::nullopt;
        return std::abs(a->volume_hat - volume_hat_) < std::abs(b->volume_hat - volume_hat_) ? a
                                                                                             : b;
    }

    // The bridge shape with extremum radius y_m (a neck below y_c = sin(phi), a bulge above)
    // and filling angle phi, whatever its volume; nothing when the profile cannot meet the wall.
    std::optional<LaplaceYoungBridge> shape(double y_m, double phi,
                                            WallRoot wall_root = WallRoot::near) const {
        return shape(y_m, phi, wall_root, Precision::full);
    }

    // Whether shape(y_m, phi, wall_root) is a bridge, without its integrals (the searches for
    // the edge of a sheet of shapes ask only that).
    bool has_shape(double y_m, double phi, WallRoot wall_root = WallRoot::near) const {
        const auto p = profile(y_m, phi);
        return p && wall_start(*p, y_m, wall_root);
    }

    // Largest filling angle of the domain: sin(phi) sin(phi + theta), the largest neck an
    // unduloid meeting the sphere can have, peaks there.
    double phi_max() const { return 0.5 * (std::numbers::pi - theta_); }

private:
    // V^ from 1e-11 on: below, the bridge is thinner than the family's scan resolves and the
    // solver refused every angle, after seconds of search (5 s at V^ = 5e-319); now at once.
    static double checked_volume_hat(double volume_hat) {
        if (!(volume_hat >= 1e-11) || !std::isfinite(volume_hat))
            throw invalid_parameter("volume_hat", volume_hat, "finite and >= 1e-11");
        return volume_hat;
    }

    // The shape's integrals at full precision (the quadrature asked for), or coarse for the
    // sign of V - V^ in a scan (scan_excess).
    enum class Precision { full, scan };
    std::optional<LaplaceYoungBridge> shape(double y_m, double phi, WallRoot wall_root,
                                            Precision precision) const {
        const auto p = profile(y_m, phi);
        if (!p)
            return std::nullopt;
        const auto start = wall_start(*p, y_m, wall_root);
        if (!start)
            return std::nullopt;
        LaplaceYoungBridge b;
        b.status = BridgeStatus::bridge;
        b.filling_angle = phi;
        b.mean_curvature_hat = p->mean_curvature();
        b.neck_radius_hat = y_m;
        b.force_hat = 2.0 * p->first_integral(); // Eq. 2.7
        b.wall_radius_hat = start->wall_radius;
        b.filling_angle_2 = phi;
        const double from = start->arc, to = p->contact_arc();
        const auto in = precision == Precision::scan ? p->integrate<15>(from, to, 1e-6)
                                                     : integrals(*p, from, to);
        const double sphere_part = laplace_young::one_minus_cos(phi); // sphere surface to x_c
        if (geometry_ == BridgeGeometry::sphere_sphere) {
            b.gap_hat = 2.0 * (in.length - sphere_part);
            b.volume_hat = 2.0 * (in.volume - laplace_young::cap_volume(phi)); // Eq. 2.6
        } else {
            b.gap_hat = in.length - sphere_part;
            b.volume_hat = in.volume - laplace_young::cap_volume(phi);
        }
        return b;
    }

    // V - V^ of shape(y_m, phi, root) where a scan needs only its sign: from the coarse
    // quadrature (Gauss-Kronrod 15, error estimate 1e-6 of the integral, the profile's volume
    // V + caps) unless the excess is within 1e-5 of that volume, where the full shape decides;
    // so the sign is the full shape's. Nothing when there is no shape.
    std::optional<double> scan_excess(double y_m, double phi, WallRoot root) const {
        const auto coarse = shape(y_m, phi, root, Precision::scan);
        if (!coarse)
            return std::nullopt;
        const double caps = (geometry_ == BridgeGeometry::sphere_sphere ? 2.0 : 1.0) *
                            laplace_young::cap_volume(phi);
        const double excess = coarse->volume_hat - volume_hat_;
        if (std::abs(excess) > 1e-5 * (std::abs(coarse->volume_hat) + caps))
            return excess;
        const auto full = shape(y_m, phi, root);
        if (!full)
            return std::nullopt;
        return full->volume_hat - volume_hat_;
    }

    // The profile of extremum y_m through the sphere's contact at filling angle phi, or nothing.
    std::optional<laplace_young::NeckProfile> profile(double y_m, double phi) const {
        const double y_c = std::sin(phi);
        if (!(std::abs(y_c - y_m) > 1e-9 * y_m))
            return std::nullopt;
        const laplace_young::NeckProfile p(y_c, phi + theta_, y_c - y_m);
        if (!p.valid())
            return std::nullopt;
        return p;
    }

    // Where a shape's profile starts: at its extremum (arc 0), or for the wall at the wall
    // point, y sin(theta) + H y^2 = C on the falling side of the neck (Eq. 2.2); nothing when
    // the profile cannot meet the wall.
    struct Start {
        double arc = 0.0, wall_radius = 0.0;
    };
    std::optional<Start> wall_start(const laplace_young::NeckProfile& p, double y_m,
                                    WallRoot wall_root) const {
        if (geometry_ != BridgeGeometry::sphere_wall)
            return Start{};
        const double st = std::sin(theta_), h = p.mean_curvature(), c = p.first_integral();
        const double disc = st * st + 4.0 * h * c;
        if (disc < 0.0)
            return std::nullopt;
        // (A barrel's profile would fall from the wall to the sphere: not in the domain.)
        const double y_w = wall_root == WallRoot::near ? 2.0 * c / (st + std::sqrt(disc))
                                                       : (st + std::sqrt(disc)) / (-2.0 * h);
        if (wall_root == WallRoot::far && !(h < 0.0))
            return std::nullopt;
        if (p.bulge() || !(y_w >= y_m) || !p.reaches(y_w))
            return std::nullopt;
        return Start{-p.arc_to(y_w), y_w};
    }

    LaplaceYoungSolver(double radius_ratio, double volume_hat, double contact_angle,
                       Quadrature quadrature)
        : geometry_(BridgeGeometry::sphere_sphere), volume_hat_(checked_volume_hat(volume_hat)),
          theta_(require_in_closed("contact_angle", contact_angle, 0.0, 0.5 * std::numbers::pi)),
          quadrature_(quadrature), radius_ratio_(radius_ratio) {
        find_fold();
    }

    // Unequal spheres (Mikami 1998, Eqs. 2.1-2.3 on each sphere). The profile of neck y_m and
    // curvature H^ meets a sphere of radius R at contact angle theta where the profile through
    // that neck and the contact has curvature H^ (curvature_through, Eq. 2.3 with C at the
    // neck). At fixed y_m that curvature falls from +infinity just above the neck to a minimum
    // and rises again (at theta = 0 it only falls), so each H^ above the minimum meets the
    // sphere twice: nearer the neck or farther. In R1's units sphere 2's minimum lies above
    // sphere 1's (larger spheres have the higher minimum; every scan of the domain), so the
    // shapes of neck y_m form one sheet on which phi2 runs over its whole range, through its
    // minimum, while phi1 stays on the near side of its own: the family from contact (both
    // near) continues on it where, at 40-60 deg, sphere 2's contact passes its minimum before
    // the fold. At R2 = R1 the equal family's contacts pass both minima at once, where an
    // asymmetric family (one contact past its minimum, the other not) branches off the
    // symmetric one; for R2 > R1 the family from contact is the asymmetric one past that point.
    double curvature_through(double y_m, double phi, double radius) const {
        const double y_c = std::sin(phi);
        return laplace_young::NeckProfile(y_c, phi + theta_, y_c - y_m / radius).mean_curvature() /
               radius;
    }

    // One sphere's side of an unequal bridge (radius / R1), from the neck to its contact: the
    // axial length beyond the sphere's surface and the volume beyond its cap (Eq. 2.6), / R1 and
    // R1^3, and the profile (in the sphere's units).
    struct Side {
        laplace_young::NeckProfile profile;
        double length, volume;
    };
    Side unequal_side(double y_m, double phi, double radius) const {
        const double y_c = std::sin(phi);
        const laplace_young::NeckProfile p(y_c, phi + theta_, y_c - y_m / radius);
        const auto in = integrals(p, 0.0, p.contact_arc());
        const double r3 = radius * radius * radius;
        return Side{p, radius * (in.length - laplace_young::one_minus_cos(phi)),
                    r3 * (in.volume - laplace_young::cap_volume(phi))};
    }

    // The unequal shape of neck y_m meeting sphere 2 at phi2, with H^ from sphere 2 and phi1 the
    // root (TOMS 748) of the same curvature on sphere 1 in [bottom, near_end] (near_end: sphere
    // 1's curvature minimum); nothing when H^ lies outside sphere 1's range there.
    std::optional<LaplaceYoungBridge> unequal_shape(double y_m, double phi2, double bottom,
                                                    double near_end) const {
        const double h = curvature_through(y_m, phi2, radius_ratio_);
        const auto excess = [&](double phi) {
            return curvature_through(y_m, phi, 1.0) - h;
        };
        const double f_lo = excess(bottom), f_hi = excess(near_end);
        if (!(f_lo > 0.0) || !(f_hi <= 0.0))
            return std::nullopt;
        double phi1 = near_end;
        if (f_hi < 0.0) {
            std::uintmax_t iterations = 200;
            const auto r = boost::math::tools::toms748_solve(
                excess, bottom, near_end, f_lo, f_hi, boost::math::tools::eps_tolerance<double>(53),
                iterations);
            phi1 = 0.5 * (r.first + r.second);
        }
        const Side one = unequal_side(y_m, phi1, 1.0), two = unequal_side(y_m, phi2, radius_ratio_);
        LaplaceYoungBridge b;
        b.status = BridgeStatus::bridge;
        b.filling_angle = phi1;
        b.filling_angle_2 = phi2;
        b.mean_curvature_hat = one.profile.mean_curvature();
        b.neck_radius_hat = y_m;
        b.force_hat = 2.0 * one.profile.first_integral(); // Eq. 2.7
        b.gap_hat = one.length + two.length;
        b.volume_hat = one.volume + two.volume;
        return b;
    }

    // The unequal member of neck y_m: phi2 from just above the neck (both sides shrink to their
    // contact lines: volume -> minus the caps) to the rising-side end phi2 + theta = pi/2, one
    // root search (TOMS 748) on V - V^.
    std::optional<LaplaceYoungBridge> unequal_member(double y_m) const {
        const double r = radius_ratio_, top = 0.5 * std::numbers::pi - theta_;
        if (!(std::sin(top) > y_m * (1.0 + 1e-8)))
            return std::nullopt;
        const double bottom = std::asin(y_m * (1.0 + 1e-9));
        std::uintmax_t iterations = 200;
        const double near_end = boost::math::tools::brent_find_minima(
                                    [&](double phi) { return curvature_through(y_m, phi, 1.0); },
                                    bottom, top, 52, iterations)
                                    .first;
        const double lo = std::asin(y_m / r * (1.0 + 1e-9));
        const double caps =
            laplace_young::cap_volume(bottom) + r * r * r * laplace_young::cap_volume(lo);
        double hi = top;
        auto end = unequal_shape(y_m, hi, bottom, near_end);
        if (!end) {
            double valid = lo;
            while (hi - valid > 1e-12 * hi) {
                const double mid = 0.5 * (valid + hi);
                (unequal_shape(y_m, mid, bottom, near_end) ? valid : hi) = mid;
            }
            hi = valid;
            end = unequal_shape(y_m, hi, bottom, near_end);
        }
        if (!end || end->volume_hat < volume_hat_)
            return std::nullopt;
        // Where sphere 1 cannot follow: next to the neck (H^ beyond its range) the bridge is the
        // vanishing one, below V^; elsewhere the search must not settle (above V^).
        const auto f = [&](double phi2) {
            if (const auto s = unequal_shape(y_m, phi2, bottom, near_end))
                return s->volume_hat - volume_hat_;
            const bool vanishing =
                curvature_through(y_m, phi2, r) > curvature_through(y_m, bottom, 1.0);
            return (vanishing ? -caps : end->volume_hat) - volume_hat_;
        };
        iterations = 200;
        const auto root = boost::math::tools::toms748_solve(
            f, lo, hi, -caps - volume_hat_, end->volume_hat - volume_hat_,
            boost::math::tools::eps_tolerance<double>(53), iterations);
        const auto a = unequal_shape(y_m, root.first, bottom, near_end);
        const auto b = unequal_shape(y_m, root.second, bottom, near_end);
        if (!a || !b)
            return std::nullopt;
        return std::abs(a->volume_hat - volume_hat_) < std::abs(b->volume_hat - volume_hat_) ? a
                                                                                             : b;
    }

    // The profile integrals at the quadrature asked for (NeckProfile or TangentAngleProfile).
    template <class Profile>
    laplace_young::ProfileIntegrals integrals(const Profile& p, double a, double b) const {
        return quadrature_ == Quadrature::standard ? p.template integrate<31>(a, b, 1e-10)
                                                   : p.template integrate<61>(a, b, 1e-12);
    }

    // The barrel (sphere-sphere) of bulge radius y_e in the constant-volume family: filling
    // angles from pi/2 - theta (the contact at the unduloid's next neck, the longest barrel) up
    // to asin(y_e) (the bulge shrinks onto the contact line, volume -> minus the caps); a scan
    // brackets the first sign change of V - V^, a root search closes it.
    std::optional<LaplaceYoungBridge> barrel_member(double y_e) const {
        const double lo = 0.5 * std::numbers::pi - theta_, hi = std::asin(y_e);
        if (geometry_ != BridgeGeometry::sphere_sphere || !(hi > lo))
            return std::nullopt;
        constexpr int samples = 16;
        double a = lo;
        std::optional<LaplaceYoungBridge> sa;
        for (int i = 0; i <= samples; ++i) {
            const double phi =
                i == samples ? hi - 1e-9 * (hi - lo) : lo + (hi - lo) * (i + 1e-9) / samples;
            const auto s = shape(y_e, phi);
            if (s && sa) {
                const double fa = sa->volume_hat - volume_hat_, fb = s->volume_hat - volume_hat_;
                if ((fa > 0.0) != (fb > 0.0))
                    return volume_root(y_e, a, phi, fa, fb);
            }
            a = phi;
            sa = s;
        }
        return std::nullopt;
    }

    // The sphere-wall shape of neck y_m on one sheet whose volume is V^ at the smallest filling
    // angle in (lo, hi): a scan of `samples` filling angles crowded towards lo (where the
    // family's roots lie) brackets the first sign change of V - V^ (scan_excess), also at the
    // edge of the sheet (found by bisection) where the wall point leaves the profile, and a root
    // search closes it.
    std::optional<LaplaceYoungBridge> first_volume_root(double y_m, double lo, double hi,
                                                        WallRoot root, int samples) const {
        double a = lo;
        std::optional<double> fa;
        for (int i = 1; i <= samples; ++i) {
            const double t = static_cast<double>(i) / samples;
            double phi = lo + (hi - lo) * t * t;
            auto f = scan_excess(y_m, phi, root);
            if (f && !fa && i > 1) {
                // The sheet starts between a and phi: its first shape stands in for a.
                a = sheet_edge(y_m, phi, a, root);
                fa = scan_excess(y_m, a, root);
            }
            if (!f && fa) {
                // The sheet ends between a and phi: its last shape stands in for phi.
                phi = sheet_edge(y_m, a, phi, root);
                f = scan_excess(y_m, phi, root);
            }
            if (f && fa && (*fa > 0.0) != (*f > 0.0)) {
                const auto sa = shape(y_m, a, root), s = shape(y_m, phi, root);
                if (sa && s)
                    return volume_root(y_m, a, phi, sa->volume_hat - volume_hat_,
                                       s->volume_hat - volume_hat_, root);
            }
            a = phi;
            fa = f;
        }
        return std::nullopt;
    }

    // The filling angle next to `invalid` (no shape) that still gives a shape on the sheet, by
    // bisection from `valid`.
    double sheet_edge(double y_m, double valid, double invalid, WallRoot root) const {
        for (int k = 0; k < 40 && std::abs(invalid - valid) > 1e-13 * std::max(valid, invalid);
             ++k) {
            const double mid = 0.5 * (valid + invalid);
            (has_shape(y_m, mid, root) ? valid : invalid) = mid;
        }
        return valid;
    }

    // The shape of extremum y_m whose volume is V^, for phi in [a, b] where both ends are shapes
    // and the volume excess changes sign.
    std::optional<LaplaceYoungBridge> volume_root(double y_m, double a, double b, double fa,
                                                  double fb, WallRoot root = WallRoot::near) const {
        const auto f = [&](double phi) {
            const auto s = shape(y_m, phi, root);
            return s ? s->volume_hat - volume_hat_ : std::numeric_limits<double>::quiet_NaN();
        };
        std::uintmax_t iterations = 200;
        const auto r = boost::math::tools::toms748_solve(
            f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(53), iterations);
        const auto ra = shape(y_m, r.first, root), rb = shape(y_m, r.second, root);
        if (!ra || !rb)
            return std::nullopt;
        return std::abs(ra->volume_hat - volume_hat_) < std::abs(rb->volume_hat - volume_hat_) ? ra
                                                                                               : rb;
    }

    // Largest neck radius of the domain: sin(phi) sin(phi + theta) at phi_max().
    double neck_max() const { return 0.5 * (1.0 + std::cos(theta_)); }

    // The family member at y_m, or a sentinel (status ruptured, a gap far below any) where none
    // exists, for the searches.
    LaplaceYoungBridge family(double y_m) const {
        if (auto b = member(y_m))
            return *b;
        LaplaceYoungBridge none;
        none.gap_hat = -1e300;
        none.neck_radius_hat = y_m;
        return none;
    }

    void find_fold() {
        // Filling angle at contact of the toroidal estimate, V^ ~ (pi / 2) phi^4 (sphere-sphere),
        // to place a geometric scan of neck radii around it.
        const double phi0 = std::pow(2.0 * volume_hat_ / std::numbers::pi, 0.25);
        const int n = static_cast<int>(scan_.size());
        int best = -1;
        for (int i = 0; i < n; ++i) {
            const double y = std::min(phi0 * std::pow(10.0, -2.0 + 2.5 * i / (n - 1)),
                                      neck_max() * (1.0 - 1e-9));
            scan_[i] = family(y);
            if (scan_[i].status == BridgeStatus::bridge &&
                (best < 0 || scan_[i].gap_hat > scan_[best].gap_hat))
                best = i;
        }
        if (best < 0 || !(scan_[best].gap_hat > 0.0))
            throw outside_domain();
        const double a = scan_[best > 0 ? best - 1 : 0].neck_radius_hat;
        const double b = scan_[best < n - 1 ? best + 1 : n - 1].neck_radius_hat;
        std::uintmax_t iterations = 200;
        const auto m = boost::math::tools::brent_find_minima(
            [&](double y) { return -family(y).gap_hat; }, a, b, 52, iterations);
        fold_ = family(m.first);
        // The fold must be a smooth maximum inside the family (not where the family leaves the
        // domain), and the stable branch must reach contact (h^ = 0) without a break.
        const double dy = 1e-4 * fold_.neck_radius_hat;
        const auto below = member(fold_.neck_radius_hat - dy);
        const auto above = member(fold_.neck_radius_hat + dy);
        // A barrel at the fold (V^ = 0.1 from about 80 deg) is outside the verified domain.
        if (fold_.status != BridgeStatus::bridge || !below || !above ||
            !(below->gap_hat < fold_.gap_hat && above->gap_hat < fold_.gap_hat) ||
            fold_.neck_radius_hat > std::sin(fold_.filling_angle))
            throw outside_domain();
        const double contact = neck_with_gap_below(0.0);
        if (contact <= fold_.neck_radius_hat)
            throw outside_domain();
        for (const auto& s : scan_)
            if (s.neck_radius_hat > fold_.neck_radius_hat && s.neck_radius_hat < contact &&
                s.status != BridgeStatus::bridge)
                throw outside_domain();
    }

    invalid_parameter outside_domain() const {
        return invalid_parameter("contact_angle", theta_,
                                 "angles whose bridge family of this volume_hat the solver "
                                 "follows from contact to a fold with a neck (its domain)");
    }

    // A neck radius above the fold's whose bridge has a gap below h (the fold's neck if none).
    double neck_with_gap_below(double h) const {
        const double fold = fold_.neck_radius_hat;
        double below = fold; // the largest scanned neck of a bridge with a gap at or above h
        bool broken = false; // whether a scanned neck above `below` had no bridge
        for (const auto& s : scan_) {
            if (s.neck_radius_hat <= fold)
                continue;
            if (s.status != BridgeStatus::bridge) {
                broken = true;
                continue;
            }
            if (s.gap_hat >= h) {
                below = s.neck_radius_hat;
                broken = false;
                continue;
            }
            if (!broken)
                return s.neck_radius_hat;
            // The family breaks off between the scanned necks (in overlap, h^ < 0, near the
            // cylinder where the neck turns into a bulge): bisect for a bridge below h next to
            // the last one above it.
            double y = s.neck_radius_hat, above = y;
            for (int i = 0; i < 30; ++i) {
                const double mid = 0.5 * (below + above);
                const auto b = member(mid);
                if (b && b->gap_hat >= h)
                    below = mid;
                else {
                    above = mid;
                    if (b)
                        y = mid;
                }
            }
            return y;
        }
        double y = fold;
        for (int i = 0; i < 60; ++i) {
            y = 0.5 * (y + neck_max());
            const auto b = member(y);
            if (b && b->gap_hat < h)
                return y;
        }
        return fold;
    }

    BridgeGeometry geometry_;
    double volume_hat_, theta_;
    Quadrature quadrature_;
    double radius_ratio_ = 0.0; // R2 / R1 of unequal spheres (0: equal spheres or a wall)
    std::array<LaplaceYoungBridge, 24> scan_{};
    LaplaceYoungBridge fold_;
};

} // namespace cohesive
