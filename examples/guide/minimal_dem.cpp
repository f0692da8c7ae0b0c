// A minimal DEM loop with cohesive (docs/guide.md shows this file): a row of five wet glass
// beads, touching and bridged, falls 1 mm onto a plane and comes to rest on it. It checks the
// rest state against statics: the beads press on the plane with their weight plus their wall
// bridges' pull, sum k delta = sum (m g + F_wall), every bridge holds, no liquid is lost and
// the energy books close. Exit code 0 if all of that holds.
#include <cohesive/bridge/liquid/liquid_bridge.hpp>
#include <cohesive/bridge/liquid/willett.hpp>
#include <cohesive/core/material.hpp>
#include <cohesive/elastic/linear_spring_dashpot.hpp>
#include <cohesive/friction/coulomb.hpp>
#include <cohesive/law/contact_law.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

using namespace cohesive;
using Law = ContactLaw<LinearSpringDashpot, Coulomb, LiquidBridge<Willett>>;
using History = Law::History<3>;
constexpr std::size_t bridge_part = 2; // LiquidBridge is the law's third part

struct Bead {
    Vec<3> x, v = Vec<3>::Zero(), force = Vec<3>::Zero();
    Spin<3> w = Spin<3>::Zero(), torque = Spin<3>::Zero();
};

int main() {
    const int n = 5;
    const double r = 0.5e-3, m = sphere_mass(r, 2650.0), inertia = 0.4 * m * r * r; // SI units
    const double g = 9.81, k = 800.0, volume_hat = 1e-2;
    const Law law{
        LinearSpringDashpot{k, 0.9}, Coulomb{0.3},
        LiquidBridge<Willett>{Willett{}, {.surface_tension = 0.0728, .volume_hat = volume_hat}}};
    const Wall<3> floor{Vec<3>::Zero(), Vec<3>::UnitZ()};

    // Each film holds 12 half-bridge drops (a 3D packing); a bridge takes one from each side.
    LiquidFilms films(n, LiquidFilms::quantum_for(half_bridge_volume(r, volume_hat)));
    std::vector<Bead> beads(n);
    for (int i = 0; i < n; ++i) {
        films.fill_half_bridges(i, r, volume_hat, half_bridges_3d);
        beads[i].x = Vec<3>{i * 2.0 * r * (1.0 - 1e-6), 0.0, r + 1e-3}; // touching neighbors
    }
    // A contact slot per pair (i < j) and per bead-wall contact. A slot is listed while its gap
    // is below the law's reach (a neighbor list without skin, rebuilt every step) and keeps its
    // history only while listed.
    struct Slot {
        History history{};
        bool listed = false;
    };
    std::vector<Slot> pairs(n * n), walls(n);
    const double reach = law.reach(r, r);
    const double wall_reach = law.reach(r, std::numeric_limits<double>::infinity());
    // 1/50 of a pair's contact (m* = m/2, R* = r/2; the speed matters to Hertz only): the
    // default 1/5 is stable, but semi-implicit Euler is first order and closes the energy books
    // to 7 % of the dissipated energy there, to 0.4 % here.
    const double dt = law.stable_time_step(0.5 * m, 0.5 * r, 1.0, 0.02);

    double e0 = 0.0, dissipated = 0.0, stored = 0.0;
    for (const Bead& b : beads)
        e0 += m * g * b.x.z();
    // One contact's step: bridge life first, then the forces (zero when out of reach).
    const auto evaluate = [&](const Contact<3>& c, Slot& s, std::size_t i, std::size_t j,
                              double slot_reach) {
        Interaction<3> f;
        if (c.gap >= slot_reach && !s.listed)
            return f;
        law.update(c, s.history, films, i, j); // forms a bridge on touching, ruptures past h_c
        f = law.interact(c, s.history, dt);    // forces, torques, this step's energy
        stored += f.stored_energy;
        dissipated += f.dissipated_energy;
        s.listed = c.gap < slot_reach; // leaving the list: update() has ruptured its bridge
        if (!s.listed)
            s.history = History{};
        return f;
    };
    const auto body = [&](int i) {
        return Body<3>{beads[i].x, beads[i].v, beads[i].w, r, m};
    };
    for (long step = 0; step * dt < 0.1; ++step) {
        for (Bead& b : beads) {
            b.force = Vec<3>{0.0, 0.0, -m * g};
            b.torque.setZero();
        }
        stored = 0.0;
        for (int i = 0; i < n; ++i) {
            for (int j = i + 1; j < n; ++j) {
                const auto f =
                    evaluate(sphere_sphere<3>(body(i), body(j)), pairs[i * n + j], i, j, reach);
                beads[i].force += f.force; // j gets the exact reaction
                beads[j].force -= f.force;
                beads[i].torque += f.torque_i;
                beads[j].torque += f.torque_j;
            }
            const auto f = evaluate(sphere_wall<3>(body(i), floor), walls[i], i,
                                    LiquidFilms::no_particle, wall_reach);
            beads[i].force += f.force;
            beads[i].torque += f.torque_i;
        }
        for (Bead& b : beads) { // semi-implicit Euler
            b.v += b.force / m * dt;
            b.x += b.v * dt;
            b.w += b.torque / inertia * dt;
        }
    }

    // At rest on the plane: sum k delta = sum (m g + F_wall), F_wall a wall bridge's pull at
    // contact. Each bead's own share is statically indeterminate: the bridged neighbors carry
    // some of it in shear, so each overlap is only near (m g + F_wall) / k.
    bool ok = true;
    double energy = stored + dissipated, load = 0.0, expected_load = 0.0;
    for (int i = 0; i < n; ++i) {
        const Bead& b = beads[i];
        const Contact<3> c = sphere_wall<3>(body(i), floor);
        const double pull =
            law.part<bridge_part>().pull(c, std::get<bridge_part>(walls[i].history.parts));
        const double expected = (m * g + pull) / k;
        std::printf("bead %d: overlap %.4e m, (m g + F_wall)/k = %.4e m (m g/k = %.4e m)\n", i,
                    c.overlap(), expected, m * g / k);
        ok = ok && std::abs(c.overlap() - expected) < 0.25 * expected && b.v.norm() < 1e-6;
        load += k * c.overlap();
        expected_load += m * g + pull;
        energy += 0.5 * m * b.v.squaredNorm() + 0.5 * inertia * b.w.squaredNorm() + m * g * b.x.z();
    }
    // Every bead hangs on the plane and on its neighbors by a bridge; no liquid was lost.
    int bridges = 0;
    LiquidFilms::Units held = 0;
    for (const std::vector<Slot>* slots : {&pairs, &walls})
        for (const Slot& s : *slots) {
            const auto& bridge = std::get<bridge_part>(s.history.parts);
            bridges += bridge.bridged();
            held += LiquidBridge<Willett>::held_units(bridge);
        }
    std::printf("bridges: %d (wall and neighbor: %d)\n", bridges, 2 * n - 1);
    ok = ok && bridges == 2 * n - 1 && films.total_units() + held == films.assigned_units();
    std::printf("load on the plane: %.6e N, sum (m g + F_wall) = %.6e N\n", load, expected_load);
    ok = ok && std::abs(load - expected_load) < 1e-6 * expected_load;
    // Energy books: kinetic + potential + stored + dissipated is the initial energy.
    const double drift = std::abs(energy - e0) / dissipated;
    std::printf("energy: %.4e J dissipated, balance error %.2e of it\n", dissipated, drift);
    ok = ok && drift < 3e-2;
    std::printf("%s\n", ok ? "at rest as statics says" : "FAILED");
    return ok ? 0 : 1;
}
