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

// After the step's force pass: the contacts' stored energy now and what they dissipated in it
// (the slots dropped at the rebuild included). The first tracked step sets the start.
template <int Dim, class Law>
void Engine<Dim, Law>::book_step_energy() {
    SlotEnergy sum;
    for (const auto* slots : {&pair_energy_, &wall_energy_})
        for (const SlotEnergy& e : *slots) {
            sum.stored += e.stored;
            sum.dissipated += e.dissipated;
        }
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
