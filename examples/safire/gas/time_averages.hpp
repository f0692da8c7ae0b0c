#pragma once
// Time averages per gas cell from a given time on ([gas.averages], docs/scenes.md): the mean
// voidage, the solid-weighted mean particle velocity and the granular temperature about that
// mean, the fields CFD-DEM codes average (MFiX, CFDEM, Lethe). A sample is one gas step's cell
// fields (coupling.hpp: each particle split among the cells as the voidage splits it,
// voidage.hpp), taken every `every` gas steps from time `from` on. Over the samples b of a cell,
// with eps_b its voidage, W_b its solid volume, u_b its solid-weighted mean particle velocity and
// Q_b = sum_l w_l |v_l - u_b|^2 over its particle shares l (= Dim W_b T_b, Mikami 1998, Eq. 3.22):
//   mean voidage          sum_b eps_b / n,
//   mean velocity         u = sum_b W_b u_b / sum_b W_b,
//   granular temperature  T = sum_b sum_l w_l |v_l - u|^2 / (Dim sum_b W_b),
// the kinetic-theory T = <|C|^2> / 3 of the peculiar velocity C = v - u (Gidaspow 1994,
// Multiphase Flow and Fluidization) taken about the time-averaged u, per velocity
// component: / 2 in a 2D bed, whose particles move in the plane. It holds the spread within each
// sample and the sample means' own fluctuation about u. The sums are kept as a running weighted
// mean and sum of squared deviations, each sample merged in as a group (West 1979, CACM 22:532;
// Chan, Golub & LeVeque 1979, the pairwise update), so no large squares cancel. Cell by cell,
// sample by sample: the same bits for any thread count, and across a checkpoint.

#include "../dem/errors.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace safire::gas {

struct AverageSettings {
    bool enabled = false;
    double from = 0.0; // simulated time of the first sample (s)
    int every = 1;     // gas steps between samples
};

template <int Dim>
class TimeAverages {
public:
    TimeAverages(AverageSettings settings, std::size_t cells) : settings_(settings) {
        if (!settings_.enabled)
            return;
        voidage_sum_.assign(cells, 0.0);
        weight_.assign(cells, 0.0);
        squares_.assign(cells, 0.0);
        for (auto& m : mean_)
            m.assign(cells, 0.0);
    }

    // Offers the gas step that began at time t (s) with the cell fields of `c` (a GasCoupling
    // after prepare()): sampled from `from` on (less `slack`, for the rounding of summed
    // steps), every `every`-th step.
    template <class Coupling>
    void offer(double t, double slack, const Coupling& c) {
        if (!settings_.enabled || t < settings_.from - slack || offered_++ % settings_.every != 0)
            return;
        ++samples_;
        const auto& eps = c.voidage();
        const auto& w = c.solid_volume();
        const auto& temperature = c.granular_temperature();
        for (std::size_t k = 0; k < weight_.size(); ++k) {
            voidage_sum_[k] += eps[k];
            if (!(w[k] > 0.0))
                continue;
            const double total = weight_[k] + w[k], share = w[k] / total;
            double d2 = 0.0;
            for (int a = 0; a < Dim; ++a) {
                const double d = c.mean_particle_velocity(a, k) - mean_[a][k];
                mean_[a][k] += d * share;
                d2 += d * d;
            }
            squares_[k] += Dim * temperature[k] * w[k] + d2 * weight_[k] * share;
            weight_[k] = total;
        }
    }

    std::int64_t samples() const { return samples_; }
    // Per cell; the velocity and temperature are 0 where no sample held a particle.
    double voidage(std::size_t k) const { return voidage_sum_[k] / static_cast<double>(samples_); }
    double velocity(int axis, std::size_t k) const { return mean_[axis][k]; }
    double granular_temperature(std::size_t k) const {
        return weight_[k] > 0.0 ? squares_[k] / (Dim * weight_[k]) : 0.0;
    }
    // sum_b W_b (m^3): the weight of the cell's velocity and temperature.
    double solid_volume(std::size_t k) const { return weight_[k]; }

    // For a checkpoint: the settings too, so that a restart under other settings is refused.
    template <class Archive>
    void save(Archive& a) const {
        const std::int32_t enabled = settings_.enabled, every = settings_.every;
        a(enabled, settings_.from, every, offered_, samples_, voidage_sum_, weight_, squares_);
        for (const auto& m : mean_)
            a(m);
    }
    template <class Archive>
    void load(Archive& a) {
        std::int32_t enabled = 0, every = 0;
        AverageSettings stored;
        a(enabled, stored.from, every);
        stored.enabled = enabled != 0;
        stored.every = every;
        if (stored.enabled != settings_.enabled ||
            (stored.enabled && (stored.from != settings_.from || stored.every != settings_.every)))
            throw run_error("the checkpoint's gas.averages are " + describe(stored) +
                            ", the scene's " + describe(settings_) +
                            ": restart with the averages the run began with");
        const std::size_t cells = weight_.size();
        a(offered_, samples_, voidage_sum_, weight_, squares_);
        bool fits =
            voidage_sum_.size() == cells && weight_.size() == cells && squares_.size() == cells;
        for (auto& m : mean_) {
            a(m);
            fits = fits && m.size() == cells;
        }
        if (!fits)
            throw run_error("corrupt state file (time averages of another cell count than the "
                            "grid's " +
                            std::to_string(cells) + ")");
    }

private:
    static std::string describe(const AverageSettings& s) {
        return s.enabled ? "from " + std::to_string(s.from) + " s every " +
                               std::to_string(s.every) + " gas steps"
                         : "off";
    }

    AverageSettings settings_;
    std::int64_t offered_ = 0, samples_ = 0;
    std::vector<double> voidage_sum_, weight_, squares_;
    std::array<std::vector<double>, Dim> mean_;
};

} // namespace safire::gas
