// The segment state machine: driving, stopping on the weed, dwelling, next;
// and the bounded ways out when an approach goes wrong.
#include "rumex/nmpc/tour_follower.hpp"

#include "rumex/detour/detour.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace rumex::nmpc {
namespace {

// An approach that came to rest is judged after this many samples (0.5 s):
// one sample can be a pause of the prediction, not the end of the approach.
constexpr int kRestingSamplesForMiss = 5;
// Reached with s this close to 1 counts as "at the end of the reference".
constexpr double kEndOfReference = 0.01;
// A segment is re-planned from the robot when it stands this far from the
// segment's start in heading (or two tolerances in position): after a miss,
// or a retry that reached the weed at another heading.
constexpr double kStartHeadingSlack_rad = 0.1;
// Closer than that but farther than these, a segment still starts from the
// robot's pose, unless the path from there is kRestartSlack_m longer than
// the planned one. (A noise-free robot stops within a millimetre and drives
// the plan.)
constexpr double kRestartOffset_m = 0.005;
constexpr double kRestartHeading_rad = 0.01;
constexpr double kRestartSlack_m = 0.05;
// A retry may reach the weed at any heading from which the robot can drive
// on (away from the fence and obstacles): only its position matters, and
// the heading the plan chose is often what made the first approach
// infeasible (a few centimetres of lateral offset at the end). Where a turn
// and a straight line do not reach it, or the path is blocked, one of this
// many headings.
constexpr int kRetryHeadings = 16;
// Another heading at the weed than the plan's (a straight finish, a retry)
// only for a weed at least this many turning radii clear of the fence and
// every obstacle (beyond keep_within's margin): room to turn away whatever
// the heading at the weed.
constexpr double kFreeHeadingClearance = 2.0;

dubins::Pose pose_of(std::span<const double> state) { return {state[0], state[1], state[2]}; }

// Whether the path's last piece is a straight line (a turn of zero length
// after it left out).
bool ends_straight(const dubins::Path& path) {
  constexpr double kNoLength_m = 1e-6;
  return path.pieces[2].length_m <= kNoLength_m && path.pieces[1].curvature_per_m == 0.0;
}

// The headings at which a turn of radius rho, then a straight line, reach
// `point` from `robot` (left turn first, then right; none where the point
// lies inside the turning circle). Each straight leaves its circle at a
// tangent: centre-to-point = rho u(phi) + l u(phi +- pi/2), l^2 = d^2 - rho^2.
std::vector<double> turn_then_straight_headings(const dubins::Pose& robot, double px, double py, double rho) {
  std::vector<double> headings;
  for (const double side : {1.0, -1.0}) {  // +1: left (counter-clockwise)
    const double cx = robot.x_m - side * rho * std::sin(robot.heading_rad);
    const double cy = robot.y_m + side * rho * std::cos(robot.heading_rad);
    const double d = std::hypot(px - cx, py - cy);
    if (d < rho) continue;
    const double phi = std::atan2(py - cy, px - cx) - side * std::atan2(std::sqrt(d * d - rho * rho), rho);
    headings.push_back(phi + side * std::numbers::pi / 2);
  }
  return headings;
}

}  // namespace

const char* to_string(Event event) {
  switch (event) {
    case Event::kNone: return "";
    case Event::kRetry: return "retry";
    case Event::kRejoin: return "rejoin";
    case Event::kMissed: return "missed";
    case Event::kSafeStop: return "safe_stop";
  }
  return "";
}

