#pragma once
// The certifier of a fit (private to approx/): a proven upper bound on the two-sided Hausdorff
// distance between a cubic and a chain of one or two records. The proof is in docs/approx.md
// ("Why the bound holds"); certifier.cpp names its steps.
//
// It exists twice, from one template: in double arithmetic (the filter the greedy searches
// with; fast, not a proof because of rounding) and in certified interval arithmetic on the exact
// data (the proof every emitted piece passes).
#include <arcsweep/approx/approximate.hpp>
#include <arcsweep/approx/geometry.hpp>
#include <arcsweep/kernel/interval.hpp>

namespace arcsweep::approx::detail {

/// The filter: a bound <= target in double arithmetic (rounding not accounted), or +infinity.
/// Rejects cheaply where a sampled distance already exceeds the target.
double certify_fast(const Cubic& q, const CurveRecord* chain, int count, double target, ApproxStats* stats);

/// The proof: a bound <= target, or +infinity. Every quantity is an interval enclosure of the
/// exact value for the double data (the cubic's control points, the records' points), the arcs'
/// circles are the records' own (circumcentre of their three points, enclosed), and the chain's
/// two records need not share a tangent exactly at their joint (docs/approx.md, "Rounding").
double certify_exact(const Cubic& q, const CurveRecord* chain, int count, double target, ApproxStats* stats);

/// The proof of a chain for the piece b[t0, t1] of an input cubic, fitted to q (its double
/// stand-in: the rounded sub-curve with the joints as its ends): Hausdorff(b[t0, t1], chain) <=
/// Hausdorff(b[t0, t1], q) + Hausdorff(q, chain), the first bounded by restriction_deviation, the
/// second by certify_exact to the rest of the tolerance. The proven sum (<= tolerance), or
/// +infinity.
double prove_piece(const Cubic& b, double t0, double t1, const Cubic& q, const CurveRecord* chain, int count,
                   double tolerance, ApproxStats* stats);

/// An upper bound on sup_t |B(t0 + t (t1 - t0)) - q(t)|, t in [0, 1]: how far the cubic q (double
/// control points, e.g. a rounded sub-curve with its end points replaced by joints) is from the
/// exact restriction of b to [t0, t1] (enclosed by blossoming in interval arithmetic; the
/// difference of two cubics is bounded by the largest difference of their control points).
double restriction_deviation(const Cubic& b, double t0, double t1, const Cubic& q);

/// The proof for conic arcs (docs/approx.md, "Arcs, circles and ellipses"): the input is the
/// arc of x = M u + c, u on the unit circle, from the radial projection of the chain's first
/// point through `sweep` radians (signed; 2 pi for a full circle) to that of its last. Pieces
/// are added in order, end to end; finish() gives a proven bound on the two-sided Hausdorff
/// distance between the arc and their union, or +infinity where a condition of the proof fails.
/// The argument: in unit space (u = M^-1 (x - c)) every piece stays within rho of the unit
/// circle and turns monotonically about the origin by less than pi; then every point has its
/// radial projection on the arc and every ray of the arc meets the chain, so the distance is
/// <= max rho there, and <= |M| max rho in the plane.
class ConicProof {
 public:
  ConicProof(const Affine& m, Point centre, double sweep);
  /// A chord p -> q.
  void add_segment(Point p, Point q);
  /// A circular arc record (only where M is a multiple of a rotation: the circle stays a circle).
  void add_arc(const ArcRecord& a);
  /// A cubic (its control points mapped to unit space), halved until its deviation is proven
  /// below `goal` (plane units); where the deviation at a halving point already exceeds the goal
  /// the proof fails (the caller uses shorter pieces); at the depth limit the larger bound stands.
  void add_cubic(const Cubic& c, double goal);
  double finish() const;

 private:
  /// u = M^-1 (p - c), enclosed.
  void to_unit(Point p, Interval& ux, Interval& uy) const;
  /// One piece's turn about the origin from u0 to u1 (unit space), known to be in (0, pi) in
  /// the direction of the sweep; false if that cannot be shown.
  bool turn(const Interval& x0, const Interval& y0, const Interval& x1, const Interval& y1);

  bool ok_ = true;
  Interval inv_[4];   // M^-1 = (a b; c d) as in geometry.hpp's Affine
  Interval c_[2];     // the conic's centre
  double m_[4] = {1, 0, 0, 1};
  Point centre_;
  double stretch_ = 0;  // upper bound of |M|, the largest singular value
  double sweep_ = 0;
  double turned_ = 0;   // sum of the pieces' turns (approximate; compared with the sweep)
  double rho_ = 0;      // largest proven radial deviation in unit space
  double sign_ = 1;     // +1: counterclockwise in unit space
};

/// An upper bound on |a - b|.
double distance_up(Point a, Point b);

}  // namespace arcsweep::approx::detail
