#pragma once
// CGAL as the oracle (tests) and the peer (benchmarks): the arrangement of the same records built by
// CGAL's Arrangement_with_history_2 over Arr_circle_segment_traits_2 with the exact kernel Epeck.
// No CGAL type appears here, so only cgal_oracle.cpp pays CGAL's compile time.
#include <cstddef>
#include <optional>
#include <vector>

#include <arcsweep/kernel/fill_rule.hpp>
#include <arcsweep/kernel/point.hpp>

namespace cgal_oracle {

struct Result {
  std::size_t vertices = 0, edges = 0, faces = 0;
  bool closed = false;                 ///< curve ends pair up at every vertex
  std::optional<double> area_evenodd;  ///< filled areas, when closed
  std::optional<double> area_nonzero;
  double build_seconds = 0;            ///< aggregated insertion only
};

/// Skips the same degenerate records arcsweep skips. With areas = false only the build runs (for
/// benchmarks).
Result arrange(const std::vector<arcsweep::CurveRecord>& records, bool areas = true);

/// The areas of two operands and of their union, intersection, difference (a - b) and symmetric
/// difference, by CGAL's General_polygon_set_2 over Gps_circle_segment_traits_2 (Epeck). An operand
/// is the union of its rings; each ring is one simple closed curve (its records in order, either
/// orientation), as CGAL requires. Areas in doubles from the exact result's curves.
struct BooleanAreas {
  double a = 0, b = 0, union_ = 0, intersection = 0, difference = 0, symmetric_difference = 0;
};
BooleanAreas boolean_areas(const std::vector<std::vector<arcsweep::CurveRecord>>& a,
                           const std::vector<std::vector<arcsweep::CurveRecord>>& b);

/// A bounded face of the arrangement of two operands' curves: its winding numbers under A's curves
/// and under B's, and its area (from CGAL's exact curves, in doubles, as arrange() sums them).
struct WindingFace {
  int a = 0, b = 0;
  double area = 0;
};
/// Both operands' records (any closed curves: self-crossing, overlapping, touching) arranged
/// together by CGAL (arrange()'s arrangement, degenerate records skipped alike), every edge
/// crossed by A's and by B's originating curves counted apart, the faces walked from the unbounded
/// one carrying both windings. nullopt when an operand's curves are not closed.
std::optional<std::vector<WindingFace>> winding_faces(const std::vector<arcsweep::CurveRecord>& a,
                                                      const std::vector<arcsweep::CurveRecord>& b);
/// The areas of A and B, each under its own rule, and of their combinations: the sums of the
/// faces' areas where the rules hold (one arrangement serves every pair of rules).
BooleanAreas boolean_areas_by_winding(const std::vector<WindingFace>& faces, arcsweep::FillRule rule_a, arcsweep::FillRule rule_b);
std::optional<BooleanAreas> boolean_areas_by_winding(const std::vector<arcsweep::CurveRecord>& a, arcsweep::FillRule rule_a,
                                                     const std::vector<arcsweep::CurveRecord>& b, arcsweep::FillRule rule_b);

/// The union of simple rings (as boolean_areas takes them) by General_polygon_set_2's aggregated
/// join (one call over all of them), for the benchmark: its area, and the seconds the join took
/// (the rings' conversion to CGAL's curves not included).
double union_area(const std::vector<std::vector<arcsweep::CurveRecord>>& rings, double* seconds);

/// One operation of two operands by General_polygon_set_2, for the benchmark. Each operand is
/// simple rings that do not overlap one another (a valid polygon set), made into a set first by an
/// aggregated join (not timed); op 0 union, 1 intersection, 2 difference (a - b), 3 symmetric
/// difference, on a copy of A's set. Returns the result's area; *seconds is the operation alone.
double operation_area(const std::vector<std::vector<arcsweep::CurveRecord>>& a,
                      const std::vector<std::vector<arcsweep::CurveRecord>>& b, int op, double* seconds);

}  // namespace cgal_oracle
