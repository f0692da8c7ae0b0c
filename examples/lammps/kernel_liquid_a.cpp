// Liquid bridges: share 0 of the registry's models (kernel_impl.hpp, liquid_kernel_files).

#include "kernel_impl.hpp"

namespace cohesive::lammps {

std::unique_ptr<Kernel> make_liquid_kernel_a(const LawSpec& s) {
    return make_liquid_kernel<0>(s);
}

} // namespace cohesive::lammps
