// Edge lengths through free space: the exact check first, detours only for blocked edges, kept by pose bits.
#include "rumex/dtsp/free_space_lengths.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace rumex::dtsp {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Headings in keys, in nanoradians after folding: the same edge driven the
// other way round has its headings turned by pi, which in doubles lands a
// rounding away from the other weed's heading candidate.
std::int64_t heading_key(double heading_rad) {
  return static_cast<std::int64_t>(std::llround(dubins::wrap_angle(heading_rad) * 1e9));
}

dubins::Pose turned_round(const dubins::Pose& p) { return {p.x_m, p.y_m, p.heading_rad + kPi}; }

dubins::Word reversed_word(dubins::Word word) {
  switch (word) {
    case dubins::Word::kLSL: return dubins::Word::kRSR;
    case dubins::Word::kRSR: return dubins::Word::kLSL;
    case dubins::Word::kRLR: return dubins::Word::kLRL;
    case dubins::Word::kLRL: return dubins::Word::kRLR;
    default: return word;  // LSR and RSL read the same backwards
  }
}

// The same curve driven the other way: from its end turned round, the
// pieces in reverse order, left and right swapped (D(a, b) = D(b + pi, a + pi)).
dubins::Path reversed(const dubins::Path& path) {
  dubins::Path r;
  r.start = turned_round(path.end());
  r.word = reversed_word(path.word);
  r.turning_radius_m = path.turning_radius_m;
  for (int i = 0; i < 3; ++i) r.pieces[i] = {-path.pieces[2 - i].curvature_per_m, path.pieces[2 - i].length_m};
  return r;
}

}  // namespace

bool FreeSpaceLengths::Key::operator==(const Key& o) const { return numbers == o.numbers; }

std::size_t FreeSpaceLengths::KeyHash::operator()(const Key& k) const {
  // FNV-1a over the 56 bytes: fixed, so the shard a key falls in does not vary between runs.
  std::uint64_t h = 1469598103934665603ull;
  for (std::int64_t x : k.numbers) {
    auto bits = static_cast<std::uint64_t>(x);
    for (int byte = 0; byte < 8; ++byte, bits >>= 8) h = (h ^ (bits & 0xffu)) * 1099511628211ull;
  }
  return static_cast<std::size_t>(h);
}

// An edge and the same edge driven the other way have one detour between
// them: it is searched in whichever direction has the smaller key (the
// planners ask for both directions of most edges).
FreeSpaceLengths::Oriented FreeSpaceLengths::canonical(const dubins::Pose& from, const dubins::Pose& to,
                                                       double rho) {
  const auto key_of = [rho](const dubins::Pose& a, const dubins::Pose& b) {
    return Key{{std::bit_cast<std::int64_t>(a.x_m), std::bit_cast<std::int64_t>(a.y_m), heading_key(a.heading_rad),
                std::bit_cast<std::int64_t>(b.x_m), std::bit_cast<std::int64_t>(b.y_m), heading_key(b.heading_rad),
                std::bit_cast<std::int64_t>(rho)}};
  };
  const Key forward = key_of(from, to);
  const dubins::Pose back_from = turned_round(to), back_to = turned_round(from);
  const Key backward = key_of(back_from, back_to);
  if (backward.numbers < forward.numbers) return {back_from, back_to, true, backward};
  return {from, to, false, forward};
}

detour::SearchLimits FreeSpaceLengths::planning_limits() {
  detour::SearchLimits limits;
  limits.cell_size_rho = 0.7;
  limits.heuristic_weight = 1.3;
  limits.heading_bins = 16;
  limits.refine_sweeps = 10;
  return limits;
}

FreeSpaceLengths::FreeSpaceLengths(freespace::FreeSpace space, detour::SearchLimits limits)
    : space_(std::move(space)), limits_(limits), shards_(std::make_unique<std::array<Shard, kShards>>()) {}

double FreeSpaceLengths::length_m(const dubins::Pose& from, const dubins::Pose& to, double rho) const {
  const dubins::Path plain = dubins::shortest_path(from, to, rho);
  if (space_.is_free(plain)) return plain.length_m();
  const Oriented edge = canonical(from, to, rho);
  Shard& shard = (*shards_)[(KeyHash{}(edge.key) >> 32) % kShards];
  {
    std::unique_lock<std::mutex> guard(shard.lock);
    const auto [it, first] = shard.lengths_m.emplace(edge.key, kSearching);
    if (!first) {
      // The two search threads often ask for the same edge at once: the
      // second waits for the first's search instead of repeating it.
      shard.found.wait(guard, [&] { return !std::isnan(shard.lengths_m.at(edge.key)); });
      return shard.lengths_m.at(edge.key);
    }
  }
  // Searched outside the lock: the other edges of the shard stay readable meanwhile.
  searched_.fetch_add(1, std::memory_order_relaxed);
  const detour::Detour d = detour::find_detour(space_, edge.from, edge.to, rho, limits_);
  const double length = d.found() ? d.length_m : kNoWay_m;
  {
    std::lock_guard<std::mutex> guard(shard.lock);
    shard.lengths_m.at(edge.key) = length;
  }
  shard.found.notify_all();
  return length;
}

detour::Detour FreeSpaceLengths::chain(const dubins::Pose& from, const dubins::Pose& to, double rho) const {
  const dubins::Path plain = dubins::shortest_path(from, to, rho);
  if (space_.is_free(plain)) return detour::find_detour(space_, from, to, rho, limits_);
  const Oriented edge = canonical(from, to, rho);
  detour::Detour d = detour::find_detour(space_, edge.from, edge.to, rho, limits_);
  if (!edge.reversed || !d.found()) return d;
  detour::Detour back = d;
  back.paths.clear();
  for (auto it = d.paths.rbegin(); it != d.paths.rend(); ++it) back.paths.push_back(reversed(*it));
  back.paths.front().start = from;  // not a rounding away from it
  // The reversed curve is the same set of points; should a graze at the
  // touch tolerance read differently backwards, the edge is searched as asked.
  for (const auto& path : back.paths)
    if (!space_.is_free(path)) return detour::find_detour(space_, from, to, rho, limits_);
  return back;
}

}  // namespace rumex::dtsp
