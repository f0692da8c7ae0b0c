// The exact solver's domain, measured: for each contact angle (0 to 90 deg in 2.5 deg steps)
// and geometry, how many of 65 log-spaced V^ in [1e-5, 0.1] the constructor refuses.
//   bench_bridge_domain      (about 40 s of CPU; prints one line per angle with refusals)
#include <cohesive/bridge/liquid/laplace_young.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

int main() {
    using cohesive::BridgeGeometry;
    for (const auto g : {BridgeGeometry::sphere_sphere, BridgeGeometry::sphere_wall}) {
        double first_refused = -1.0;
        for (int it = 0; it <= 36; ++it) {
            const double theta_deg = 2.5 * it;
            int refused = 0;
            double example = 0.0;
            for (int iv = 0; iv <= 64; ++iv) {
                const double v = 1e-5 * std::pow(1e4, iv / 64.0);
                try {
                    const cohesive::LaplaceYoungSolver s(g, v, theta_deg * std::numbers::pi / 180);
                } catch (const cohesive::invalid_parameter&) {
                    ++refused;
                    example = v;
                }
            }
            if (refused > 0) {
                std::printf("%s theta = %.1f deg: %d of 65 refused (e.g. V^ = %g)\n",
                            cohesive::to_string(g), theta_deg, refused, example);
                if (first_refused < 0.0)
                    first_refused = theta_deg;
            }
        }
        std::printf("%s: every V^ in [1e-5, 0.1] solved below theta = %.1f deg\n",
                    cohesive::to_string(g), first_refused);
    }
}
