#pragma once
// Boolean operations and overlay on regions bounded by segments and arcs (docs/boolean.md).
//
// A Region is the set of points whose winding number, counted over its closed curves, its fill
// rule fills. The operands' curves are arranged together once (the exact sweep: no operand is
// ever noded or repaired first, and self-crossing, overlapping or touching curves are fine); each
// face then knows its winding number under every operand, so any combination of the operands is
// a set of faces, exactly. Results are exact (vertices are the arrangement's exact points; areas
// the exact value rounded to the nearest double) and their boundaries are written as the cycles
// of region.hpp: outer boundaries counterclockwise, holes clockwise, none crossing or overlapping
// another.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <arcsweep/arrangement/arrangement.hpp>
#include <arcsweep/arrangement/region.hpp>
#include <arcsweep/kernel/curves_io.hpp>
#include <arcsweep/kernel/error.hpp>
#include <arcsweep/kernel/fill_rule.hpp>

namespace arcsweep {

/// Closed curves (segments, three-point arcs, circles) and the rule that says which winding
/// numbers are inside.
struct Region {
  std::vector<CurveRecord> curves;
  FillRule rule = FillRule::NonZero;
  std::string name{};  ///< what errors call it (empty: "operand i", i its index among the operands)
  std::string file{};  ///< where it came from, for its errors' `file` (may be empty)
};

enum class BooleanOp { Union, Intersection, Difference, Xor };
/// "union", "intersection", "difference", "xor".
const char* to_string(BooleanOp op);
/// Whether a point in a (in_a) and in b (in_b) is in a op b.
constexpr bool holds(BooleanOp op, bool in_a, bool in_b) {
  switch (op) {
    case BooleanOp::Union: return in_a || in_b;
    case BooleanOp::Intersection: return in_a && in_b;
    case BooleanOp::Difference: return in_a && !in_b;
    case BooleanOp::Xor: return in_a != in_b;
  }
  return false;
}

/// The arrangement of several regions' curves, and each face's winding number under each of them
/// (kept sparsely: a face lists only the operands whose winding is not 0 there, so a map of
/// thousands of parcels costs a few entries a face).
class Overlay {
 public:
  Arrangement arrangement;
  std::vector<FillRule> rules;  ///< one per operand

  std::size_t operands() const { return rules.size(); }
  /// Face f's winding number under operand i's curves.
  int winding_of(FaceId f, std::size_t i) const;
  /// Whether face f lies in operand i's region (never for the unbounded face).
  bool inside(FaceId f, std::size_t i) const { return f.index != 0 && is_filled(rules[i], winding_of(f, i)); }
  /// The operands whose region holds face f, by index, ascending (an overlay's labels, for
  /// joining attributes).
  std::vector<std::uint32_t> covering(FaceId f) const;
  /// Whether some operand holds face f (covering(f) is not empty), without making the list.
  bool covered(FaceId f) const;

 private:
  friend struct OverlayBuilder;  // (boolean.cpp)
  std::vector<std::uint32_t> begin_;                    // per face, into windings_ (and one past)
  std::vector<std::pair<std::uint32_t, int>> windings_;  // (operand, winding), by operand
};

/// Arranges the regions' curves together. An Error when a region's curves are not closed (the
/// message names the operand and where its curve ends do not pair up) or a record is bad (as
/// build_arrangement). Empty regions are fine: they cover nothing.
Result<Overlay> overlay(const std::vector<Region>& regions, const ArrangementOptions& options = {});

/// A piece of an overlay (GIS "union" / "identity"): the faces held by one set of operands, merged
/// (adjacent faces of one set are one piece), its boundary (region.hpp's cycles) and exact area.
struct OverlayPiece {
  std::vector<std::uint32_t> covering;  ///< the operands that hold it, by index, ascending (never empty)
  std::vector<RegionCycle> boundary;
  double area = 0;  ///< the exact area rounded to the nearest double
};
/// The overlay cut into its pieces, one per distinct set of covering operands, in the order of
/// their first faces. Every face some operand holds is in exactly one piece.
std::vector<OverlayPiece> overlay_pieces(const Overlay& o);

/// A combination of an overlay's operands: the faces selected, their boundary and exact area.
struct BooleanResult {
  Overlay overlay;
  std::vector<char> selected;         ///< per face of overlay.arrangement
  std::vector<RegionCycle> boundary;  ///< region.hpp's cycles (the region on their left)
  double area = 0;  ///< the exact area rounded to the nearest double (+-infinity beyond the largest)
};

/// Where a point lies against a region, decided exactly: on the boundary only when it lies on a
/// boundary curve exactly (nothing is "near"), inside or outside otherwise.
enum class Containment { Outside, Inside, Boundary };
/// "outside", "inside", "boundary".
const char* to_string(Containment c);
/// Where p lies against operand i's region of an overlay. Each query reads every edge once (no
/// index is kept: for many queries on a large overlay, this is O(edges) each). An Error
/// (Kind::Value) when p is not finite or i is not an operand.
Result<Containment> containment(const Overlay& o, std::size_t i, Point p);
/// Where p lies against a boolean result (its selected faces). A point on an edge inside the
/// result (both sides selected) is inside. An Error (Kind::Value) when p is not finite.
Result<Containment> containment(const BooleanResult& r, Point p);
/// Where p lies against a region, its curves arranged for this query (overlay() of it alone, with
/// its errors).
Result<Containment> containment(const Region& r, Point p, const ArrangementOptions& options = {});

/// a op b, each operand under its own fill rule.
Result<BooleanResult> boolean(const Region& a, const Region& b, BooleanOp op, const ArrangementOptions& options = {});
/// The union of many regions at once (GIS "dissolve"): one sweep of all their curves, or, where the
/// regions overlap deeply (their boxes lie three or more deep on average), unions of runs of nearby
/// regions united pairwise, each step sweeping only the two boundaries (docs/boolean.md). The same
/// exact region either way; after dividing, the result's overlay is the last step's, whose two
/// operands are the halves.
Result<BooleanResult> unite(const std::vector<Region>& regions, const ArrangementOptions& options = {});
/// Any combination: the faces where `keep` (given whether each operand holds the face) is true.
Result<BooleanResult> combine(const std::vector<Region>& regions, const std::function<bool(const std::vector<bool>&)>& keep,
                              const ArrangementOptions& options = {});

}  // namespace arcsweep
