/// @file
/// Batch inverse kinematics over N poses (docs/robossis_kinematics.md §4 row by row); equal to calling ik() per
/// pose. Layouts match numpy: positions (N, 3) row-major, rotations (N, 3, 3) seen as (N, 9) row-major
/// (row k = R_k in row-major order). The Ref-output overload is noexcept and does not allocate; the
/// returning overload allocates its outputs (the one Python binds: `model.ik_batch(positions, rotations)`
/// -> (ok, lengths, angles)).
#pragma once

#include <cstddef>

#include "robossis/core/pose.hpp"
#include "robossis/core/types.hpp"
#include "robossis/robot/ik.hpp"
#include "robossis/robot/model.hpp"

namespace robossis {

/// N x 9 row-major block: the layout of a numpy (N, 3, 3) array of rotations.
template <class S>
using MatrixX9R = Eigen::Matrix<S, Eigen::Dynamic, 9, Eigen::RowMajor>;
using VectorXb = Eigen::Matrix<bool, Eigen::Dynamic, 1>;

enum class BatchStatus : std::uint8_t {
  kOk,            ///< every row processed (per-row success is in `ok`)
  kSizeMismatch,  ///< the inputs/outputs do not all have the same number of rows; nothing written
};

/// Per-pose results into caller storage: results[k] = ik(model, poses[k]). No heap.
template <class S>
inline void ik_batch(const RobossisModelT<S>& model, const PoseT<S>* poses, std::size_t n,
                     IkResultT<S>* results) noexcept {
  for (std::size_t k = 0; k < n; ++k) ik(model, poses[k].position, poses[k].rotation, results[k]);
}

/// Matrix form into preallocated outputs (every argument has N rows). No heap.
template <class S>
inline BatchStatus ik_batch(const RobossisModelT<S>& model, const Eigen::Ref<const MatrixX3R<NonDeduced<S>>>& positions,
                            const Eigen::Ref<const MatrixX9R<NonDeduced<S>>>& rotations, Eigen::Ref<VectorXb> ok,
                            Eigen::Ref<MatrixX3R<NonDeduced<S>>> lengths, Eigen::Ref<MatrixX3R<NonDeduced<S>>> angles,
                            Eigen::Ref<MatrixX3R<NonDeduced<S>>> passive_angles) noexcept {
  const Eigen::Index n = positions.rows();
  if (rotations.rows() != n || ok.rows() != n || lengths.rows() != n || angles.rows() != n ||
      passive_angles.rows() != n)
    return BatchStatus::kSizeMismatch;
  IkResultT<S> r;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Vector3<S> P = positions.row(k).transpose();
    Matrix3<S> R;
    R << rotations(k, 0), rotations(k, 1), rotations(k, 2), rotations(k, 3), rotations(k, 4), rotations(k, 5),
        rotations(k, 6), rotations(k, 7), rotations(k, 8);
    ik(model, P, R, r);
    ok[k] = r.ok();
    lengths.row(k) = r.lengths.transpose();
    angles.row(k) = r.angles.transpose();
    passive_angles.row(k) = r.passive_angles.transpose();
  }
  return BatchStatus::kOk;
}

template <class S>
struct IkBatchResultT {
  VectorXb ok;
  MatrixX3R<S> lengths;
  MatrixX3R<S> angles;
  MatrixX3R<S> passive_angles;
};

/// Allocating twin. Throws InvalidArgument if positions and rotations have different row counts.
template <class S>
[[nodiscard]] IkBatchResultT<S> ik_batch(const RobossisModelT<S>& model,
                                         const Eigen::Ref<const MatrixX3R<NonDeduced<S>>>& positions,
                                         const Eigen::Ref<const MatrixX9R<NonDeduced<S>>>& rotations) {
  ROBOSSIS_THROW_UNLESS(positions.rows() == rotations.rows(), "ik_batch: positions has "
                                                                  << positions.rows() << " rows but rotations has "
                                                                  << rotations.rows() << "; expected the same N");
  const Eigen::Index n = positions.rows();
  IkBatchResultT<S> out{VectorXb(n), MatrixX3R<S>(n, 3), MatrixX3R<S>(n, 3), MatrixX3R<S>(n, 3)};
  (void)ik_batch(model, positions, rotations, out.ok, out.lengths, out.angles, out.passive_angles);
  return out;
}

using IkBatchResult = IkBatchResultT<double>;

}  // namespace robossis
