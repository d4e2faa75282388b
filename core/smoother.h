// The smoother of core/mesh_smooth.cpp, which runs its steps in order: the band of movable
// nodes, a cache of the frame values of the hexes around them, and the moves. Its methods are
// in core/smoother.cpp (node stars, projections, free directions, the band and its levels for
// sweeps on several threads),
// core/smoother_search.cpp (Laplacian and Newton sweeps, compass and edge searches) and
// core/smoother_patch.cpp (the patch ascent).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/hex_mesh.h"
#include "core/mesh_topology.h"
#include "core/node_constraint.h"
#include "core/node_energy.h"
#include "core/projection_surfaces.h"
#include "core/smooth_quality.h"
#include "core/surface_query.h"
#include "core/union_boundary.h"
#include "core/vec.h"

namespace hexcut {
namespace smoothing {

// A hex's quality and the values of its corner frames (see core/smooth_quality.h).
struct HexFrames {
  double quality;
  double corner[8];
  // The least value of the corner frames outside `changed` (bit k: the frame at corner k).
  double least_kept(int changed) const {
    double kept = INFINITY;
    for (int k = 0; k < 8; ++k)
      if (!(changed & (1 << k))) kept = std::min(kept, corner[k]);
    return kept;
  }
};

inline HexFrames hex_frames(const HexCorners& p) {
  HexFrames f;
  double worst = centre_quality(p);
  for (int k = 0; k < 8; ++k) {
    f.corner[k] = corner_quality(p, k);
    worst = std::min(worst, f.corner[k]);
  }
  f.quality = hex_quality_of(worst);
  return f;
}

// A smooth stand-in for the worst quality of a few hexes, so that a search does not stall
// where two hexes are equally bad: the sum over the hexes of 1/(1+q)^8 (q >= -1).
inline double hex_badness(double q) {
  const double t = 1.0 / (1.0 + q), t2 = t * t, t4 = t2 * t2;
  return t4 * t4;
}

// Whether a trial position beats the best so far in the pattern searches: it raises the worst
// hex, or (soft) leaves it no lower and cuts the badness by a thousandth.
inline bool beats(double worst, double badness, double best_worst, double best_badness, bool soft) {
  return worst > best_worst + 1e-12 ||
         (soft && worst >= best_worst && badness < best_badness * (1 - 1e-3));
}

// Whether a length can scale the steps of a search that halves them down to a fraction of
// it: zero (coincident nodes, as a buffer copy with no inward direction leaves) or infinity
// would halve forever.
inline bool is_step_scale(double length) { return length > 0 && std::isfinite(length); }

// A hex around the edge being moved by optimise_edge: only the frames that contain one of
// the edge's nodes are evaluated at a trial position (the minimum of frame values is exact,
// so the hex's quality is the one hex_frames would give, bit for bit).
struct EdgeHex {
  int32_t hex;
  HexCorners corners;
  uint8_t at_a = 0, at_b = 0;  // bit k: corner k is node a (b)
  int changed = 0;             // bit k: the frame at corner k contains a or b
  double kept = INFINITY;      // least value of the other corner frames
  double quality(const Vec3& pa, const Vec3& pb) const {
    HexCorners p = corners;
    for (int k = 0; k < 8; ++k) {
      if (at_a & (1 << k)) p[k] = pa;
      if (at_b & (1 << k)) p[k] = pb;
    }
    double worst = std::min(kept, centre_quality(p));
    for (int k = 0; k < 8; ++k)
      if (changed & (1 << k)) worst = std::min(worst, corner_quality(p, k));
    return hex_quality_of(worst);
  }
};

// What a node or edge visit changes while it tries positions: the node's hexes, the least
// values of the frames it does not enter, and the values of a trial and of the best position;
// the edge's hexes. A thread has its own: the sweeps and the edge passes visit nodes and
// edges on several threads (see Smoother::sweep).
struct Visit {
  NodeStar star;
  std::vector<double> kept;  // per hex of star: its least value of the frames kept
  std::vector<double> scratch, best_scratch;
  std::vector<EdgeHex> edge_star;  // see load_edge_star
};

class Smoother {
 public:
  // `threads`: of the Laplacian, Newton and compass sweeps and the edge searches; the result
  // is the same for any count.
  Smoother(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
           const ProjectionSurfaces& projection, const Box& box, int32_t band_layers,
           int threads = 1);

