#pragma once

#include <string>

namespace augtask {

/// Options of one render run (augtask-render's flags).
struct RenderOptions {
  std::string scenario_path;        ///< scenario YAML (required)
  std::string log_path;             ///< LCM log to render offline; empty: live from LCM
  std::string out_dir;              ///< run folder; empty: out/<scenario name>
  std::string lcm_url;              ///< empty: the scenario's
  std::string channel_prefix;       ///< used if channel_prefix_set, else the scenario's
  bool channel_prefix_set = false;  ///< true: channel_prefix overrides (even when empty)
  int width = 640;                  ///< pixels
  int height = 480;                 ///< pixels
  int fps = 30;                     ///< frames per second of sim time
  int msaa = 4;                     ///< multisamples of the off-screen buffer (0: off, faster)
  int workers = 0;                  ///< offline: worker processes (<= 0: one per CPU)
  bool live_idle = true;            ///< live: run at SCHED_IDLE (never takes the loop's CPU)
  bool video = false;               ///< also write <out>/video.mp4
  int render_delay_ms = 0;     ///< debug: extra wall time per rendered frame (forces live drops)
  double until = -1.0;         ///< live: stop at this sim time (s); < 0: the scenario's duration
  double idle_timeout = 3.0;   ///< live: stop after this long (wall s) without a new state
  double wait_timeout = 30.0;  ///< live: fail if no state arrives within this long (wall s)
  bool quiet = false;          ///< no progress lines
};

/// What a run did.
struct RenderSummary {
  long frames_written = 0;   ///< PNG frames (and video frames) written
  long frames_dropped = 0;   ///< live: frame slots skipped because rendering fell behind
  long frame_slots = 0;      ///< slots between the first and last state (written + dropped)
  long states_seen = 0;      ///< valid joint states processed
  long states_rejected = 0;  ///< joint states dropped (no decode, wrong size, non-finite, old)
  long statuses_seen = 0;    ///< valid controller statuses
  long statuses_rejected = 0;
  double t_first = 0.0;  ///< sim time of the first state (s)
  double t_last = 0.0;   ///< sim time of the last state (s)
  std::string frames_dir;
  std::string video_path;  ///< empty without --video
  std::string video_encoder;
};

/// Renders a run at a fixed frame rate of sim time, one code path for both sources:
///  - offline (options.log_path set): reads every event of the LCM log with EventLogReader (an
///    untrusted file: ScanLog checks all of it before any frame is written); slot k (sim time
///    k/fps) is rendered from the latest state at or before k/fps, so the result
///    depends on the log only, never on machine speed; nothing is dropped.
///  - live: subscribes to `<prefix>state` and `<prefix>controller_status` on the LCM URL,
///    drains the queue (handleTimeout(0)) and keeps the newest; when rendering falls behind,
///    the skipped slots are dropped and counted. Stops at `until`, after idle_timeout without
///    states, or on SIGINT/SIGTERM (this function installs handlers for them in live mode).
/// Frames go to `<out>/frames/frame_NNNNNN.png`, the video to `<out>/video.mp4` (FrameOutput:
/// temporary names until the run succeeds).
/// @throws std::runtime_error with a message naming the scenario, URDF, log, folder or URL at
///   fault: unreadable, truncated or malformed log ("LOG: event N at byte B: PROBLEM"), a log
///   without valid states, a span of states beyond 1 hour of sim time (the frame cap), an
///   unwritable output folder, a model MuJoCo rejects, no state within wait_timeout, ffmpeg
///   failure. Partial output is deleted first.
RenderSummary RunRender(const RenderOptions& options);

/// One-line summary: frames written, dropped, slots, states, video path.
std::string FormatSummary(const RenderSummary& summary);

}  // namespace augtask