TourFollower::TourFollower(NmpcController& controller, std::vector<dubins::Path> tour,
                           const FollowerSettings& settings, std::vector<bool> ends_on_weed)
    : controller_(controller), tour_(std::move(tour)), settings_(settings), ends_on_weed_(std::move(ends_on_weed)) {
  if (tour_.empty()) throw std::invalid_argument("tour follower: the tour has no segment");
  if (ends_on_weed_.empty()) ends_on_weed_.assign(tour_.size(), true);
  if (ends_on_weed_.size() != tour_.size())
    throw std::invalid_argument("tour follower: one ends-on-weed flag per segment, please");
  if (settings_.max_tries < 1 || settings_.max_rejoins < 0)
    throw std::invalid_argument("tour follower: max_tries must be >= 1 and max_rejoins >= 0");
  if (!(settings_.turning_radius_m > 0.0) || !(settings_.crawl_speed_mps > 0.0) ||
      !(settings_.position_tolerance_m > 0.0) || !(settings_.dwell_s >= 0.0))
    throw std::invalid_argument("tour follower: radius, crawl speed and tolerance must be positive, dwell >= 0");
  if (!(settings_.aim_tolerance_m > 0.0 && settings_.aim_tolerance_m <= settings_.position_tolerance_m))
    throw std::invalid_argument("tour follower: aim_tolerance_m must be in (0, position_tolerance_m]");
  if (!(settings_.treated_confidence_sigmas >= 0.0 && settings_.treated_confidence_sigmas <= 10.0))
    throw std::invalid_argument("tour follower: treated_confidence_sigmas must be in [0, 10]");
  if (!(settings_.confirm_hope_sigmas >= 0.0))
    throw std::invalid_argument("tour follower: confirm_hope_sigmas must be >= 0 (infinity: wait the whole time)");
  if (!(settings_.approach_margin_sigmas >= 0.0 && settings_.approach_margin_sigmas <= 100.0) ||
      !(settings_.approach_creep_mps > 0.0 && std::isfinite(settings_.approach_creep_mps)))
    throw std::invalid_argument("tour follower: approach_margin_sigmas must be in [0, 100], approach_creep_mps positive");
  if (!(settings_.near_obstacle_speed_mps > 0.0))
    throw std::invalid_argument("tour follower: near_obstacle_speed_mps must be positive (infinity: no limit)");
  if (!(settings_.straight_finish_slack_m >= 0.0 && std::isfinite(settings_.straight_finish_slack_m)))
    throw std::invalid_argument("tour follower: straight_finish_slack_m must be finite and >= 0");
  path_ = tour_[0];
  zero_input_.assign(controller_.layout().nu, 0.0);
  if (settings_.keep_within && settings_.detour_min_radius_m > 0.0 &&
      settings_.detour_min_radius_m < settings_.keep_within->robot_radius_m())
    least_margin_ = std::make_shared<const freespace::FreeSpace>(settings_.keep_within->shapes(),
                                                                 settings_.detour_min_radius_m);
}

double TourFollower::allowance_s() const {
  return path_.length_m() / settings_.crawl_speed_mps + settings_.approach_slack_s;
}

void TourFollower::start_chain(std::vector<dubins::Path> chain, double t_s, double heading_rad) {
  path_ = chain.front();
  pending_.assign(chain.begin() + 1, chain.end());
  controller_.set_segment(path_, heading_rad);
  path_start_s_ = t_s;
  resting_samples_ = 0;
  failures_in_a_row_ = 0;
  braking_ = false;
  last_s_ = 0.0;
  phase_ = Phase::kDriving;
}

void TourFollower::replace_after(int segment, std::vector<dubins::Path> segments, std::vector<bool> ends_on_weed) {
  if (segment < segment_ || segment >= static_cast<int>(tour_.size()))
    throw std::invalid_argument("tour follower: segments can only be replaced after the current one");
  if (ends_on_weed.size() != segments.size())
    throw std::invalid_argument("tour follower: one ends-on-weed flag per segment, please");
  tour_.resize(segment + 1);
  ends_on_weed_.resize(segment + 1);
  const bool resume = phase_ == Phase::kDone && !segments.empty();
  // A skip still to come went to a segment that is replaced now: it goes to
  // the first new one (none: the current segment is the last).
  if (skip_to_ > segment) skip_to_ = segments.empty() ? -1 : segment + 1;
  tour_.insert(tour_.end(), segments.begin(), segments.end());
  ends_on_weed_.insert(ends_on_weed_.end(), ends_on_weed.begin(), ends_on_weed.end());
  if (resume) skip_to_ = segment_ + 1;
}

void TourFollower::skip_to(int segment) {
  if (segment <= segment_ || segment >= static_cast<int>(tour_.size()))
    throw std::invalid_argument("tour follower: can only skip to a segment after the current one");
  skip_to_ = segment;
}

