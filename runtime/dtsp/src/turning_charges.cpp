// The charges' lengths and their value at given penalties; the derivation is
// in rumex/dtsp/turning_bound.hpp.
#include "turning_charges.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "field_checks.hpp"
#include "neighbours.hpp"
#include "two_cores.hpp"

namespace rumex::dtsp::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Weeds whose lengths time the rest (see lengths_of).
constexpr int kProbeWeeds = 16;
// A weed's candidates at most, however many lie within candidate_radii.
constexpr int kMostCandidates = 40;

dubins::Pose pose_of(const Weed& w, double heading_rad) { return {w.x_m, w.y_m, heading_rad}; }

// Rounded down to a float: a stored length never exceeds the true one.
float at_most(double length_m) {
  float f = static_cast<float>(length_m);
  if (static_cast<double>(f) > length_m) f = std::nextafter(f, 0.0f);
  return f;
}

}  // namespace

std::optional<Lengths> lengths_of(const std::vector<Weed>& weeds, const TurningBoundOptions& o) {
  Lengths l;
  l.n = static_cast<int>(weeds.size());
  l.k = static_cast<int>(o.headings_rad.size());
  // Each weed's `candidates` nearest, and more of the nearest up to
  // kMostCandidates while they lie within candidate_radii turning radii.
  // The first weed left out is the nearest any weed outside the slots can
  // be (the reverse slots only add weeds).
  const int least = std::min(l.n - 1, std::max(1, o.candidates));
  const int most = std::min(l.n - 1, std::max(least, kMostCandidates));
  std::vector<std::vector<int>> near = nearest_weeds(weeds, std::min(l.n - 1, most + 1));
  const double reach_m = o.candidate_radii * o.turning_radius_m;
  l.far_m.assign(l.n, kInf);
  for (int i = 0; i < l.n; ++i) {
    std::size_t keep = least;
    while (keep < static_cast<std::size_t>(most) && keep < near[i].size() &&
           distance(weeds[i], weeds[near[i][keep]]) <= reach_m)
      ++keep;
    if (keep < near[i].size()) {
      l.far_m[i] = distance(weeds[i], weeds[near[i][keep]]);
      near[i].resize(keep);
    }
  }
  std::vector<std::vector<int>> slots = near;
  for (int i = 0; i < l.n; ++i)
    for (const int j : near[i])
      if (std::find(near[j].begin(), near[j].end(), i) == near[j].end()) slots[j].push_back(i);
  l.first.assign(l.n + 1, 0);
  for (int i = 0; i < l.n; ++i) {
    l.first[i + 1] = l.first[i] + static_cast<int>(slots[i].size());
    for (const int j : slots[i]) {
      l.other.push_back(j);
      l.line_m.push_back(distance(weeds[i], weeds[j]));
    }
  }
  // Each slot's way back: the slot at its far end pointing here.
  l.reverse.assign(l.slots(), -1);
  for (int i = 0; i < l.n; ++i)
    for (int c = l.first[i]; c < l.first[i + 1]; ++c)
      for (int d = l.first[l.other[c]]; d < l.first[l.other[c] + 1]; ++d)
        if (l.other[d] == i) l.reverse[c] = d;
  const double rho = o.turning_radius_m;
  // Out of weed i's nodes along each of its slots, into `row` (its slots'
  // tables, one after the other).
  const auto fill_weed = [&](int i, float* row) {
    for (int slot = l.first[i]; slot < l.first[i + 1]; ++slot, row += l.k * l.k) {
      const int j = l.other[slot];
      for (int h = 0; h < l.k; ++h) {
        const dubins::Pose here = pose_of(weeds[i], o.headings_rad[h]);
        for (int g = 0; g < l.k; ++g)
          row[h * l.k + g] = at_most(dubins::shortest_path(here, pose_of(weeds[j], o.headings_rad[g]), rho).length_m());
      }
    }
  };
  // With a deadline, the first kProbeWeeds weeds are timed before anything
  // is kept: if the rest cannot be done by then at that pace on two cores,
  // nothing is (at 10 000 weeds the tables alone are 160 MB, and the
  // share of a 20 s plan is better spent elsewhere than on a bound that
  // never comes). After that each core reads the clock after every weed.
  const auto started = std::chrono::steady_clock::now();
  const int probed = o.deadline ? std::min(l.n, kProbeWeeds) : 0;
  std::vector<float> probe(static_cast<std::size_t>(l.first[probed]) * l.k * l.k);
  for (int i = 0; i < probed; ++i) fill_weed(i, &probe[static_cast<std::size_t>(l.first[i]) * l.k * l.k]);
  if (o.deadline) {
    const auto now = std::chrono::steady_clock::now();
    const double per_slot_s = std::chrono::duration<double>(now - started).count() / std::max(l.first[probed], 1);
    const double rest_s = per_slot_s * (l.slots() - l.first[probed]) / 2.0;
    if (now > *o.deadline || rest_s > std::chrono::duration<double>(*o.deadline - now).count()) return {};
  }
  l.out_of.resize(static_cast<std::size_t>(l.slots()) * l.k * l.k);
  std::copy(probe.begin(), probe.end(), l.out_of.begin());
  std::atomic<bool> abandoned = false;
  on_two_cores([&](int first, int stride) {
    for (int i = probed + first; i < l.n && !abandoned.load(std::memory_order_relaxed); i += stride) {
      if (o.deadline && std::chrono::steady_clock::now() > *o.deadline) abandoned = true;
      fill_weed(i, &l.out_of[static_cast<std::size_t>(l.first[i]) * l.k * l.k]);
    }
  });
  if (abandoned) return {};
  // Into (i, h) from (j, g) is out of (j, g) to (i, h): the way back's table, transposed.
  l.into.resize(l.out_of.size());
  for (int c = 0; c < l.slots(); ++c)
    for (int h = 0; h < l.k; ++h)
      for (int g = 0; g < l.k; ++g) l.into[l.at(c, h) + g] = l.out_of[l.at(l.reverse[c], g) + h];
  if (o.open) {
    l.from_start.resize(static_cast<std::size_t>(l.n) * l.k);
    l.to_end.assign(l.from_start.size(), 0.0);
    l.start_line_m.resize(l.n);
    l.end_line_m.assign(l.n, 0.0);
    const Weed start{o.open->start.x_m, o.open->start.y_m};
    for (int i = 0; i < l.n; ++i) {
      l.start_line_m[i] = distance(start, weeds[i]);
      if (o.open->end) l.end_line_m[i] = distance(weeds[i], {o.open->end->x_m, o.open->end->y_m});
      for (int h = 0; h < l.k; ++h) {
        const dubins::Pose here = pose_of(weeds[i], o.headings_rad[h]);
        l.from_start[l.node(i, h)] = dubins::shortest_path(o.open->start, here, rho).length_m();
        if (o.open->end) l.to_end[l.node(i, h)] = dubins::shortest_path(here, *o.open->end, rho).length_m();
      }
    }
  }
  return l;
}


