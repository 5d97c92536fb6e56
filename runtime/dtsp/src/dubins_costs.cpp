#include "dubins_costs.hpp"

#include <algorithm>
#include <numbers>

#include "edge_length.hpp"
#include "rumex/dubins/dubins.hpp"
#include "two_cores.hpp"

namespace rumex::dtsp::detail {

DubinsCosts::DubinsCosts(const std::vector<Weed>& weeds, int headings, double rho,
                         const std::vector<std::vector<int>>& near, const std::optional<OpenEnds>& open,
                         const FreeSpaceLengths* free_space, const std::function<void()>& pause)
    : weeds_(weeds),
      near_(near),
      open_(open),
      free_space_(free_space),
      anchor_(open ? static_cast<int>(weeds.size()) - 1 : -1),
      rho_(rho),
      k_(headings),
      nodes_(static_cast<int>(weeds.size()) * headings) {
  const int n = static_cast<int>(weeds.size());
  m_ = near.empty() ? 0 : static_cast<int>(near[0].size());
  if (nodes_ <= kFullMatrixNodes) {
    full_ = std::vector<std::atomic<double>>(static_cast<std::size_t>(nodes_) * nodes_);
    // 18 MB at 150 weeds and K = 10, written in blocks of 512 kB with a
    // pause point between them: the set-up, too, stands still while a
    // controller beside it solves.
    constexpr std::size_t kSlotsPerBlock = std::size_t{1} << 16;
    for (std::size_t from = 0; from < full_.size(); from += kSlotsPerBlock) {
      if (pause) pause();  // on the calling thread: the fill is not shared
      for (std::size_t i = from; i < std::min(full_.size(), from + kSlotsPerBlock); ++i)
        full_[i].store(-1.0, std::memory_order_relaxed);
    }
    auto fill_weeds = [&](int first, int stride) {
      for (int a = first; a < n; a += stride) {
        pause_on_caller(pause, first);
        for (int b : near[a])
          for (int ha = 0; ha < k_; ++ha)
            for (int hb = 0; hb < k_; ++hb) (*this)(a, ha, b, hb);  // computes and keeps it
      }
    };
    on_two_cores(fill_weeds);
    return;
  }
  candidates_.assign(static_cast<std::size_t>(n) * m_ * k_ * k_, 0.0);
  extra_ = std::vector<ExtraPairs>(n);
  keep_within_m_.assign(static_cast<std::size_t>(n), 0.0);
  for (int a = 0; a < n; ++a)
    for (int b : near[a]) keep_within_m_[a] = std::max(keep_within_m_[a], kKeptReach * distance(weeds[a], weeds[b]));
  auto fill_weeds = [&](int first, int stride) {
    for (int a = first; a < n; a += stride) {
      pause_on_caller(pause, first);
      for (int c = 0; c < m_; ++c)
        for (int ha = 0; ha < k_; ++ha)
          for (int hb = 0; hb < k_; ++hb)
            candidates_[((static_cast<std::size_t>(a) * m_ + c) * k_ + ha) * k_ + hb] = compute(a, ha, near[a][c], hb);
    }
  };
  on_two_cores(fill_weeds);
}

double DubinsCosts::heading_rad(int h) const { return 2.0 * std::numbers::pi * h / k_; }

// From a's pose to b's; no `to` for the way back to an open path's anchor without an end (it costs nothing).
std::pair<dubins::Pose, std::optional<dubins::Pose>> DubinsCosts::poses(int a, int ha, int b, int hb) const {
  const dubins::Pose from = a == anchor_ ? open_->start : dubins::Pose{weeds_[a].x_m, weeds_[a].y_m, heading_rad(ha)};
  if (b == anchor_) return {from, open_->end};
  return {from, dubins::Pose{weeds_[b].x_m, weeds_[b].y_m, heading_rad(hb)}};
}

double DubinsCosts::compute(int a, int ha, int b, int hb) const {
  const auto [from, to] = poses(a, ha, b, hb);
  return to ? edge_length_m(free_space_, from, *to, rho_) : 0.0;
}

double DubinsCosts::sparse(int a, int ha, int b, int hb) const {
  const std::vector<int>& candidates = near_[a];
  for (int c = 0; c < m_; ++c)
    if (candidates[c] == b) return candidates_[((static_cast<std::size_t>(a) * m_ + c) * k_ + ha) * k_ + hb];
  if (a == b) return 0.0;
  // Far beyond a's candidates (a kick's new edge, read once or twice), or a
  // weed that keeps no more pairs: computed each time.
  const bool far = a != anchor_ && b != anchor_ && distance(weeds_[a], weeds_[b]) > keep_within_m_[a];
  std::atomic<double>* slots = far ? nullptr : extra_slots(a, b);
  if (!slots) return compute(a, ha, b, hb);
  std::atomic<double>& slot = slots[ha * k_ + hb];
  double length = slot.load(std::memory_order_relaxed);
  if (length < 0.0) {  // not computed yet
    length = compute(a, ha, b, hb);
    slot.store(length, std::memory_order_relaxed);
  }
  return length;
}

std::atomic<double>* DubinsCosts::extra_slots(int a, int b) const {
  ExtraPairs& pairs = extra_[a];
  const std::lock_guard<std::mutex> hold(pairs.lock);
  for (const auto& [to, slots] : pairs.to)
    if (to == b) return slots.get();
  if (pairs.to.size() >= kMostExtraPairsPerWeed) return nullptr;
  auto slots = std::make_unique<std::atomic<double>[]>(static_cast<std::size_t>(k_) * k_);
  for (int i = 0; i < k_ * k_; ++i) slots[i].store(-1.0, std::memory_order_relaxed);
  pairs.to.emplace_back(b, std::move(slots));
  return pairs.to.back().second.get();
}

}  // namespace rumex::dtsp::detail
