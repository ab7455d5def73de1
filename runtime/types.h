// Eigen type aliases shared by the runtime headers.
#ifndef TLTL_RUNTIME_TYPES_H_
#define TLTL_RUNTIME_TYPES_H_

#include <Eigen/Core>

namespace tltl::rt {

/// A dense row-major matrix: row t is contiguous, as generated kernels expect.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// A read-only view of a vector (a VectorXd, a Map, or a contiguous row).
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
/// A writable view of a vector.
using VectorRef = Eigen::Ref<Eigen::VectorXd>;

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_TYPES_H_
