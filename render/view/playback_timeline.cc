#include "render/view/playback_timeline.h"

#include <algorithm>
#include <stdexcept>

namespace rotorlab {

PlaybackTimeline::PlaybackTimeline(double start_s, double end_s, double base_speed,
                                   const std::vector<SpeedSegment>& segments) {
  if (!(end_s >= start_s) || !(base_speed > 0.0)) throw std::invalid_argument("PlaybackTimeline: bad span or speed");
  double t = start_s;
  for (const SpeedSegment& g : segments) {
    const double from = std::max(g.from_s, start_s), to = std::min(g.to_s, end_s);
    if (!(to > from)) continue;  // outside the rendered span
    add_piece(t, from, base_speed);
    add_piece(from, to, g.speed);
    t = to;
  }
  add_piece(t, end_s, base_speed);
  if (pieces_.empty()) pieces_.push_back({start_s, base_speed, 0.0, 0.0});  // an empty span
}

void PlaybackTimeline::add_piece(double from_s, double to_s, double speed) {
  if (!(to_s > from_s)) return;
  const double video_from = pieces_.empty() ? 0.0 : pieces_.back().video_from_s + pieces_.back().video_length_s;
  pieces_.push_back({from_s, speed, video_from, (to_s - from_s) / speed});
}

double PlaybackTimeline::trajectory_time_s(double video_s) const {
  // The last piece starting at or before tau: a frame exactly on a boundary belongs to the piece it opens.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), video_s,
                             [](double tau, const Piece& p) { return tau < p.video_from_s; });
  const Piece& p = it == pieces_.begin() ? pieces_.front() : *(it - 1);
  const double tau = std::clamp(video_s - p.video_from_s, 0.0, p.video_length_s);
  return p.from_s + tau * p.speed;
}

}  // namespace rotorlab