  // The movable nodes.
  const std::vector<int32_t>& nodes() const { return nodes_; }

  // Exact values for the frames that the Laplacian left at its floor.
  void refresh_frames();

  // The least quality (see core/smooth_quality.h) of the hexes around the movable nodes:
  // <= 0 where one has an inverted or degenerate frame.
  double worst_quality() const;

  // Copies the node's hexes into the visit for local_quality and node_energy, which evaluate
  // them with the node at many trial positions; sizes the visit's scratch for them.
  void load_star(Visit& visit, int32_t node);

  // Worst quality of the hexes around the node of load_star() if it stood at `p` (puts it
  // there in the visit's star); keeps in `scratch`, per hex of the node, kScratch values for
  // move(): the hex's quality, then the values of the frames at the node's corner and at its
  // three edge neighbours.
  // Stops early, returning a value below `give_up`, once a frame is worse than it (the caller
  // rejects such a position anyway). With a bound, frames certainly above it take its value.
  double local_quality(Visit& visit, const Vec3& p, double* scratch, double give_up = -INFINITY,
                       const QualityBound* bound = nullptr);

  // What local_quality would leave in `scratch` for the node where it stands: the kept values.
  void current_scratch(int32_t node, double* scratch) const;

  double current_quality(int32_t node) const;

  // Moves the node to `p`, with the frame values that local_quality left in `scratch` there.
  void move(int32_t node, const Vec3& p, const double* scratch);

  // One sweep over the nodes marked active; marks for the next sweep the neighbourhoods of the
  // nodes that moved (the rest of the band has converged and is not visited again). Each node
  // moves towards the average of its Laplacian neighbours, unless a hex would fall below both
  // the floor and where it was. Qualities are only compared with values at most the floor:
  // frames certainly above it keep the floor as their value (refresh_frames() afterwards).
  void laplacian_sweep(const QualityBound& floor, std::vector<uint8_t>& active,
                       std::vector<uint8_t>& next_active);

  // Squared length of the node's first edge: the scale for "has not moved".
  double edge_scale_squared(int32_t node) const;

  int32_t num_nodes() const { return mesh_.num_nodes(); }

  // Compass search on the node's free directions for the move that raises the worst scaled
  // Jacobian of its hexes the most. The visit's `scratch` and `best_scratch` take
  // local_quality's values of the trial position and of the best one.
  bool optimise_node(Visit& visit, int32_t node, bool soft);

  // Pattern search on joint moves of the two nodes of an edge: translated together or pulled
  // apart along each axis. The node-by-node search stalls where moving either node alone
  // lowers a hex that moving both would not. Raises the worst hex around the two nodes first,
  // then the badness of the others without lowering the worst; returns whether they moved.
  bool optimise_edge(int32_t a, int32_t b);

  // One pass of edge searches over the edges of the hexes below `target` whose nodes both
  // may move; returns how many edges moved.
  int64_t optimise_edges(double target);

  // One Newton step on the frame energy of the node within its free directions (exact
  // Hessian; over-relaxed, since node-by-node sweeps converge slowly), then a line search that
  // lengthens a step taken in full (if `lengthen`) and else backtracks. A node whose frames are all
  // valid stays valid; one with an inverted frame lowers the regularised energy, which untangles
  // it. Returns how much the energy fell (infinity while untangling; 0 when it stayed).
  double newton_node(Visit& visit, int32_t node, double over_relaxation, bool lengthen);

  // One Newton sweep over the active nodes that have a hex below `skip_quality`; a node whose
  // energy fell marks its neighbourhood for the next sweep.
  void newton_sweep(double skip_quality, double over_relaxation, bool lengthen,
                    std::vector<uint8_t>& active, std::vector<uint8_t>& next_active);

  // Moves each band node that the fitting left short of its constraint (its snap halved so
  // that no cell collapsed) as far onto it as its hexes allow: the whole way, or half, a
  // quarter or an eighth of it, as long as no hex drops below `floor` or below where it was.
  void reproject(const std::vector<int32_t>& nodes, double floor);

