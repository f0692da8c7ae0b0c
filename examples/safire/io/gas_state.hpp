#pragma once
// The gas half of a `safire run` or `safire umf` checkpoint: <dir>/gas_checkpoint.state beside
// the engine's checkpoint.state, of the same step (FluidizedBed::save: the gas fields, the
// pressure record and the time averages' sums). The two are committed together
// (checkpoint_files.hpp); the gas file's step is the engine's step count, so a pair from two
// different moments is never continued.

#include "checkpoint_files.hpp"
#include "state_io.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace safire::gas {

namespace detail {
// Format 03 adds the time averages' sums (gas/time_averages.hpp); 02 added state_io.hpp's step
// and checksummed trailer.
constexpr char gas_state_magic[8] = {'S', 'A', 'F', 'G', 'A', 'S', '0', '3'};
} // namespace detail

// The gas's file of a checkpoint, as a restart looks for it.
inline CheckpointPart gas_checkpoint(std::filesystem::path file) {
    return {std::move(file), "safire gas checkpoint", &detail::gas_state_magic};
}

// The gas's file of the checkpoint of the bed's present step.
template <class Bed>
CheckpointImage gas_state_image(const Bed& bed, std::filesystem::path file) {
    auto image = safire::detail::state_image(detail::gas_state_magic, bed.engine().steps(),
                                             [&](safire::detail::StateWriter& w) {
                                                 const std::int32_t dimension = Bed::Dim;
                                                 w(dimension);
                                                 bed.save(w);
                                             });
    return {std::move(file), std::move(image)};
}

// Loads the gas of a checkpoint into a bed whose engine was loaded from the same checkpoint.
template <class Bed>
void load_gas_state(Bed& bed, const std::filesystem::path& file) {
    const auto state =
        safire::detail::read_verified(file, detail::gas_state_magic, "safire gas checkpoint",
                                      "restart from a checkpoint this version "
                                      "wrote");
    if (state.step != bed.engine().steps())
        throw run_error(file.string() + ": the gas of step " + std::to_string(state.step) +
                        ", the particles' checkpoint is of step " +
                        std::to_string(bed.engine().steps()));
    safire::detail::read_payload(state, file, [&](safire::detail::StateReader& r) {
        std::int32_t dimension = 0;
        r(dimension);
        if (dimension != Bed::Dim || !bed.load(r))
            throw run_error(file.string() + ": a gas of another grid than the scene's");
    });
}

} // namespace safire::gas
