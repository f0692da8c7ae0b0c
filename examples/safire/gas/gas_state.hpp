#pragma once
// The gas half of a `safire run` checkpoint: <dir>/gas_checkpoint.state beside the engine's
// checkpoint.state, written after it at the same gas step (FluidizedBed::save: the gas fields
// and the pressure record). Each file is written atomically; the gas file names the engine's
// step count, so a pair from two different moments (a run stopped between the two writes) is
// refused rather than continued.

#include "../state_io.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace safire::gas {

namespace detail {
constexpr char gas_state_magic[8] = {'S', 'A', 'F', 'G', 'A', 'S', '0', '1'};
} // namespace detail

template <class Bed>
void save_gas_state(const Bed& bed, const std::filesystem::path& file) {
    safire::detail::write_state_file(file, detail::gas_state_magic,
                                     [&](safire::detail::StateWriter& w) {
                                         const std::int64_t steps = bed.engine().steps();
                                         const std::int32_t dimension = Bed::Dim;
                                         w(steps, dimension);
                                         bed.save(w);
                                     });
}

// Loads the gas of a checkpoint into a bed whose engine was loaded from the same checkpoint.
template <class Bed>
void load_gas_state(Bed& bed, const std::filesystem::path& file) {
    safire::detail::read_state_file(
        file, detail::gas_state_magic, "safire gas checkpoint",
        "restart from a checkpoint this version wrote", [&](safire::detail::StateReader& r) {
            std::int64_t steps = 0;
            std::int32_t dimension = 0;
            r(steps, dimension);
            if (steps != bed.engine().steps())
                throw run_error(file.string() + ": the gas of step " + std::to_string(steps) +
                                ", the particles' checkpoint is of step " +
                                std::to_string(bed.engine().steps()) +
                                " (the run stopped between the two files)");
            if (dimension != Bed::Dim || !bed.load(r))
                throw run_error(file.string() + ": a gas of another grid than the scene's");
        });
}

} // namespace safire::gas