  // Nodes that slid across the curve where two cutters of a union meet (onto the part of
  // their surface inside the other cutter) go onto the union's boundary, where their hexes
  // stay valid; the sweeps that follow even out the hexes around them.
  void move_onto_union_boundary(const std::vector<int32_t>& nodes, const UnionBoundary& unions);

  // One pass over the poor nodes marked active; marks the neighbourhoods of the nodes that
  // moved for the next pass (a node whose hexes did not change would search in vain again).
  int64_t optimise(double target, bool soft, std::vector<uint8_t>& active,
                   std::vector<uint8_t>& next_active);

  // Joint ascent of the movable nodes within two hex layers of a poor hex. The node and edge
  // searches stall on plateaus, where each node is held by several equally poor hexes that
  // only a joint move of all of them raises. The nodes step together along the gradient of a
  // soft minimum of the frame values around them (a weighted sum that the frames near the
  // worst dominate), each projected onto its constraint, while a step raises the worst hex
  // around the moved nodes, or leaves it and cuts their badness; returns whether they moved.
  bool optimise_patch(int32_t hex);

  // One pass of patch ascents around the hexes below `target`, worst first; returns how many
  // patches moved.
  int64_t optimise_patches(double target);

  void mark_neighbourhood(int32_t node, std::vector<uint8_t>& marks) const;

 private:
  // Calls visit(v, b) for each active band node (b: its index in nodes()) in band order, and marks
  // in `next_active` the neighbourhood of each node for which it returns true; returns how
  // many did. With threads, level by level (find_levels): a node's visit reads and
  // writes only the node, its hexes and their corners, so visits that share no hex run at
  // once, and each node still comes after the band nodes before it that share a hex with
  // it: every visit sees what the plain order leaves, and the result is the same bit for bit.
  int64_t sweep(const std::vector<uint8_t>& active, std::vector<uint8_t>& next_active,
                double work_below, const std::function<bool(Visit& visit, size_t b)>& visit);

  // Levels of `count` items visited in order, item i touching the hexes that hexes_of(i, out)
  // puts in `out`: an item is one level above the items before it that touch one of its hexes.
  // offsets: per level, of items; items: the item indices, level by level.
  struct Levels {
    std::vector<int64_t> offsets, items;
  };
  Levels find_levels(
      size_t count, const std::function<void(size_t i, std::vector<int32_t>& out)>& hexes_of) const;

  bool laplacian_node(Visit& visit, size_t b, const QualityBound& floor);

  // p: the point of the node's constraint nearest x. False for a node on one patch that would
  // stop on the patch's crease, which it does not hold, and for a node on a crease that would
  // stop at the crease's end, a corner: flat against the curve nodes there, or on the corner
  // node, its hexes could be neither kept valid nor untangled.
  bool project(int32_t node, const Vec3& x, Vec3& p) const;

  // The last two projections of a node. The edge search projects each trial point of a node
  // twice (once per move of the other node); project() depends on nothing but the node and
  // the point, so a point met again, bit for bit, takes the stored result.
  struct ProjectionMemo {
    Vec3 in[2], out[2];
    bool ok[2];
    int size = 0, next = 0;
  };

  bool project(int32_t node, const Vec3& x, Vec3& p, ProjectionMemo& memo) const;

  static constexpr int kScratch = 5;  // scratch values per hex, see local_quality

  // A few directions, without allocating (free_directions is called for every node visit).
  struct Directions {
    Vec3 v[6];  // 3 plane and 3 surface normals at most
    int count = 0;
    void add(const Vec3& d) { v[count++] = d; }
    const Vec3* begin() const { return v; }
    const Vec3* end() const { return v + count; }
    int size() const { return count; }
    bool empty() const { return count == 0; }
    const Vec3& operator[](int i) const { return v[i]; }
  };

  // The hexes of a, then those of b that a lacks, each ascending.
  void load_edge_star(Visit& visit, int32_t a, int32_t b);

  bool optimise_edge(Visit& visit, int32_t a, int32_t b);

