/// @file
/// NonDeduced<T>: makes a function parameter a non-deduced context, so that a template such as
/// `ik(model, position, rotation)` deduces the scalar S from the model alone, and the other arguments accept
/// Eigen expressions (`Vector3d::Constant(x)`, `a * b`) and plain double literals.
#pragma once

namespace robossis {

namespace detail {
template <class T>
struct TypeIdentity {
  using type = T;
};
}  // namespace detail

template <class T>
using NonDeduced = typename detail::TypeIdentity<T>::type;

}  // namespace robossis
