#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "render/osmesa_context.h"
#include "render/overlay_painter.h"
#include "sim/mujoco_model.h"

namespace augtask {

/// What one frame shows, free of LCM types (render_source.h translates the messages).
struct FrameInput {
  double t = 0.0;           ///< sim time of the state (s)
  std::vector<double> q;    ///< joint positions (rad or m), size n, in the chain's joint order
  bool has_status = false;  ///< true if the fields below come from a controller_status_t
  double sigma_hat = 0.0;   ///< σ̂_n (units of J)
  double lambda = 0.0;      ///< damping λ, eq. (19)
  double w = 0.0;           ///< constraint weight w, eq. (20)
  int status = 0;           ///< 0 ok, 1 degraded, -1 failed
  std::vector<double> x_desired;  ///< x_d per task row in scenario order (when has_status)
};

/// Renders the scenario's robot off-screen (OSMesa + MuJoCo 2.2's renderer) into RGB images:
/// the URDF's visual geometry loaded by MuJoCo, a ground plane with a grid under the robot's
/// lowest point, a marker at the desired end-effector position, a fading trail of the actual
/// end-effector path, and a text overlay (sim time, σ̂, λ, w, status).
///
/// Owns an OSMesa context current on the constructing thread; use it from that thread only.
class SceneRenderer {
 public:
  /// Sim-time length of the end-effector trail (s) and the spacing of its points (s).
  static constexpr double kTrailWindow = 2.0;
  static constexpr double kTrailSpacing = 0.02;

  /// Loads the scenario's URDF with MuJoCo and maps the chain's joints (from the scenario's
  /// URDF chain, base_link → tip_link) to qpos addresses; the end-effector is the body named
  /// tip_link. The camera is the scenario's (CameraSpec) if set, else MuJoCo's default free
  /// camera framing the model (centre and extent of the model). `multisamples` is the MSAA
  /// sample count of the off-screen buffer (0: none; 4 looks smooth but costs ~2.4x in
  /// llvmpipe at 640x480).
  ///
  /// How it draws (docs/validation.md "Rendering" has the costs): MuJoCo's mjr_render draws the robot, the
  /// ground plane and the target sphere, with its cylinder and box display lists replaced by
  /// one-ring ones (mujoco_builtins.h); the grid and the trail are drawn after it into the
  /// same buffers as one batch of lines each; the text is painted on the read-back image
  /// (overlay_painter.h). `style` kMujoco draws all of it with MuJoCo as before (its lists,
  /// one mjGEOM_LINE per grid line and trail segment, mjr_overlay): the reference the tests
  /// and the bench compare against.
  /// @throws std::runtime_error naming the URDF if MuJoCo rejects it or lacks a chain joint or
  ///   the tip body; naming OSMesa if no GL context can be made; for a non-positive size.
  enum class Style { kBatched, kMujoco };
  SceneRenderer(const Scenario& scenario, int width, int height, int multisamples = 4,
                Style style = Style::kBatched);
  ~SceneRenderer();

  /// The constructor's model checks without a GL context (for a process that forks renderers).
  /// @throws std::runtime_error as the constructor, for the URDF, its joints and tip body.
  static void CheckModel(const Scenario& scenario);
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int num_joints() const { return static_cast<int>(qpos_address_.size()); }

  /// Records the end-effector position at a state for the trail. Call for every state seen,
  /// in sim-time order; points closer than kTrailSpacing to the previous one are skipped.
  /// Precondition: q.size() == num_joints().
  void ObserveState(double t, const std::vector<double>& q);

  /// Renders one frame and reads it back: `rgb` becomes width×height×3 bytes, top row first.
  /// Trail points later than in.t are not drawn. Precondition: in.q.size() == num_joints().
  void Render(const FrameInput& in, std::vector<unsigned char>* rgb);

  /// Time spent in each stage of Render() since construction (s): wall time, or while
  /// profiling (set_profile(true): the bench) CPU time of the whole process with glFinish
  /// between the stages (else drawing overlaps the read and `draw` is only the time to queue
  /// it).
  struct StageTimes {
    double scene = 0.0;  ///< kinematics, mjv_updateScene, floor, markers, trail
    double draw = 0.0;   ///< mjr_render + lines (kMujoco: + overlay) (+ glFinish while profiling)
    double read = 0.0;   ///< multisample resolve + glReadPixels + flip (kBatched: + text)
    long frames = 0;
  };
  const StageTimes& stage_times() const { return stage_times_; }
  /// What a frame draws besides the robot (all on by default; the bench turns parts off to
  /// measure what each costs).
  struct Parts {
    bool floor = true;    ///< ground plane and grid
    bool markers = true;  ///< desired end-effector sphere
    bool trail = true;    ///< end-effector path
    bool overlay = true;  ///< text
  };
  void set_parts(const Parts& parts) { parts_ = parts; }
  void set_profile(bool on) { profile_ = on; }

  /// Position of the end-effector body (m, in W) at q (runs mj_kinematics).
  std::array<double, 3> CalcEndEffectorPosition(const std::vector<double>& q);

 private:
  struct TrailPoint {
    double t;
    std::array<double, 3> p_WE;
  };

  void SetJointPositions(const std::vector<double>& q);
  void AddFloor();
  void AddMarkers(const FrameInput& in);
  void DrawOverlay(const FrameInput& in, unsigned char* rgb);
  void DrawLines();
  void LoadCameraMatrices();

  std::string scenario_name_;
  std::string urdf_path_;
  int width_;
  int height_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::vector<int> qpos_address_;
  int ee_body_ = -1;
  double tool_xyz_[3] = {0.0, 0.0, 0.0};  // the tool point in the tip body's frame
  std::array<int, 3> position_row_{{-1, -1, -1}};  // task row of x, y, z, or -1
  double floor_z_ = 0.0;
  double floor_half_size_ = 2.0;
  double grid_spacing_ = 0.5;
  double epsilon_ = 0.0;  // the scenario's ε, on the overlay
  Style style_;
  double mujoco_trail_width_ = 4.0;  // kMujoco: the trail's connector width, as before (MuJoCo
                                     // draws lines 3 px wide; it enters its transparent sort)
  std::deque<TrailPoint> trail_;
  OsMesaContext gl_;
  mjvScene scene_;
  mjrContext context_;
  mjvCamera camera_;
  mjvOption option_;
  std::unique_ptr<OverlayPainter> overlay_;  // kBatched: the text, painted after the read
  struct Segment {
    float a[3], b[3];
    float alpha;
    float camera_distance;
  };
  std::vector<Segment> segments_;         // kBatched: this frame's trail
  std::vector<unsigned char> bottom_up_;  // glReadPixels order
  StageTimes stage_times_;
  Parts parts_;
  bool profile_ = false;
};

}  // namespace augtask
