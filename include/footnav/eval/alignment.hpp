// Rigid alignments of an estimated trajectory onto a truth, for the error metrics.
//
// - fit_yaw_translation: the least-squares rotation about z plus translation (no scale), in
//   closed form (the 2D case of Umeyama 1991, "Least-squares estimation of transformation
//   parameters between two point patterns", with the scale fixed to 1).
// - pyshoe_heading_alignment: the single-point heading alignment that pyshoe (Wagstaff,
//   Peretroukhin, Kelly 2017/2020, University of Toronto foot-mounted dataset) applies before
//   its published Vicon error.
#pragma once

#include <cstddef>
#include <vector>

#include "footnav/core/math/vec3.hpp"

namespace footnav::eval {

/// p_dst = Rz(yaw) * p_src + translation.
struct YawTranslation {
  double yaw_rad = 0;
  core::Vec3 translation;  ///< m; z is used only by 3D residuals

  core::Vec3 apply(const core::Vec3& p) const;
};

/// Minimises sum |Rz(yaw) src_k + t - dst_k|^2 over yaw and t (3D residuals: the yaw is the
/// 2D optimum, since a rotation about z leaves z alone, and t_z is the mean z offset).
/// Pairs with a non-finite point are ignored; fewer than one valid pair gives the identity.
YawTranslation fit_yaw_translation(const std::vector<core::Vec3>& src,
                                   const std::vector<core::Vec3>& dst);

/// pyshoe's `align_plots`, exactly: rotates a copy of `estimate` (origin at its first sample)
/// about z so that its direction to sample `ind` matches the truth's direction to the same
/// sample, where `ind` is the sample before the first one at least `min_distance_m` from the
/// start (horizontally), or kPyshoeFallbackSample (clamped to the walk) when the estimate never
/// gets that far. Unrotated when either direction is undefined.
inline constexpr std::size_t kPyshoeFallbackSample = 300;
std::vector<core::Vec3> pyshoe_heading_alignment(const std::vector<core::Vec3>& estimate,
                                                 const std::vector<core::Vec3>& truth,
                                                 double min_distance_m = 0.8);

}  // namespace footnav::eval
