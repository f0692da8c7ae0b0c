#pragma once
// What the closed-form liquid-bridge models share (rabinovich.hpp, toroidal.hpp, willett.hpp,
// willett_full.hpp): their extrapolation policy, and a constructor that checks the (V^, theta)
// the user will ask for against the model's validity box (force_model.hpp, check_in_range).
//   class Willett : public ClosedFormModel<Willett> {
//   public:
//       using ClosedFormModel::ClosedFormModel;
//       static constexpr const char* name();  static ValidityRange validity();  ...
//   };

#include <cohesive/bridge/liquid/force_model.hpp>

namespace cohesive {

template <class Model>
class ClosedFormModel {
public:
    explicit ClosedFormModel(Extrapolation extrapolation = Extrapolation::forbid)
        : extrapolation_(extrapolation) {}
    // Throws invalid_parameter when (V^, theta) lies outside Model::validity() and
    // extrapolation is forbidden.
    ClosedFormModel(double volume_hat, double contact_angle,
                    Extrapolation extrapolation = Extrapolation::forbid)
        : extrapolation_(extrapolation) {
        check_in_range(Model::validity(), volume_hat, contact_angle, extrapolation, Model::name());
    }

    Extrapolation extrapolation() const { return extrapolation_; }

private:
    Extrapolation extrapolation_;
};

} // namespace cohesive
