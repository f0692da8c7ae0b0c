// make_kernel: picks the factory of spec's model (kernel_impl.hpp).

#include "kernel_impl.hpp"

#include <stdexcept>

namespace cohesive::lammps {

std::unique_ptr<Kernel> make_kernel(const LawSpec& s) {
    // ContactLaw composes both, but SolidBridge::update takes the whole interaction's normal
    // force for its necks' load: a bridge's pull on a pressed contact would break every young
    // neck (docs/lammps.md, "Not done").
    if (s.wet && s.solid)
        throw std::invalid_argument("a law takes a liquid or a solid bridge, not both");
    if (!s.wet)
        return make_dry_kernel(s);
    for (const auto make : {make_liquid_kernel_a, make_liquid_kernel_b, make_liquid_kernel_c})
        if (auto kernel = make(s))
            return kernel;
    throw cohesive_examples::unknown_liquid_model(s.model);
}

} // namespace cohesive::lammps