void TourFollower::next_segment(std::span<const double> state, double t_s, bool record) {
  const bool from_via_point = record && !ends_on_weed_[segment_];
  if (record && ends_on_weed_[segment_]) {
    current_.segment = segment_;
    current_.tries = tries_;
    visits_.push_back(current_);
  }
  if (segment_ + 1 == static_cast<int>(tour_.size())) {
    phase_ = Phase::kDone;
    return;
  }
  ++segment_;
  tries_ = 1;
  rejoins_ = 0;
  current_ = {};
  const dubins::Path& planned = tour_[segment_];
  // After a miss, or a retry at another heading, the robot is not where the
  // planned segment starts. (Via points are passed in motion, up to
  // via_tolerance_m off: there the planned detour stands.)
  const dubins::Pose start = planned.pose_at(0.0), robot = pose_of(state);
  const double heading_off = std::fabs(std::remainder(robot.heading_rad - start.heading_rad, 2 * std::numbers::pi));
  const double position_off_m = std::hypot(robot.x_m - start.x_m, robot.y_m - start.y_m);
  const bool off_start = position_off_m > 2 * settings_.position_tolerance_m || heading_off > kStartHeadingSlack_rad;
  // Leaving a weed from rest more than a few millimetres or milliradians off
  // the planned start (noise, slip), the segment starts where the robot
  // stands: at rest a centimetre and a few degrees off, on a short segment,
  // the offset had to be taken out with every rate limit active and Ipopt
  // found no solution for a whole second. Unless the Dubins path from there
  // is clearly longer than the plan's (the Dubins distance jumps near some
  // poses), or comes closer to something than the least margin: then the
  // controller absorbs the offset. (Held to keep_within's wider margin, a
  // restart beside an obstacle the plan passes closer than that went to
  // another heading, and left the robot on the next weed facing the
  // obstacle.)
  const bool displaced = position_off_m > kRestartOffset_m || heading_off > kRestartHeading_rad;
  if (from_via_point || !displaced) {
    start_approach(planned, t_s, state[2]);
    return;
  }
  if (off_start) {
    std::vector<dubins::Path> chain = path_from_robot(state, false);
    if (chain.size() == 1) start_approach(chain.front(), t_s, state[2]);
    else start_chain(std::move(chain), t_s, state[2]);
    return;
  }
  const dubins::Path direct = dubins::shortest_path(robot, planned.end(), settings_.turning_radius_m);
  const freespace::FreeSpace* clear = least_margin_ ? least_margin_.get() : settings_.keep_within.get();
  if (direct.length_m() <= planned.length_m() + kRestartSlack_m && (!clear || clear->is_free(direct)))
    start_approach(direct, t_s, state[2]);
  else
    start_approach(planned, t_s, state[2]);
}

void TourFollower::start_approach(const dubins::Path& path, double t_s, double heading_rad) {
  const std::optional<dubins::Path> straight = straight_finish(path);
  start_path(straight ? *straight : path, t_s, heading_rad);
}

bool TourFollower::heading_at_weed_is_free() const {
  const freespace::FreeSpace* keep = settings_.keep_within.get();
  const dubins::Pose weed = tour_[segment_].end();
  // Straight finishes and retries at other headings left robots facing the
  // paddock's fence under slip, with less room than a forward-only robot
  // needs to turn away (benchmarks/RESULTS.md).
  if (keep && keep->clearance_m(freespace::Point{weed.x_m, weed.y_m}) < kFreeHeadingClearance * settings_.turning_radius_m)
    return false;
  // Nor on the last segment of a tour that may go on
  // (FollowerSettings::tour_may_go_on): no leg on is known there to weigh.
  const bool has_next = segment_ + 1 < static_cast<int>(tour_.size());
  if (!has_next) return !settings_.tour_may_go_on;
  return ends_on_weed_[segment_ + 1];
}

std::optional<double> TourFollower::way_on_m(const dubins::Pose& at, const freespace::FreeSpace* within) const {
  if (segment_ + 1 == static_cast<int>(tour_.size())) return 0.0;
  const dubins::Path leg = dubins::shortest_path(at, tour_[segment_ + 1].end(), settings_.turning_radius_m);
  if (within && !within->is_free(leg)) return {};
  return leg.length_m();
}