Evaluation evaluate_charges(const Lengths& l, const std::vector<double>& tree_share, double theta, const Penalties& p,
                            bool open) {
  const int n = l.n, k = l.k;
  Evaluation e;
  // Each end's own charge holds its lambda and mu at half weight and the
  // sum subtracts them: -1/2 each before anyone picks the weed.
  e.slope.lambda.assign(p.lambda.size(), -0.5);
  e.slope.mu.assign(p.mu.size(), -0.5);
  e.slope.u.assign(p.u.size(), 0.0);
  e.picks.assign(tree_share.size(), 0.0);
  // Edges from beyond the candidates: no node's penalties are below these.
  double tail_min = kInf, head_min = kInf;
  for (int i = 0; i < n; ++i)
    for (int h = 0; h < k; ++h) {
      tail_min = std::min(tail_min, p.lambda[i] - p.u[l.node(i, h)]);
      head_min = std::min(head_min, p.mu[i] + p.u[l.node(i, h)]);
    }
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    double best = kInf;
    std::size_t best_pred = SIZE_MAX, best_succ = SIZE_MAX;  // node index, or SIZE_MAX - 1 for an end
    int best_pred_c = -1, best_succ_c = -1;
    const bool beyond = std::isfinite(l.far_m[i]);
    for (int h = 0; h < k; ++h) {
      // Into (i, h) from a candidate node, from beyond them, or from the
      // start; out of it likewise. (u of (i, h) itself cancels.)
      double in = beyond ? (1.0 - theta) * l.far_m[i] + tail_min : kInf;
      double out = beyond ? (1.0 - theta) * l.far_m[i] + head_min : kInf;
      std::size_t pred = SIZE_MAX, succ = SIZE_MAX;
      int pred_c = -1, succ_c = -1;
      for (int c = l.first[i]; c < l.first[i + 1]; ++c) {
        const int j = l.other[c];
        const double line = tree_share[c];
        const float* into = &l.into[l.at(c, h)];
        const float* out_of = &l.out_of[l.at(c, h)];
        for (int g = 0; g < k; ++g) {
          const std::size_t jg = l.node(j, g);
          const double v_in = into[g] - line + p.lambda[j] - p.u[jg];
          if (v_in < in) in = v_in, pred = jg, pred_c = c;
          const double v_out = out_of[g] - line + p.mu[j] + p.u[jg];
          if (v_out < out) out = v_out, succ = jg, succ_c = c;
        }
      }
      if (open) {
        const double from_start = l.from_start[l.node(i, h)] - theta * l.start_line_m[i] + p.lambda[n];
        if (from_start < in) in = from_start, pred = SIZE_MAX - 1, pred_c = -1;
        const double to_end = l.to_end[l.node(i, h)] - theta * l.end_line_m[i] + p.mu[n];
        if (to_end < out) out = to_end, succ = SIZE_MAX - 1, succ_c = -1;
      }
      const double charge = 0.5 * (in + out);
      if (charge < best) {
        best = charge, best_pred = pred, best_succ = succ;
        best_pred_c = pred_c, best_succ_c = succ_c;
      }
    }
    if (best_pred_c >= 0) e.picks[best_pred_c] += 0.5;
    if (best_succ_c >= 0) e.picks[best_succ_c] += 0.5;
    sum += best + 0.5 * (p.mu[i] + p.lambda[i]);  // its in-edge's head and its out-edge's tail
    if (best_pred == SIZE_MAX - 1) {
      e.slope.lambda[n] += 0.5;
    } else if (best_pred != SIZE_MAX) {
      e.slope.lambda[best_pred / k] += 0.5;
      e.slope.u[best_pred] -= 0.5;
    }
    if (best_succ == SIZE_MAX - 1) {
      e.slope.mu[n] += 0.5;
    } else if (best_succ != SIZE_MAX) {
      e.slope.mu[best_succ / k] += 0.5;
      e.slope.u[best_succ] += 0.5;
    }
  }
  if (open) {
    // The start's edge and the last weed's: half of each is charged to its
    // end outside the weeds, at least the cheapest such edge.
    double start_edge = kInf, end_edge = kInf;
    std::size_t first = 0, last = 0;
    for (int i = 0; i < n; ++i)
      for (int h = 0; h < k; ++h) {
        const std::size_t ih = l.node(i, h);
        const double s = l.from_start[ih] - theta * l.start_line_m[i] + p.lambda[n] + p.mu[i] + p.u[ih];
        const double t = l.to_end[ih] - theta * l.end_line_m[i] + p.lambda[i] + p.mu[n] - p.u[ih];
        if (s < start_edge) start_edge = s, first = ih;
        if (t < end_edge) end_edge = t, last = ih;
      }
    sum += 0.5 * (start_edge + end_edge);
    e.slope.mu[first / k] += 0.5;
    e.slope.u[first] += 0.5;
    e.slope.lambda[last / k] += 0.5;
    e.slope.u[last] -= 0.5;
  }
  for (std::size_t i = 0; i < p.lambda.size(); ++i) sum -= p.lambda[i] + p.mu[i];
  e.value = sum;
  return e;
}

}  // namespace rumex::dtsp::detail
