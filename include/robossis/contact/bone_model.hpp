/// @file
/// The fractured femur as two sets of oriented boxes (paper section V.B, Fig. 4): the proximal fragment
/// fixed in the base frame {F}, the distal fragment fixed in the moving-ring frame {M} of Robossis.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "robossis/contact/obb.hpp"
#include "robossis/core/check.hpp"
#include "robossis/core/pose.hpp"

namespace robossis {

/// Bone fragments as boxes. Any number of boxes per fragment (the paper uses 2 + 2). Built at load time
/// (allocates); the contact computation reads it without allocating.
template <class S>
struct BoneModelT {
  std::vector<ObbT<S>> proximal_F;  ///< proximal fragment, boxes expressed in the base frame {F}
  std::vector<ObbT<S>> distal_M;    ///< distal fragment, boxes expressed in the moving-ring frame {M}

  /// Validated construction: every box is checked (ObbT::checked) and each fragment needs >= 1 box.
  [[nodiscard]] static BoneModelT checked(std::vector<ObbT<S>> proximal_F, std::vector<ObbT<S>> distal_M) {
    ROBOSSIS_THROW_UNLESS(!proximal_F.empty(), "bone model: the proximal fragment has 0 boxes; expected >= 1");
    ROBOSSIS_THROW_UNLESS(!distal_M.empty(), "bone model: the distal fragment has 0 boxes; expected >= 1");
    for (std::size_t i = 0; i < proximal_F.size(); ++i) {
      const auto& b = proximal_F[i];
      (void)ObbT<S>::checked(b.center, b.rotation, b.half_extents, "proximal box " + std::to_string(i));
    }
    for (std::size_t i = 0; i < distal_M.size(); ++i) {
      const auto& b = distal_M[i];
      (void)ObbT<S>::checked(b.center, b.rotation, b.half_extents, "distal box " + std::to_string(i));
    }
    return {std::move(proximal_F), std::move(distal_M)};
  }

  [[nodiscard]] std::size_t pair_count() const noexcept { return proximal_F.size() * distal_M.size(); }

  /// Default adult femur with a transverse mid-shaft fracture, for the default Robossis home pose
  /// X_FM = (0, 0, 0.250 m), R = I. Femur axis along z of {F}; hip toward -z, knee toward +z.
  /// Sizes are assumptions typical of an adult femur (about 460 mm long, shaft about 28 mm across), not
  /// measured data:
  ///   proximal shaft     z_F in [-0.050, 0.150] m, 28 x 28 mm
  ///   proximal segment   z_F in [-0.110, -0.050] m, 70 x 50 mm (trochanteric region and neck)
  ///   distal shaft       z_F in [ 0.155, 0.305] m, 28 x 28 mm  (a 5 mm fracture gap at home)
  ///   distal segment     z_F in [ 0.305, 0.350] m, 80 x 60 mm (condyles)
  /// The distal boxes are stored in {M}, i.e. shifted by -0.250 m in z.
  [[nodiscard]] static BoneModelT default_femur() {
    const Matrix3<S> I = Matrix3<S>::Identity();
    std::vector<ObbT<S>> proximal{{Vector3<S>(S(0), S(0), S(0.050)), I, Vector3<S>(S(0.014), S(0.014), S(0.100))},
                                  {Vector3<S>(S(0), S(0), S(-0.080)), I, Vector3<S>(S(0.035), S(0.025), S(0.030))}};
    std::vector<ObbT<S>> distal{{Vector3<S>(S(0), S(0), S(-0.020)), I, Vector3<S>(S(0.014), S(0.014), S(0.075))},
                                {Vector3<S>(S(0), S(0), S(0.0775)), I, Vector3<S>(S(0.040), S(0.030), S(0.0225))}};
    return {std::move(proximal), std::move(distal)};
  }
};

using BoneModel = BoneModelT<double>;

}  // namespace robossis