  // The weights of a soft minimum of frame values v >= reference > 0 (the worst at the start of
  // a patch ascent): (reference / v)^32, by squaring, with IEEE operations only like all that
  // decides here. e^-1.6 at 5 % above the reference, under 3e-7 beyond 1.6 times it.
  struct SoftMin {
    double reference;
    double weight(double v) const {
      double w = reference / v;
      for (int i = 0; i < 5; ++i) w *= w;
      return w;
    }
  };
  static constexpr double kSoftMinReach = 1.6;  // frames beyond this times the worst: no weight
  static constexpr int kPatchIterations = 30;

  // A node of a patch ascent: where it starts a step and its direction (the largest of a
  // patch's has unit length).
  struct PatchMove {
    int32_t node;
    Vec3 from, direction;
  };

  // The movable corners of the hex and the movable nodes of their hexes, in patch_nodes_ (and
  // their indices there in patch_index_, -1 for the other nodes).
  void gather_patch_nodes(int32_t hex);

  // Adds to patch_gradients_, at the hex's patch nodes, the soft minimum's weighted gradients
  // of the hex's frame values.
  void add_soft_gradient(int32_t hex, const SoftMin& soft);

  // The ascent directions of the patch nodes, the soft minimum's gradient over the hexes below
  // `cutoff` (the others' weights are negligible) within each node's free directions, in
  // patch_moves_; false where none is left.
  bool patch_directions(const SoftMin& soft, double cutoff);

  // Steps of the patch moves from `longest` down to `shortest` (the largest move of a node);
  // takes the first that beats where they stand.
  bool patch_line_search(double longest, double shortest);

  // Whether the hexes of the patch moves, where the mesh has them now, beat `worst` and
  // `badness`; their frames in patch_frames_.
  bool patch_trial_beats(double worst, double badness);

  double hex_edge_length(int32_t hex) const;

  // Per band node, its hex-edge neighbours that share every constraint of the node: surface
  // neighbours for a surface node, curve neighbours for a curve node, all for a free node;
  // none where the Laplacian must not move it.
  void find_laplacian_neighbours();

  // Movable nodes within `layers` hex layers of the surface nodes, ascending.
  std::vector<int32_t> band(int32_t layers) const;

  void ensure_scratch(std::vector<double>& scratch, int32_t node) const;

  double mean_edge_length(int32_t node) const;

  // Orthonormal directions in which the node may move (tangent to its surfaces and planes).
  Directions free_directions(int32_t node, const Vec3& p) const;

  HexMesh& mesh_;
  std::vector<NodeConstraint>& constraints_;
  const ProjectionSurfaces& projection_;
  const std::vector<SurfaceQuery>& surfaces_;  // the patches
  Box box_;
  std::vector<int32_t> nodes_;
  std::vector<uint8_t> movable_;  // per node: whether it is a band node
  NodeHexes node_hexes_;          // of the band nodes and the surface nodes only
  std::vector<int32_t> laplacian_offsets_, laplacian_neighbours_;  // per band node, see above
  std::vector<int32_t> slot_;  // per hex: its HexFrames, or -1 away from the band
  std::vector<HexFrames> frames_;
  int threads_;
  std::vector<Visit> visits_;  // one per thread; the first for the steps that are not sweeps
  Levels band_levels_;         // of the band's nodes (with threads)
  std::vector<std::vector<uint8_t>> thread_marks_;      // next_active of the other threads
  std::vector<int64_t> active_offsets_, active_nodes_;  // of a sweep: its active band levels
  std::vector<float> last_step_;  // per node: the compass step of its last improvement
  // The patch ascent's nodes, moves, the hexes of the moved nodes and their trial frames.
  std::vector<int32_t> patch_nodes_;
  std::vector<int32_t> patch_index_;   // per node: its index in patch_nodes_, or -1
  std::vector<Vec3> patch_gradients_;  // per patch node
  std::vector<PatchMove> patch_moves_;
  std::vector<int32_t> patch_hexes_;  // the hexes of the gradient, then of the moved nodes
  std::vector<HexFrames> patch_frames_;
};

}  // namespace smoothing
}  // namespace hexcut
