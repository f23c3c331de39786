/// @file
/// Virtual C-arm: an isocentric cone-beam geometry (paper section IV.C: the user rotates the
/// C-arm with the Meta Quest controller to get anatomical planar views).
///
/// Frames. World {W}: the frame the scene is given in (for the Robossis scene {W} = {F}); the patient's
/// long axis is z_W (the orbital axis), y_W points up / anterior (toward the detector in the AP view) and
/// x_W = y_W x z_W. C-arm frame {C}: origin at the rotation centre c = isocenter + translation, z_C the
/// central ray (source -> detector), x_C / y_C the detector's u / v axes. The image is what a camera at
/// the source looking along z_C sees with u to the right and v down.
///
/// Rotations. R_WC = Rx(angular) Rz(orbital) R0, with R0 = [x_C y_C z_C] = [-x_W, z_W, y_W] (the AP view:
/// source below the table, beam along +y_W, hip end of a femur along -z_W at the top of the image).
/// Orbital = rotation of the C in its track, about z_W: +90 deg is the lateral view (beam along -x_W).
/// Angular = rotation of the whole C about the horizontal arm axis x_W (cranio-caudal tilt); it carries
/// the orbital axis with it.
///
/// Projection. Source s = c - SOD z_C, detector plane at distance SID from the source. For a point p,
/// p_C = R_WC^T (p - c), depth = p_C.z + SOD (distance from the source along the central ray), and
///   u = N/2 + SID p_C.x / (depth pitch),  v = N/2 + SID p_C.y / (depth pitch),  pitch = detector_size / N.
/// (0, 0) is the outer corner of the first pixel, pixel (row i, column j) has its centre at
/// (u, v) = (j + 0.5, i + 0.5); the rotation centre projects to (N/2, N/2). A point at the isocenter is
/// magnified by SID / SOD on the detector.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "robossis/core/check.hpp"
#include "robossis/core/types.hpp"
#include "robossis/imaging/imaging_limits.hpp"
#include "robossis/imaging/xray_primitives.hpp"

namespace robossis {

/// Standard views.
enum class CArmView {
  kAp,       ///< anterior-posterior: orbital = angular = 0 (beam along +y_W)
  kLateral,  ///< orbital = +90 deg, angular = 0 (beam along -x_W, source on the +x_W side)
};

/// Pixel coordinates and depth of a projected point. ok() is the status: false for a point on or behind the
/// source plane (depth <= 0) or whose coordinates overflow; then u and v are NaN (never Inf).
template <class S>
struct ProjectionT {
  S u = S(0);      ///< [pixels], along x_C; NaN unless ok()
  S v = S(0);      ///< [pixels], along y_C; NaN unless ok()
  S depth = S(0);  ///< distance from the source along the central ray [m]; <= 0: behind the source
  [[nodiscard]] bool in_front() const noexcept { return depth > S(0); }
  /// In front of the source, with finite depth and image coordinates.
  [[nodiscard]] bool ok() const noexcept {
    return in_front() && std::isfinite(depth) && std::isfinite(u) && std::isfinite(v);
  }
};

/// Geometry of a typical mobile C-arm, the CArm defaults: source-to-detector distance (SID) [m], ...
inline constexpr double kDefaultSourceToDetector = 1.0;
/// ... source-to-isocenter distance (SOD) [m] (magnification SID / SOD = 1.67), ...
inline constexpr double kDefaultSourceToIsocenter = 0.6;
/// ... square detector side [m] ...
inline constexpr double kDefaultDetectorSize = 0.3;
/// ... and its pixels per side.
inline constexpr int kDefaultDetectorPixels = 512;

template <class S>
class CArmT {
 public:
  /// Defaults of a typical mobile C-arm: SID 1.0 m, SOD 0.6 m (magnification 1.67), 0.3 m square
  /// detector, 512 x 512 pixels. Throws InvalidArgument naming the value unless SOD < SID, the three lengths
  /// lie in [kMinImagingSize, kMaxImagingLength], 1 <= pixels <= 16384 and each isocenter coordinate lies
  /// within +-kMaxImagingLength (imaging_limits.hpp).
  explicit CArmT(S source_to_detector = S(kDefaultSourceToDetector),
                 S source_to_isocenter = S(kDefaultSourceToIsocenter), S detector_size = S(kDefaultDetectorSize),
                 int pixels = kDefaultDetectorPixels, const Vector3<S>& isocenter = Vector3<S>::Zero())
      : sid_(source_to_detector), sod_(source_to_isocenter), size_(detector_size), pixels_(pixels) {
    ROBOSSIS_THROW_UNLESS(imaging_size_in_range(double(sid_)),
                          "C-arm source_to_detector = " << sid_ << " m; expected " << kMinImagingSize << " to "
                                                        << kMaxImagingLength << " m");
    ROBOSSIS_THROW_UNLESS(imaging_size_in_range(double(sod_)) && sod_ < sid_,
                          "C-arm source_to_isocenter = " << sod_ << " m; expected " << kMinImagingSize
                                                         << " m <= SOD < source_to_detector = " << sid_ << " m");
    ROBOSSIS_THROW_UNLESS(imaging_size_in_range(double(size_)), "C-arm detector_size = " << size_ << " m; expected "
                                                                                         << kMinImagingSize << " to "
                                                                                         << kMaxImagingLength << " m");
    ROBOSSIS_THROW_UNLESS(pixels_ >= 1 && pixels_ <= 16384, "C-arm pixels = " << pixels_ << "; expected 1..16384");
    set_isocenter(isocenter);
    update();
  }

