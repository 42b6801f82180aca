#pragma once
// Strong index types of the arrangement (flat vectors, no pointers).
#include <cstdint>
#include <limits>

namespace arcsweep {

/// The index that names nothing: an invalid Id's, and "none" in the library's own index arrays.
inline constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

template <class Tag>
struct Id {
  static constexpr std::uint32_t kInvalid = kNoIndex;
  std::uint32_t index = kInvalid;
  constexpr Id() = default;
  constexpr explicit Id(std::uint32_t i) : index(i) {}
  constexpr bool valid() const { return index != kInvalid; }
  friend constexpr bool operator==(Id a, Id b) { return a.index == b.index; }
  friend constexpr bool operator!=(Id a, Id b) { return a.index != b.index; }
  friend constexpr bool operator<(Id a, Id b) { return a.index < b.index; }
};

using VertexId = Id<struct VertexTag>;
using HalfedgeId = Id<struct HalfedgeTag>;
using EdgeId = Id<struct EdgeTag>;
using FaceId = Id<struct FaceTag>;

}  // namespace arcsweep
