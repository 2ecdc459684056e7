#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/scene_renderer.h"

namespace augtask {

/// A state the trail sees (SceneRenderer::ObserveState), in log order.
struct ObservedState {
  double t = 0.0;         ///< sim time (s)
  std::vector<double> q;  ///< joint positions, size n
};

/// One picture of an offline run: what it shows, and how many of the plan's observed states
/// (a prefix, in log order) the trail has seen when it is rendered.
struct PlannedFrame {
  FrameInput input;
  long observed = 0;  ///< SceneRenderer::ObserveState was called for observed[0 .. observed)
  int64_t status_utime = -1;  ///< sim time (µs) of the tick whose status is shown; -1: none
};

/// Everything an offline render needs, read from the log before any GL context exists: the
/// states for the trail, the frame slots in order, and the singular-moment still. Rendering
/// frame k needs only this plan (no state carried from frame k-1 to k except the trail, which
/// is a pure function of the observed prefix), so the frames can be rendered by any number of
/// workers in any split and come out byte-identical.
struct OfflinePlan {
  std::vector<ObservedState> observed;
  std::vector<PlannedFrame> frames;  ///< frame k = slot k of the run (offline: none dropped)
  bool has_singular = false;
  PlannedFrame singular;  ///< the first tick with σ̂ < ε (see SingularMomentFinder)
  double epsilon = 0.0;   ///< the scenario's ε
};

/// Picks the singular moment of a run as its statuses arrive: the first tick whose σ̂ < ε
/// after a tick with σ̂ ≥ ε (entering the singular region); if the run never enters it but
/// starts inside, the first tick with σ̂ < ε. Only a status paired with the state of the same
/// tick (equal utime_sim) counts, so the still shows that tick's state and its own σ̂, λ, w.
/// scripts/make_index.py links the still, and tests/render check it against the run's CSV.
class SingularMomentFinder {
 public:
  explicit SingularMomentFinder(double epsilon) : epsilon_(epsilon) {}
  /// Feeds the next tick's σ̂ (statuses paired with their state, in order); returns true if
  /// this tick becomes the singular moment (once the fallback, once an entry: the entry wins).
  bool Feed(double sigma_hat);
  /// True once a tick entered the region (the final choice; a fallback may be replaced).
  bool entered() const { return entered_; }
  bool found() const { return found_; }

 private:
  double epsilon_;
  bool have_previous_ = false;
  bool previous_above_ = false;
  bool found_ = false;
  bool entered_ = false;
};

/// Writes `path` as CSV: one row per frame (frame,t,utime_status,sigma_hat,epsilon,lambda,w,
/// status, "-" fields without status) and, if the plan has one, a row "singular" for the still.
/// @throws std::runtime_error naming the path if it cannot be written.
void WriteFramesCsv(const OfflinePlan& plan, const std::string& path);

}  // namespace augtask