std::optional<dubins::Path> TourFollower::straight_finish(const dubins::Path& path) const {
  if (!(settings_.straight_finish_slack_m > 0.0) || !ends_on_weed_[segment_] || ends_straight(path) ||
      !heading_at_weed_is_free())
    return {};
  const double rho = settings_.turning_radius_m;
  const freespace::FreeSpace* keep = settings_.keep_within.get();
  const dubins::Pose weed = path.end();
  // Nor where no single path on from the plan's heading keeps clear.
  const std::optional<double> planned_way_on_m = way_on_m(weed, keep);
  if (!planned_way_on_m) return {};
  double best_m = path.length_m() + *planned_way_on_m + settings_.straight_finish_slack_m;
  std::optional<dubins::Path> best;
  for (const double heading : turn_then_straight_headings(path.start, weed.x_m, weed.y_m, rho)) {
    dubins::Path candidate = dubins::shortest_path(path.start, {weed.x_m, weed.y_m, heading}, rho);
    if (!ends_straight(candidate) || (keep && !keep->is_free(candidate))) continue;
    const std::optional<double> leg_m = way_on_m(candidate.end(), keep);
    if (leg_m && candidate.length_m() + *leg_m < best_m) {
      best_m = candidate.length_m() + *leg_m;
      best = std::move(candidate);
    }
  }
  return best;
}

std::vector<dubins::Path> TourFollower::path_from_robot(std::span<const double> state, bool any_heading) {
  const dubins::Pose robot = pose_of(state);
  dubins::Pose end = tour_[segment_].end();
  const double rho = settings_.turning_radius_m;
  const double planned_heading = end.heading_rad;
  std::vector<double> headings{planned_heading};
  if (any_heading && heading_at_weed_is_free()) {
    const std::vector<double> direct = turn_then_straight_headings(robot, end.x_m, end.y_m, rho);
    headings.insert(headings.begin(), direct.begin(), direct.end());
  }
  // Of the paths to `end` at `headings` that are free in `within` (null: a
  // field without shapes, where all are), the one that with the leg on from
  // where it ends is shortest: a retry that came back facing away from a
  // next weed close by had to loop to reach it (small field, slip 0.01:
  // 7 s). A weed reached at another heading also needs a leg on that is
  // free, if the plan's is: a retry that came in along the paddock's fence,
  // facing it, left a forward-only robot no room to turn away.
  const bool ends_on_weed = ends_on_weed_[segment_];
  const auto best_path = [&](const freespace::FreeSpace* within) {
    const bool way_on_matters = ends_on_weed && way_on_m(tour_[segment_].end(), within);
    std::optional<dubins::Path> best;
    double best_m = INFINITY;
    for (const double heading : headings) {
      end.heading_rad = heading;
      dubins::Path candidate = dubins::shortest_path(robot, end, rho);
      if (within && !within->is_free(candidate)) continue;
      const std::optional<double> free_on_m = ends_on_weed ? way_on_m(candidate.end(), within) : std::nullopt;
      if (heading != planned_heading && way_on_matters && !free_on_m) continue;
      const double on_m = !ends_on_weed ? 0.0 : free_on_m ? *free_on_m : *way_on_m(candidate.end(), nullptr);
      const double total_m = candidate.length_m() + on_m;
      if (total_m < best_m) {
        best_m = total_m;
        best = std::move(candidate);
      }
    }
    end.heading_rad = planned_heading;
    return best;
  };
  const freespace::FreeSpace* keep = settings_.keep_within.get();
  if (auto clear = best_path(keep)) return {*clear};
  // Blocked at the planned heading: any heading that keeps clear (with its
  // leg on) will do.
  for (int k = 1; k < kRetryHeadings; ++k) headings.push_back(planned_heading + 2 * std::numbers::pi * k / kRetryHeadings);
  if (auto clear = best_path(keep)) return {*clear};
  // No single path keeps clear (the robot pushed close to a tree, facing
  // it): round it. Without this the controller holds the robot at the
  // obstacle's constraint, where it waits out every try of this weed and of
  // each weed after it.
  if (std::vector<dubins::Path> chain = detour_from(robot, end); !chain.empty()) return chain;
  // Nor round it with the margin: with the least margin, a path, else a
  // detour. (On a seeded field a retry left a robot facing a star 0.19 m
  // from its clearance; the shortest path ran through the star, and the
  // robot stood at its constraint for the rest of the run.)
  if (least_margin_) {
    if (auto clear = best_path(least_margin_.get())) return {*clear};
    if (least_margin_->clearance_m(freespace::Point{robot.x_m, robot.y_m}) >= 0.0) {
      ++detours_searched_;
      detour::SearchLimits limits;
      limits.max_expansions = settings_.detour_expansions;
      detour::Detour d = detour::find_detour(*least_margin_, robot, end, rho, limits);
      if (d.found()) {
        ++detours_found_;
        return std::move(d.paths);
      }
    }
  }
  // Nothing keeps clear: the plan's heading, which the planner chose to
  // leave the weed by; the controller's constraints still keep the robot
  // clear on the way.
  return {dubins::shortest_path(robot, tour_[segment_].end(), rho)};
}

