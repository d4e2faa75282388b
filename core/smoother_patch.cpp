// The smoother's patch ascent: joint moves of the nodes around a poor hex (see
// core/smoother.h).
#include "core/smoother.h"

namespace hexcut {
namespace smoothing {

bool Smoother::optimise_patch(int32_t hex) {
  gather_patch_nodes(hex);
  double worst = INFINITY;
  for (int32_t n : patch_nodes_) worst = std::min(worst, current_quality(n));
  if (!(worst > 0)) return false;
  const SoftMin soft{worst};
  const double cutoff = kSoftMinReach * worst;
  const double length = hex_edge_length(hex);
  if (!is_step_scale(length)) return false;
  bool moved = false;
  for (int iteration = 0; iteration < kPatchIterations; ++iteration) {
    if (!patch_directions(soft, cutoff)) break;
    if (!patch_line_search(0.1 * length, 0.002 * length)) break;
    moved = true;
  }
  return moved;
}

int64_t Smoother::optimise_patches(double target) {
  std::vector<std::pair<double, int32_t>> poor;
  for (int32_t h = 0; h < mesh_.num_hexes(); ++h)
    if (slot_[h] >= 0 && frames_[slot_[h]].quality < target)
      poor.emplace_back(frames_[slot_[h]].quality, h);
  std::sort(poor.begin(), poor.end());
  int64_t count = 0;
  for (const auto& [quality, h] : poor)
    if (frames_[slot_[h]].quality < target) count += optimise_patch(h);
  return count;
}

void Smoother::gather_patch_nodes(int32_t hex) {
  for (int32_t n : patch_nodes_) patch_index_[n] = -1;
  patch_nodes_.clear();
  auto add = [this](int32_t n) {
    if (!movable_[n] || patch_index_[n] >= 0) return;
    patch_index_[n] = static_cast<int32_t>(patch_nodes_.size());
    patch_nodes_.push_back(n);
  };
  for (int k = 0; k < 8; ++k) add(mesh_.hex(hex)[k]);
  const size_t corners = patch_nodes_.size();
  for (size_t i = 0; i < corners; ++i)
    for (const int32_t* h = node_hexes_.begin(patch_nodes_[i]);
         h != node_hexes_.end(patch_nodes_[i]); ++h)
      for (int k = 0; k < 8; ++k) add(mesh_.hex(*h)[k]);
}

void Smoother::add_soft_gradient(int32_t hex, const SoftMin& soft) {
  // d x_axis / d p_j of the principal axes (core/hex_mesh.h hex_principal_axes).
  static constexpr double kAxisSign[3][8] = {
      {-1, 1, 1, -1, -1, 1, 1, -1}, {-1, -1, 1, 1, -1, -1, 1, 1}, {-1, -1, -1, -1, 1, 1, 1, 1}};
  const HexCorners p = mesh_.corners(hex);
  Vec3 at[8], d[3];
  for (Vec3& g : at) g.setZero();
  for (int k = 0; k < 8; ++k) {
    const int* n = kHexCornerNeighbors[k];
    const double w = soft.weight(
        frame_quality_gradient(p[n[0]] - p[k], p[n[1]] - p[k], p[n[2]] - p[k], true, d));
    for (int e = 0; e < 3; ++e) {
      at[n[e]] += w * d[e];
      at[k] -= w * d[e];
    }
  }
  const auto [x1, x2, x3] = hex_principal_axes(p);
  const double w = soft.weight(frame_quality_gradient(x1, x2, x3, false, d));
  for (int j = 0; j < 8; ++j)
    for (int axis = 0; axis < 3; ++axis) at[j] += (w * kAxisSign[axis][j]) * d[axis];
  const int32_t* v = mesh_.hex(hex);
  for (int j = 0; j < 8; ++j)
    if (patch_index_[v[j]] >= 0) patch_gradients_[patch_index_[v[j]]] += at[j];
}

bool Smoother::patch_directions(const SoftMin& soft, double cutoff) {
  patch_hexes_.clear();
  for (int32_t n : patch_nodes_)
    for (const int32_t* h = node_hexes_.begin(n); h != node_hexes_.end(n); ++h)
      if (frames_[slot_[*h]].quality < cutoff) patch_hexes_.push_back(*h);
  std::sort(patch_hexes_.begin(), patch_hexes_.end());
  patch_hexes_.erase(std::unique(patch_hexes_.begin(), patch_hexes_.end()), patch_hexes_.end());
  patch_gradients_.assign(patch_nodes_.size(), Vec3::Zero());
  for (int32_t h : patch_hexes_) add_soft_gradient(h, soft);
  patch_moves_.clear();
  double longest = 0;
  for (size_t i = 0; i < patch_nodes_.size(); ++i) {
    const int32_t n = patch_nodes_[i];
    const Vec3 x = mesh_.node(n);
    Vec3 direction = Vec3::Zero();
    for (const Vec3& d : free_directions(n, x)) direction += patch_gradients_[i].dot(d) * d;
    if (!(direction.squaredNorm() > 0)) continue;
    patch_moves_.push_back({n, x, direction});
    longest = std::max(longest, direction.norm());
  }
  // Nodes that would move less than 5 % of the farthest one stay, which spares their hexes'
  // evaluations.
  for (PatchMove& m : patch_moves_) m.direction /= longest;
  patch_moves_.erase(std::remove_if(patch_moves_.begin(), patch_moves_.end(),
                                    [](const PatchMove& m) { return m.direction.norm() < 0.05; }),
                     patch_moves_.end());
  return !patch_moves_.empty();
}

bool Smoother::patch_line_search(double longest, double shortest) {
  patch_hexes_.clear();
  for (const PatchMove& m : patch_moves_)
    patch_hexes_.insert(patch_hexes_.end(), node_hexes_.begin(m.node), node_hexes_.end(m.node));
  std::sort(patch_hexes_.begin(), patch_hexes_.end());
  patch_hexes_.erase(std::unique(patch_hexes_.begin(), patch_hexes_.end()), patch_hexes_.end());
  double worst = INFINITY, badness = 0;
  for (int32_t h : patch_hexes_) {
    worst = std::min(worst, frames_[slot_[h]].quality);
    badness += hex_badness(frames_[slot_[h]].quality);
  }
  patch_frames_.resize(patch_hexes_.size());
  for (double step = longest; step >= shortest; step *= 0.5) {
    bool projected = true;
    for (const PatchMove& m : patch_moves_) {
      Vec3 p;
      projected = projected && project(m.node, m.from + step * m.direction, p);
      if (projected) mesh_.set_node(m.node, p);
    }
    if (projected && patch_trial_beats(worst, badness)) {
      for (size_t i = 0; i < patch_hexes_.size(); ++i)
        frames_[slot_[patch_hexes_[i]]] = patch_frames_[i];
      return true;
    }
    for (const PatchMove& m : patch_moves_) mesh_.set_node(m.node, m.from);
  }
  return false;
}

bool Smoother::patch_trial_beats(double worst, double badness) {
  double trial_worst = INFINITY, trial_badness = 0;
  for (size_t i = 0; i < patch_hexes_.size(); ++i) {
    patch_frames_[i] = hex_frames(mesh_.corners(patch_hexes_[i]));
    trial_worst = std::min(trial_worst, patch_frames_[i].quality);
    if (trial_worst < worst) return false;
    trial_badness += hex_badness(patch_frames_[i].quality);
  }
  return beats(trial_worst, trial_badness, worst, badness, true);
}

double Smoother::hex_edge_length(int32_t hex) const {
  const int32_t* v = mesh_.hex(hex);
  double sum = 0;
  for (const auto& e : kHexEdges) sum += (mesh_.node(v[e[1]]) - mesh_.node(v[e[0]])).norm();
  return sum / 12;
}

}  // namespace smoothing
}  // namespace hexcut
