#pragma once
// Whether two engines hold the same bed to the bit: positions, velocities, spins, contact forces
// and the particles' ids (the order they were renumbered in).

#include <cstring>

namespace safire_test {

template <class E>
bool same_bits(const E& a, const E& b) {
    const auto same = [](auto x, auto y) {
        return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size_bytes()) == 0;
    };
    return same(a.positions(), b.positions()) && same(a.velocities(), b.velocities()) &&
           same(a.spins(), b.spins()) && same(a.contact_forces(), b.contact_forces()) &&
           same(a.ids(), b.ids());
}

} // namespace safire_test