std::vector<dubins::Path> TourFollower::detour_from(const dubins::Pose& robot, const dubins::Pose& end) {
  if (!settings_.keep_within) return {};
  const freespace::FreeSpace& keep = *settings_.keep_within;
  // The disc that fits where the robot stands, a centimetre to spare.
  constexpr double kSpare_m = 0.01;
  const double room_m = keep.clearance_m(freespace::Point{robot.x_m, robot.y_m});
  const double radius_m = std::min(keep.robot_radius_m(), keep.robot_radius_m() + room_m - kSpare_m);
  if (!(radius_m >= settings_.detour_min_radius_m)) return {};
  ++detours_searched_;
  detour::SearchLimits limits;
  limits.max_expansions = settings_.detour_expansions;
  const detour::Detour d =
      radius_m == keep.robot_radius_m()
          ? detour::find_detour(keep, robot, end, settings_.turning_radius_m, limits)
          : detour::find_detour(freespace::FreeSpace(keep.shapes(), radius_m), robot, end, settings_.turning_radius_m,
                                limits);
  if (!d.found()) return {};
  ++detours_found_;
  return d.paths;
}

Event TourFollower::replan(std::span<const double> state, double t_s, bool as_retry) {
  const bool out_of_bounds = as_retry ? ++tries_ > settings_.max_tries : ++rejoins_ > settings_.max_rejoins;
  if (out_of_bounds) {
    tries_ = std::min(tries_, settings_.max_tries);
    // Only a weed is missed; a via point given up is passed for what it led
    // to (an exploration's legs end on none).
    const bool on_weed = ends_on_weed_now();
    if (on_weed) current_.missed = true, current_.treated_at_s = t_s;
    next_segment(state, t_s);
    return on_weed ? Event::kMissed : Event::kNone;
  }
  start_chain(path_from_robot(state, as_retry), t_s, state[2]);
  return as_retry ? Event::kRetry : Event::kRejoin;
}

// At the end of the reference and off the weed: the weed lies behind a robot
// that only drives forward, or the robot has come to rest beside it.
bool TourFollower::approach_failed(std::span<const double> state, double s) const {
  if (s < 1.0 - kEndOfReference) return false;
  const dubins::Pose end = path_.end();
  const double dx = end.x_m - state[0], dy = end.y_m - state[1];
  const double tolerance = ends_on_weed_now() ? settings_.position_tolerance_m : settings_.via_tolerance_m;
  if (std::hypot(dx, dy) <= tolerance) return false;
  const double ahead_m = dx * std::cos(state[2]) + dy * std::sin(state[2]);
  return ahead_m < -tolerance || resting_samples_ >= kRestingSamplesForMiss;
}

TourFollower::Output TourFollower::update(std::span<const double> state, double t_s, bool trusted,
                                          double position_std_m) {
  Output out;
  position_std_m_ = position_std_m;
  if (!started_) {
    start_approach(tour_[0], t_s, state[2]);
    phase_start_s_ = t_s;
    started_ = true;
  }
  if (skip_to_ >= 0 && trusted) {  // a path from the robot's pose needs a pose to trust
    segment_ = skip_to_ - 1;
    skip_to_ = -1;
    pending_.clear();
    next_segment(state, t_s, false);
  }
  if (phase_ != Phase::kDone && !trusted) {
    // Nothing is decided on a state nobody trusts, and the clocks of the
    // approach and the stop do not run while the robot waits.
    const double dt = controller_.layout().dt_s;
    path_start_s_ += dt;
    phase_start_s_ += dt;
    out.step = controller_.brake(state);
    out.event = Event::kSafeStop;
  } else if (phase_ != Phase::kDone) {
    out.event = decide(state, t_s, position_std_m);
  }
  if (phase_ == Phase::kDone) {
    // Stand, braking within the rate limits if the last weed was given up in
    // motion (a treated one is left at rest, where this is zero).
    out.step = controller_.brake(state);
  } else if (trusted) {
    control(state, t_s, out);
  }
  out.phase = phase_;
  out.segment = segment_;
  return out;
}

bool TourFollower::zero_input_stops(std::span<const double> state) const {
  return controller_.ground_speed_mps(state, zero_input_) < 1e-9;
}