  /// Orbital and angular angles [rad]; throws InvalidArgument if not finite (no range limit here; the
  /// controller jog applies the mechanical limits and says so).
  void set_angles(S orbital, S angular) {
    ROBOSSIS_THROW_UNLESS(std::isfinite(orbital) && std::isfinite(angular), "C-arm angles (orbital, angular) = ("
                                                                                << orbital << ", " << angular
                                                                                << ") rad; expected finite values");
    orbital_ = orbital;
    angular_ = angular;
    update();
  }
  void set_view(CArmView view) { set_angles(view == CArmView::kLateral ? S(EIGEN_PI / 2) : S(0), S(0)); }
  /// "ap" or "lateral" (Python: `carm.set_view("ap")`); anything else throws InvalidArgument.
  void set_view(const std::string& name) {
    if (name == "ap" || name == "AP") return set_view(CArmView::kAp);
    if (name == "lateral" || name == "LAT" || name == "lat") return set_view(CArmView::kLateral);
    ROBOSSIS_THROW_UNLESS(false, "C-arm view \"" << name << "\"; expected \"ap\" or \"lateral\"");
  }
  /// World point the C-arm rotates about at zero translation [m].
  void set_isocenter(const Vector3<S>& p) {
    ROBOSSIS_THROW_UNLESS(imaging_position_in_range(p), "C-arm isocenter = [" << p.transpose()
                                                                              << "] m; expected each within +-"
                                                                              << kMaxImagingLength << " m");
    isocenter_ = p;
  }
  /// Translation of the whole C-arm in {W} [m]: the rotation centre becomes isocenter + translation.
  void set_translation(const Vector3<S>& t) {
    ROBOSSIS_THROW_UNLESS(imaging_position_in_range(t), "C-arm translation = [" << t.transpose()
                                                                                << "] m; expected each within +-"
                                                                                << kMaxImagingLength << " m");
    translation_ = t;
  }

