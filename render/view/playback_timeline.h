#pragma once
// PlaybackTimeline: which trajectory time each instant of the video shows, when parts of the span play at
// their own speed (render.slow, --slow). The playback speed s(t) is piecewise constant over trajectory
// time; the video time that reaches trajectory time t is tau(t) = integral from start to t of dt / s, so
// the inverse is linear on each piece: t = from + (tau - tau_from) * s. With no segments it is
// t = start + tau * base_speed, the plain --speed.
#include <vector>

#include "render/settings/render_settings.h"

namespace rotorlab {

class PlaybackTimeline {
 public:
  // [start_s, end_s] of the trajectory; segments (sorted, disjoint) are clipped to it.
  PlaybackTimeline(double start_s, double end_s, double base_speed, const std::vector<SpeedSegment>& segments);

  double video_duration_s() const { return pieces_.back().video_from_s + pieces_.back().video_length_s; }
  // Trajectory time shown at video time tau (clamped to the span).
  double trajectory_time_s(double video_s) const;

 private:
  struct Piece {
    double from_s = 0.0;          // trajectory time at the piece's start
    double speed = 1.0;
    double video_from_s = 0.0;    // video time at the piece's start
    double video_length_s = 0.0;
  };
  void add_piece(double from_s, double to_s, double speed);
  std::vector<Piece> pieces_;
};

}  // namespace rotorlab
