// The constraint kinds, in one list. A new kind is a header under
// physics/kernel/ (record, check, links, project) and one entry here.
#pragma once

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <vector>

#include "physics/kernel/angle_range.h"
#include "physics/kernel/bounds.h"
#include "physics/kernel/centre_goal.h"
#include "physics/kernel/custom.h"
#include "physics/kernel/distance.h"
#include "physics/kernel/grab.h"
#include "physics/kernel/hinge.h"
#include "physics/kernel/homing.h"
#include "physics/kernel/pivot.h"
#include "physics/kernel/point_goal.h"
#include "physics/kernel/scalar_goal.h"
#include "physics/kernel/scalar_range.h"
#include "physics/kernel/shape_match.h"
#include "physics/kernel/telekinesis.h"

namespace fandeck {

template <class... C>
struct KindList {
  static constexpr std::size_t size = sizeof...(C);
  using Stores = std::tuple<std::vector<C>...>;  // one contiguous array per kind
};

using Kinds = KindList<Distance, Pivot, AngleRange, Bounds, PointGoal, CentreGoal, ShapeMatch,
                       ScalarGoal, ScalarRange, Grab, Telekinesis, Custom, Hinge, Homing>;

namespace detail {
template <class C, class... K>
constexpr ConstraintKind index_of(KindList<K...>) {
  ConstraintKind i = 0;
  const bool found = ((std::is_same_v<C, K> ? true : (++i, false)) || ...);
  return found ? i : ConstraintKind(255);
}
}  // namespace detail

// The kind of a record type (its place in the list).
template <class C>
constexpr ConstraintKind kind_of() {
  constexpr ConstraintKind k = detail::index_of<C>(Kinds{});
  static_assert(k != 255, "not a constraint kind listed in physics/kinds.h");
  return k;
}

// Optional parts of a kind.
template <class C>
void prepare_record(C& c) {
  if constexpr (requires { prepare(c); }) prepare(c);
}
// The nodes a projection may change (default: every node it links); the
// solve order keeps records that share a written node in creation order.
template <class C, class V>
void writes_of(const C& c, const Extent& e, V&& v) {
  if constexpr (requires { writes(c, e, v); }) writes(c, e, v);
  else links(c, e, v);
}
template <class C>
constexpr bool once_per_substep() {
  if constexpr (requires { C::kOncePerSubstep; }) return C::kOncePerSubstep;
  return false;
}

}  // namespace fandeck