void TourFollower::limit_speed(std::span<const double> state, double distance_m, double speed_mps) {
  const double step = controller_.speed_step_mps();
  double limit = INFINITY;
  if (std::isfinite(settings_.near_obstacle_speed_mps) && settings_.keep_within &&
      settings_.keep_within->clearance_m(freespace::Point{state[0], state[1]}) < 0.0)
    limit = settings_.near_obstacle_speed_mps;
  if (settings_.approach_margin_sigmas > 0.0 && std::isfinite(step) && ends_on_weed_now()) {
    const double deceleration = step / controller_.layout().dt_s;
    const double room_m = std::max(0.0, distance_m - settings_.approach_margin_sigmas * position_std_m_);
    limit = std::min(limit, std::sqrt(settings_.approach_creep_mps * settings_.approach_creep_mps +
                                      2.0 * deceleration * room_m));
  }
  // Never below what one sample of braking reaches: that would leave the
  // solver no feasible first input.
  if (std::isfinite(step)) limit = std::max(limit, speed_mps - 0.9 * step);
  controller_.set_speed_limit(limit);
}

double TourFollower::distance_to_end(std::span<const double> state) const {
  return std::hypot(state[0] - path_.end().x_m, state[1] - path_.end().y_m);
}

bool TourFollower::may_yet_be_sure(double error_m, double position_std_m, double t_s) const {
  // A standing robot's fixes add information (1/sigma^2) at a steady rate:
  // from its growth since the dwell began, the deviation the estimate will
  // have at the wait's end. Until then the estimate still moves by about
  // sqrt(now^2 - end^2), what the fixes to come take out of the present
  // uncertainty. Without an uncertainty (no estimator) nothing narrows.
  const double waited_s = t_s - phase_start_s_;
  if (!(position_std_m > 0.0) || !(dwell_start_std_m_ > 0.0) || !(waited_s > 0.0))
    return error_m <= settings_.position_tolerance_m;
  const double end_s = longest_dwell_s();
  const double information_now = 1.0 / (position_std_m * position_std_m);
  const double rate = std::max(0.0, information_now - 1.0 / (dwell_start_std_m_ * dwell_start_std_m_)) / waited_s;
  const double std_at_end_m = 1.0 / std::sqrt(information_now + rate * (end_s - waited_s));
  const double movement_m = std::sqrt(std::max(0.0, position_std_m * position_std_m - std_at_end_m * std_at_end_m));
  const double hope_m = movement_m > 0.0 ? settings_.confirm_hope_sigmas * movement_m : 0.0;
  return error_m - hope_m + settings_.treated_confidence_sigmas * std_at_end_m <= settings_.position_tolerance_m;
}

Event TourFollower::decide(std::span<const double> state, double t_s, double position_std_m) {
  const double error = distance_to_end(state);
  const double speed = controller_.ground_speed_mps(state, controller_.last_input());
  const double tolerance = settings_.position_tolerance_m;
  Event event = Event::kNone;
  if (phase_ == Phase::kStopping && speed < settings_.stop_speed_mps) {
    if (error <= tolerance) {
      phase_ = Phase::kDwelling;
      phase_start_s_ = t_s;
      dwell_start_std_m_ = position_std_m;
    } else {
      event = replan(state, t_s, true);
    }
  } else if (phase_ == Phase::kStopping && t_s - phase_start_s_ > settings_.stopping_timeout_s) {
    event = replan(state, t_s, true);
  }
  if (phase_ == Phase::kDwelling) {
    if (error > 2 * tolerance) {  // pushed off while standing (noise alone stays within)
      event = replan(state, t_s, true);
    } else if (t_s - phase_start_s_ >= settings_.dwell_s) {
      // Judged at the end of the dwell, when the standing robot's fixes have
      // been averaged: the best the estimate will be.
      if (error + settings_.treated_confidence_sigmas * position_std_m <= tolerance) {
        current_.treated_at_s = t_s;
        current_.final_error_m = error;
        next_segment(state, t_s);
      } else if (t_s - phase_start_s_ < longest_dwell_s() &&
                 may_yet_be_sure(error, position_std_m, t_s)) {
        // Likely on the weed, not yet sure: every fix of a standing robot
        // narrows the estimate, and a few seconds more cost less than the
        // loop of a retry.
      } else {
        event = replan(state, t_s, true);
      }
    }
  }
  if (phase_ == Phase::kDriving && event == Event::kNone) {
    const double deviation = controller_.deviation_from_prediction(state);
    const bool pushed_off = std::isfinite(deviation) && deviation > settings_.rejoin_distance_m;
    const bool solver_gave_up = failures_in_a_row_ >= settings_.rejoin_after_failures;
    if (pushed_off || solver_gave_up) {
      event = replan(state, t_s, false);
    } else if (approach_failed(state, last_s_) || t_s - path_start_s_ > allowance_s()) {
      if (ends_on_weed_now()) event = replan(state, t_s, true);
      else if (!pending_.empty()) event = replan(state, t_s, false);  // a joint of its own detour missed
      else next_segment(state, t_s);  // a via point missed: on to what it led to
    }
  }
  return event;
}