  [[nodiscard]] S source_to_detector() const noexcept { return sid_; }
  [[nodiscard]] S source_to_isocenter() const noexcept { return sod_; }
  [[nodiscard]] S detector_size() const noexcept { return size_; }
  [[nodiscard]] int pixels() const noexcept { return pixels_; }
  [[nodiscard]] S orbital() const noexcept { return orbital_; }
  [[nodiscard]] S angular() const noexcept { return angular_; }
  [[nodiscard]] const Vector3<S>& isocenter() const noexcept { return isocenter_; }
  [[nodiscard]] const Vector3<S>& translation() const noexcept { return translation_; }
  /// Detector pixel size [m].
  [[nodiscard]] S pixel_pitch() const noexcept { return size_ / S(pixels_); }
  /// SID / SOD.
  [[nodiscard]] S magnification() const noexcept { return sid_ / sod_; }
  /// c = isocenter + translation.
  [[nodiscard]] Vector3<S> rotation_center() const noexcept { return isocenter_ + translation_; }
  /// R_WC (columns x_C, y_C, z_C in {W}).
  [[nodiscard]] const Matrix3<S>& rotation() const noexcept { return R_WC_; }
  /// Central-ray direction z_C in {W}.
  [[nodiscard]] Vector3<S> beam_direction() const noexcept { return R_WC_.col(2); }
  [[nodiscard]] Vector3<S> source_position() const noexcept { return rotation_center() - sod_ * R_WC_.col(2); }
  [[nodiscard]] Vector3<S> detector_center() const noexcept { return rotation_center() + (sid_ - sod_) * R_WC_.col(2); }

  /// Project a world point (noexcept). Status in ProjectionT::ok(): a point on or behind the source plane,
  /// or one whose depth or image coordinates overflow, gives u = v = NaN (never Inf) and a depth that is
  /// finite whenever p_W - rotation_center() is.
  [[nodiscard]] ProjectionT<S> project(const Vector3<S>& p_W) const noexcept {
    const Vector3<S> p = R_WC_.transpose() * (p_W - rotation_center());
    ProjectionT<S> r;
    r.depth = p.z() + sod_;
    const S k = sid_ / (r.depth * pixel_pitch());
    r.u = S(pixels_) / S(2) + k * p.x();
    r.v = S(pixels_) / S(2) + k * p.y();
    if (!r.ok()) r.u = r.v = std::numeric_limits<S>::quiet_NaN();
    return r;
  }

  /// World point on the detector at pixel coordinates (u, v).
  [[nodiscard]] Vector3<S> detector_point(S u, S v) const noexcept {
    const S h = S(pixels_) / S(2);
    const Vector3<S> p_C((u - h) * pixel_pitch(), (v - h) * pixel_pitch(), sid_ - sod_);
    return rotation_center() + R_WC_ * p_C;
  }
  /// Ray from the source to the detector point (u, v): t = 0 at the source, t = 1 on the detector.
  [[nodiscard]] RayT<S> pixel_ray(S u, S v) const noexcept {
    RayT<S> r;
    r.origin = source_position();
    r.direction = detector_point(u, v) - r.origin;
    r.t_max = S(1);
    return r;
  }

  /// R0 = [x_C y_C z_C] at zero angles, in {W} (see the file comment).
  [[nodiscard]] static Matrix3<S> zero_rotation() noexcept {
    Matrix3<S> R0;
    R0 << S(-1), S(0), S(0), S(0), S(0), S(1), S(0), S(1), S(0);
    return R0;
  }

 private:
  void update() noexcept {
    R_WC_ = (Eigen::AngleAxis<S>(angular_, Vector3<S>::UnitX()) * Eigen::AngleAxis<S>(orbital_, Vector3<S>::UnitZ()))
                .toRotationMatrix() *
            zero_rotation();
  }

  S sid_, sod_, size_;
  int pixels_;
  S orbital_ = S(0), angular_ = S(0);
  Vector3<S> isocenter_ = Vector3<S>::Zero();
  Vector3<S> translation_ = Vector3<S>::Zero();
  Matrix3<S> R_WC_ = Matrix3<S>::Identity();
};

using CArm = CArmT<double>;
using Projection = ProjectionT<double>;

}  // namespace robossis
