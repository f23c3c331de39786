/// @file
/// Non-deduced parameter types for the sigma.7 free functions: they deduce the scalar S from the model
/// argument only, so Eigen expressions (`Vector3d::Constant(x)`, `a * b`) and plain double literals can be
/// passed directly.
#pragma once

#include "robossis/core/types.hpp"

namespace robossis {

namespace sigma7_detail {
template <class T> struct Identity { using type = T; };
}  // namespace sigma7_detail

template <class S> using ScalarIn = typename sigma7_detail::Identity<S>::type;
template <class S> using Vector3In = Vector3<ScalarIn<S>>;
template <class S> using Matrix3In = Matrix3<ScalarIn<S>>;

}  // namespace robossis