void TourFollower::control(std::span<const double> state, double t_s, Output& out) {
  // The decisions may have moved on to another path.
  const double error = distance_to_end(state);
  const double speed = controller_.ground_speed_mps(state, controller_.last_input());
  // Once the weed is reached, the prediction that reached it ends on p(s)
  // within every limit, nearly at rest: replay it while the robot stays on
  // it, and brake where it does not (slip, or an estimate that moved).
  // Solving on would chase the exact terminal heading at walking pace on the
  // turning limit, where solves take 60 to 200 iterations, and never stop:
  // the weed is reached, only stopping is left. A model that zero input does
  // not stop (the acceleration model keeps its speed) is brought to rest by
  // solving on.
  const bool stop_without_solving = phase_ == Phase::kStopping && controller_.prediction_ends_at_rest();
  // Off the prediction farther than aim_tolerance_m from the weed, the
  // controller solves on toward it; closer, it brakes. Once braking, the rest
  // of the stop brakes too: the replayed prediction's inputs are no longer
  // within a rate limit of the braked ones.
  const bool off_prediction =
      stop_without_solving && !braking_ && controller_.deviation_from_prediction(state) > settings_.replay_deviation_m;
  if (off_prediction && error <= settings_.aim_tolerance_m) braking_ = true;
  // Dwelling, a robot that zero input stops (the module's ODE says so)
  // stands: the rest of the last prediction is no plan for a standing robot;
  // where the stop ended off the weed it is a manoeuvre back to it, which
  // would move the robot while it dwells. A model that keeps its speed
  // replays its prediction, which brings it to rest.
  const bool stands = phase_ == Phase::kDwelling && zero_input_stops(state);
  if (stands || braking_) {
    out.step = controller_.brake(state);
  } else if (phase_ == Phase::kDwelling || (stop_without_solving && !off_prediction)) {
    out.step = controller_.hold(state);
  } else {
    limit_speed(state, error, speed);
    out.step = controller_.step(state);
  }
  last_s_ = out.step.s;
  // A solve cut by its deadline is no sign that the solver gave up: the next
  // one resumes from its iterate, and a rejoin (a new path, a cold start)
  // would throw that away. Under a 2 ms budget, counting cuts ended
  // approaches in five rejoins from rest, and their weeds were missed. The
  // approach's time allowance still bounds a run of cuts.
  const bool cut = out.step.status == nlp::SolveStatus::kTimeBudgetExceeded;
  if (!cut) failures_in_a_row_ = out.step.fallback ? failures_in_a_row_ + 1 : 0;

  if (phase_ == Phase::kDriving) {
    const bool resting = speed < settings_.stop_speed_mps && out.step.s >= 1.0 - kEndOfReference;
    resting_samples_ = resting ? resting_samples_ + 1 : 0;
  }
  const bool last = segment_ + 1 == static_cast<int>(tour_.size()) && pending_.empty();
  if (phase_ == Phase::kDriving && !ends_on_weed_now() && !last && error <= settings_.via_tolerance_m &&
      out.step.s >= 1.0 - settings_.via_s_epsilon) {
    // Past a via point: straight on, no stop.
    if (pending_.empty()) {
      next_segment(state, t_s);
    } else {
      std::vector<dubins::Path> rest = std::move(pending_);
      start_chain(std::move(rest), t_s, state[2]);
    }
  } else if (phase_ == Phase::kDriving && ends_on_weed_now() && error <= settings_.position_tolerance_m &&
             (out.step.s >= 1.0 - settings_.s_epsilon || resting_samples_ >= kRestingSamplesForMiss)) {
    phase_ = Phase::kStopping;
    phase_start_s_ = t_s;
    current_.reached_at_s = t_s;
  }
}

}  // namespace rumex::nmpc
