#pragma once
// Engine<Dim, Law> (engine.hpp): the energy balance of the tracked steps (energy_balance.hpp).
// The sums run serially in slot and particle order, so the balance, like the run, is the same
// for any thread count.

#include "engine.hpp"

namespace safire {

template <int Dim, class Law>
double Engine<Dim, Law>::potential_energy() const {
    double e = 0.0;
    for (std::size_t p = 0; p < size(); ++p)
        e -= m_[p] * config_.gravity.dot(x_[p]);
    return e;
}

// After the step's move: each particle moved dt v_half under an external force held over the
// step, exactly the work of that force in the scheme.
template <int Dim, class Law>
void Engine<Dim, Law>::book_external_work(double dt) {
    if (baseline_due_)
        return;
    double w = 0.0;
    for (std::size_t p = 0; p < size(); ++p)
        w += external_[p].dot(v_[p]);
    balance_.external_work += dt * w;
}

// Right after the force pass (the velocities it saw): each slot's interaction again, from the
// history it started the step with, for its stored and dissipated energy; summed in slot order.
template <int Dim, class Law>
void Engine<Dim, Law>::book_slot_energies() {
    const double dt = config_.step;
    const auto energy = [](const auto& out) {
        return SlotEnergy{out.stored_energy, out.dissipated_energy};
    };
    const std::int64_t pairs = pair_key_.size(), walls = wall_key_.size();
    pair_energy_.resize(pair_key_.size());
    wall_energy_.resize(wall_key_.size());
#pragma omp parallel if (parallel())
    {
#pragma omp for schedule(static) nowait
        for (std::int64_t k = 0; k < pairs; ++k) {
            History h = pair_before_[k];
            pair_energy_[k] = energy(particle_law_.interact(pair_contact(k), h, dt));
        }
#pragma omp for schedule(static)
        for (std::int64_t k = 0; k < walls; ++k) {
            History h = wall_before_[k];
            wall_energy_[k] = energy(wall_law_.interact(wall_contact(k), h, dt));
        }
    }
    step_energy_ = SlotEnergy{};
    for (const auto* slots : {&pair_energy_, &wall_energy_})
        for (const SlotEnergy& e : *slots) {
            step_energy_.stored += e.stored;
            step_energy_.dissipated += e.dissipated;
        }
}

// At the step's end: the contacts' stored energy now and what they dissipated in the step (the
// slots dropped at the rebuild included). The first tracked step sets the start.
template <int Dim, class Law>
void Engine<Dim, Law>::book_step_energy() {
    const SlotEnergy sum = step_energy_;
    balance_.stored = sum.stored;
    if (baseline_due_) {
        balance_ = EnergyBalance{};
        balance_.kinetic_at_start = kinetic_energy();
        balance_.potential_at_start = potential_energy();
        balance_.stored_at_start = balance_.stored = sum.stored;
        baseline_due_ = false;
    } else {
        balance_.dissipated += sum.dissipated + dropped_dissipated_;
        ++balance_.steps;
    }
    dropped_dissipated_ = 0.0;
}

template <int Dim, class Law>
EnergyBalance Engine<Dim, Law>::energy_balance() const {
    EnergyBalance b = balance_;
    if (tracking_ && !baseline_due_) {
        b.kinetic = kinetic_energy();
        b.potential = potential_energy();
    }
    return b;
}

} // namespace safire
