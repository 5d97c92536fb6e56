// The segment state machine: driving, stopping on the weed, dwelling, next.
#include "rumex/nmpc/tour_follower.hpp"

#include <cmath>
#include <stdexcept>

namespace rumex::nmpc {

TourFollower::TourFollower(NmpcController& controller, std::vector<dubins::Path> tour,
                           const FollowerSettings& settings, std::vector<bool> ends_on_weed)
    : controller_(controller), tour_(std::move(tour)), settings_(settings), ends_on_weed_(std::move(ends_on_weed)) {
  if (tour_.empty()) throw std::invalid_argument("tour follower: the tour has no segment");
  if (ends_on_weed_.empty()) ends_on_weed_.assign(tour_.size(), true);
  if (ends_on_weed_.size() != tour_.size())
    throw std::invalid_argument("tour follower: one ends-on-weed flag per segment, please");
}

TourFollower::Output TourFollower::update(std::span<const double> state, double t_s) {
  Output out;
  if (!started_) {
    controller_.set_segment(tour_[0], state[2]);
    started_ = true;
  }
  if (phase_ == Phase::kDone) {
    out.phase = phase_;
    out.segment = segment_;
    out.step.input.assign(static_cast<std::size_t>(controller_.layout().nu), 0.0);
    controller_.set_last_input(out.step.input);
    return out;
  }

  const dubins::Pose weed = tour_[segment_].end();
  const double error = std::hypot(state[0] - weed.x_m, state[1] - weed.y_m);
  const double dt = t_s - last_t_s_;
  const double speed = (!last_state_.empty() && dt > 0.0)
                           ? std::hypot(state[0] - last_state_[0], state[1] - last_state_[1]) / dt
                           : 0.0;
  last_state_.assign(state.begin(), state.end());
  last_t_s_ = t_s;

  if (phase_ == Phase::kStopping && speed < settings_.stop_speed_mps && error <= settings_.position_tolerance_m) {
    phase_ = Phase::kDwelling;
    dwell_start_s_ = t_s;
  }
  if (phase_ == Phase::kDwelling && t_s - dwell_start_s_ >= settings_.dwell_s) {
    visits_.back().treated_at_s = t_s;
    visits_.back().final_error_m = error;
    if (segment_ + 1 == static_cast<int>(tour_.size())) {
      phase_ = Phase::kDone;
      return update(state, t_s);
    }
    ++segment_;
    controller_.set_segment(tour_[segment_], state[2]);
    phase_ = Phase::kDriving;
  }

  // Once the weed is reached, the prediction that reached it ends on p(s)
  // within every limit, nearly at rest: replay it. Solving on would chase the
  // exact terminal heading at walking pace on the turning limit, which is
  // where the solves of 60 to 200 iterations (and all failures measured on
  // the bundled fields) were. A model that zero input does not stop (the
  // acceleration model keeps its speed) is brought to rest by solving on.
  // (Past its end the replay gives zero input, which is rest for the others.)
  const bool replay =
      phase_ == Phase::kDwelling || (phase_ == Phase::kStopping && controller_.prediction_ends_at_rest());
  out.step = replay ? controller_.hold(state) : controller_.step(state);
  out.segment = segment_;
  const bool last = segment_ + 1 == static_cast<int>(tour_.size());
  if (phase_ == Phase::kDriving && !ends_on_weed_[segment_] && !last && error <= settings_.via_tolerance_m &&
      out.step.s >= 1.0 - settings_.via_s_epsilon) {
    // Past a via point: straight on to the next segment, no stop.
    ++segment_;
    controller_.set_segment(tour_[segment_], state[2]);
    out.phase = phase_;
    return out;
  }
  if (phase_ == Phase::kDriving && ends_on_weed_[segment_] && error <= settings_.position_tolerance_m &&
      out.step.s >= 1.0 - settings_.s_epsilon) {
    phase_ = Phase::kStopping;
    visits_.push_back({segment_, t_s, 0.0, error});
  }
  out.phase = phase_;
  return out;
}

}  // namespace rumex::nmpc
