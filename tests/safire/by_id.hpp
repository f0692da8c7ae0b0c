#pragma once
// Per-particle values indexed by the particles' ids: renumbering moves a particle's index, not
// its id, so runs renumbered differently are compared through this.

#include <cstddef>
#include <vector>

namespace safire_test {

template <class E, class T>
std::vector<T> by_id(const E& e, const std::vector<T>& by_index) {
    std::vector<T> out(by_index.size());
    for (std::size_t p = 0; p < by_index.size(); ++p)
        out[e.ids()[p]] = by_index[p];
    return out;
}

} // namespace safire_test
