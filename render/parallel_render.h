#pragma once

#include <functional>
#include <string>

#include "config/scenario.h"
#include "render/frame_output.h"
#include "render/offline_plan.h"

namespace augtask {

/// How an offline plan is rendered.
struct ParallelRenderSpec {
  int width = 640;          ///< pixels
  int height = 480;         ///< pixels
  int msaa = 4;             ///< multisamples (0: off)
  int workers = 0;          ///< worker processes; <= 0: one per CPU (at most 16)
  int render_delay_ms = 0;  ///< debug: extra wall time per frame
};

/// Worker processes a spec asks for, given the number of frames: at least 1, at most frames.
int ResolveWorkers(int requested, long frames);

/// Renders every frame of `plan` into `output` (PNG frame k = plan.frames[k]) and, if
/// `singular_path` is not empty and the plan has a singular moment, that still to
/// `singular_path`. Frame k goes to worker k mod N, a process forked here (before any GL
/// context exists in this process: Mesa's global screen must not be inherited), with its own
/// OSMesa context; each worker replays the plan's observed states for the trail, so any N gives
/// the same bytes. Inside a worker a second thread encodes the PNG of frame k while frame k+N
/// renders. With video, the workers pipe raw frames back and this process feeds ffmpeg in frame
/// order while the rest still render. `progress(done, total)` is called from this thread.
/// @throws std::runtime_error with the worker's message (a model MuJoCo rejects, a PNG write
///   error, ffmpeg failing) after stopping the other workers.
void RenderPlan(const Scenario& scenario, const OfflinePlan& plan, const ParallelRenderSpec& spec,
                const std::string& singular_path, FrameOutput* output,
                const std::function<void(long, long)>& progress);

}  // namespace augtask
