// cohesive-calc bridge: the static liquid-bridge force of one model at one gap, or its force
// curve, in the thesis' dimensionless variables (Mikami 1998, 2.2): V^ = V / R^3, h^ = h / R,
// F^ = F / (pi R gamma); with a point, the bridge's rupture gap and the work it does from
// contact to rupture, W^ = W / (pi R^2 gamma) (rupture_work.hpp).

#include "command.hpp"
#include "liquid_models.hpp"

#include <cohesive/bridge/liquid/laplace_young.hpp>
#include <cohesive/bridge/liquid/rupture_work.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cohesive;

// One model at fixed geometry, V^ and theta: force, filling angle (NaN: not given by this
// model), rupture gap.
struct Bridge {
    std::function<double(double)> force_hat, filling_angle;
    double rupture_gap_hat;
};

// Throws invalid_parameter where the model may not be used at (V^, theta) in geometry g.
template <class M>
void check_use(const M& m, BridgeGeometry g, double v, double theta) {
    if constexpr (GeometryCheckedForceModel<M>)
        m.check(g, v, theta);
    else if constexpr (requires { M::validity(g); })
        check_in_range(M::validity(g), v, theta, m.extrapolation(), m.name());
    else
        check_in_range(m, v, theta);
}

// The model's bridge at (g, V^, theta), refused where the model may not be used.
template <class M>
Bridge bridge_of(const M& m, BridgeGeometry g, double v, double theta) {
    check_use(m, g, v, theta);
    std::function<double(double)> filling_angle = [](double) {
        return std::numeric_limits<double>::quiet_NaN();
    };
    if constexpr (requires { m.filling_angle(g, v, theta, 0.0); })
        filling_angle = [=](double h) {
            return m.filling_angle(g, v, theta, h);
        };
    return {[=](double h) { return m.force_hat(g, v, theta, h); }, filling_angle,
            m.rupture_gap_hat(g, v, theta)};
}

// The exact model solves at every call: here the bridge is solved once.
Bridge bridge_of(const LaplaceYoungModel&, BridgeGeometry g, double v, double theta) {
    const LaplaceYoungSolver s(g, v, theta);
    return {[s](double h) { return s.at_gap(h).force_hat; },
            [s](double h) { return s.at_gap(h).filling_angle; }, s.rupture_gap_hat()};
}

std::string run_bridge(const std::vector<std::string>& args) {
    const cohesive_examples::Options opt(
        args, {"model", "geometry", "volume-hat", "angle", "gap-hat", "curve"},
        {"json", "allow-extrapolation"});
    const std::vector<std::string> models = cohesive_examples::liquid_model_names();
    const std::string model =
        opt.choice("model", std::set<std::string>(models.begin(), models.end()), "exact");
    const BridgeGeometry g =
        opt.choice("geometry", {"sphere-sphere", "sphere-wall"}, "sphere-sphere") == "sphere-wall"
            ? BridgeGeometry::sphere_wall
            : BridgeGeometry::sphere_sphere;
    const double v = opt.number("volume-hat");
    const double theta = opt.number("angle", 0.0) * std::numbers::pi / 180.0;
    const Extrapolation e =
        opt.flag("allow-extrapolation") ? Extrapolation::allow : Extrapolation::forbid;
    const Bridge b = cohesive_examples::with_liquid_model(
        model, [&](const auto& m) { return bridge_of(m.make(e), g, v, theta); });

    if (opt.has("curve")) {
        if (opt.has("gap-hat"))
            throw cohesive_examples::usage_error(
                "--curve takes no --gap-hat (it runs from 0 to h_c)");
        const double n = opt.number("curve");
        if (!(n >= 2 && n <= 1e6 && n == std::floor(n)))
            throw cohesive_examples::usage_error("option --curve: '" + opt.text("curve", "") +
                                                 "' is not a whole number of rows in [2, 1e6]");
        std::ostringstream o;
        o.precision(10);
        o << "gap_hat,force_hat\n";
        for (int k = 0; k < static_cast<int>(n); ++k) {
            const double h = b.rupture_gap_hat * k / (n - 1);
            o << h << "," << b.force_hat(h) << "\n";
        }
        return o.str();
    }
    const double h = opt.number("gap-hat");
    const bool ruptured = h >= b.rupture_gap_hat;
    cohesive_examples::Report r;
    r.add("force_hat", ruptured ? 0.0 : b.force_hat(h));
    r.add("rupture_gap_hat", b.rupture_gap_hat);
    r.add("rupture_work_hat", rupture_work_hat(b.force_hat, b.rupture_gap_hat));
    r.add("filling_angle", ruptured ? std::numeric_limits<double>::quiet_NaN() : b.filling_angle(h),
          "rad");
    r.add_bool("ruptured", ruptured);
    return r.str(opt.flag("json"));
}

const bool registered = cohesive_examples::register_command(
    "bridge", {"static liquid-bridge force F/(pi R gamma) of a model (exact, table, mikami, ...)",
               run_bridge});

} // namespace
