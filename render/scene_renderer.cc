#include "render/scene_renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "core/kinematic_chain.h"
#include "render/mujoco_builtins.h"

namespace augtask {
namespace {

constexpr int kMaxSceneGeoms = 4000;
constexpr float kFloorRgba[4] = {0.78f, 0.80f, 0.82f, 1.0f};
constexpr float kGridRgba[4] = {0.30f, 0.32f, 0.35f, 1.0f};
// Opaque: the lines are drawn after mjr_render, and a transparent sphere writes no depth (the
// grid behind it would be drawn over it). MuJoCo drew it at 0.75 twice (94% cover).
constexpr float kDesiredRgba[4] = {0.10f, 0.85f, 0.20f, 1.0f};
constexpr float kTrailRgb[3] = {1.0f, 0.85f, 0.10f};

// Next free geom of the scene, initialised; nullptr when the scene is full.
mjvGeom* AddGeom(mjvScene* scene, int type, const mjtNum size[3], const mjtNum pos[3],
                 const float rgba[4]) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  mjvGeom* g = &scene->geoms[scene->ngeom++];
  const mjtNum identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  mjv_initGeom(g, type, size, pos, identity, rgba);
  g->category = mjCAT_DECOR;
  return g;
}

// A connector (line or capsule) from a to b.
void AddConnector(mjvScene* scene, int type, double width, const double a[3], const double b[3],
                  const float rgba[4]) {
  const mjtNum zero[3] = {0, 0, 0};
  mjvGeom* g = AddGeom(scene, type, zero, zero, rgba);
  if (g == nullptr) return;
  mjv_makeConnector(g, type, width, a[0], a[1], a[2], b[0], b[1], b[2]);
}

// Lowest world z of one geom, from its type, size and orientation (mesh: bounding sphere).
double GeomLowestZ(const mjModel* m, const mjData* d, int i) {
  const mjtNum* size = m->geom_size + 3 * i;
  const mjtNum* R = d->geom_xmat + 9 * i;  // row-major; R[6..8] is the world z row
  const double z = d->geom_xpos[3 * i + 2];
  const double rz[3] = {std::fabs(R[6]), std::fabs(R[7]), std::fabs(R[8])};
  switch (m->geom_type[i]) {
    case mjGEOM_SPHERE:
      return z - size[0];
    case mjGEOM_CAPSULE:
      return z - size[0] - rz[2] * size[1];
    case mjGEOM_CYLINDER:
      return z - rz[2] * size[1] - size[0] * std::sqrt(std::max(0.0, 1.0 - R[8] * R[8]));
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      return z - (rz[0] * size[0] + rz[1] * size[1] + rz[2] * size[2]);
    default:
      return z - m->geom_rbound[i];
  }
}

}  // namespace

SceneRenderer::SceneRenderer(const Scenario& scenario, int width, int height, int multisamples,
                             Style style)
    : scenario_name_(scenario.name),
      urdf_path_(scenario.urdf_path),
      width_(width),
      height_(height),
      style_(style),
      gl_(width, height) {
  // Model, joint map and end-effector body from the same URDF as the controller's chain.
  // Joints off the chain are held fixed, as in the plant.
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(urdf_path_, scenario.base_link, scenario.tip_link);
  model_ = LoadMujocoModel(urdf_path_, scenario.package_dirs, chain.joint_names());
  data_ = MakeMujocoData(model_.get());
  qpos_address_ = JointQposAddresses(model_.get(), chain.joint_names(), urdf_path_);
  ee_body_ = BodyId(model_.get(), scenario.tip_link, urdf_path_);
  for (int k = 0; k < 3; ++k) tool_xyz_[k] = scenario.tool.translation()[k];
  for (size_t i = 0; i < scenario.tasks.size(); ++i) {
    const TaskComponent c = scenario.tasks[i].row.component;
    if (c == TaskComponent::kPositionX) position_row_[0] = static_cast<int>(i);
    if (c == TaskComponent::kPositionY) position_row_[1] = static_cast<int>(i);
    if (c == TaskComponent::kPositionZ) position_row_[2] = static_cast<int>(i);
  }

  // Floor just under the robot's lowest point at the initial configuration.
  std::vector<double> q0 = scenario.initial_q;
  q0.resize(qpos_address_.size(), 0.0);
  SetJointPositions(q0);
  double lowest = 0.0;
  for (int i = 0; i < model_->ngeom; ++i) {
    lowest = std::min(lowest, GeomLowestZ(model_.get(), data_.get(), i));
  }
  const double extent = model_->stat.extent > 0 ? model_->stat.extent : 1.0;
  floor_z_ = lowest - 0.002 * extent;
  grid_spacing_ = extent > 2.0 ? 0.5 : 0.25;
  floor_half_size_ = grid_spacing_ * std::ceil(1.5 * extent / grid_spacing_);
  epsilon_ = scenario.solver.schedule.epsilon;
  mujoco_trail_width_ = std::max(2.0, height_ / 120.0);

  // Camera: the scenario's, else MuJoCo's default free camera from the model's extent.
  mjv_defaultCamera(&camera_);
  mjv_defaultFreeCamera(model_.get(), &camera_);
  if (scenario.camera.set) {
    for (int k = 0; k < 3; ++k) camera_.lookat[k] = scenario.camera.lookat[k];
    camera_.distance = scenario.camera.distance;
    camera_.azimuth = scenario.camera.azimuth;
    camera_.elevation = scenario.camera.elevation;
  }
  mjv_defaultOption(&option_);
  // A URDF with visual and collision geometry is drawn by its visuals (MuJoCo's group 1), as
  // RViz draws it: the collision meshes (group 0) would cover the makers' colours.
  bool visual = false;
  for (int g = 0; g < model_->ngeom; ++g) visual = visual || model_->geom_group[g] == 1;
  if (visual) option_.geomgroup[0] = 0;

  // Brighter headlight than MuJoCo's default (the URDFs have no lights).
  model_->vis.headlight.ambient[0] = model_->vis.headlight.ambient[1] =
      model_->vis.headlight.ambient[2] = 0.35f;
  model_->vis.headlight.diffuse[0] = model_->vis.headlight.diffuse[1] =
      model_->vis.headlight.diffuse[2] = 0.65f;

  // MuJoCo's off-screen framebuffer must hold the requested size; multisampling as asked.
  model_->vis.quality.offsamples = std::max(0, multisamples);
  model_->vis.global.offwidth = std::max(model_->vis.global.offwidth, width_);
  model_->vis.global.offheight = std::max(model_->vis.global.offheight, height_);
  bottom_up_.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3);
  mjv_defaultScene(&scene_);
  mjv_makeScene(model_.get(), &scene_, kMaxSceneGeoms);
  // Nothing here casts shadows, reflects or has a skybox (URDF: no lights, materials or
  // textures), but say so: each would be another pass over the scene in llvmpipe.
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  mjr_defaultContext(&context_);
  mjr_makeContext(model_.get(), &context_, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width_ ||
      context_.offHeight < height_) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("MuJoCo: no off-screen framebuffer of " + std::to_string(width_) +
                             "x" + std::to_string(height_) + " in the OSMesa context");
  }
  if (style_ == Style::kBatched) {
    UseFlatBuiltins(model_.get(), context_);
    try {
      overlay_ = std::make_unique<OverlayPainter>(context_);
    } catch (...) {
      mjr_freeContext(&context_);
      mjv_freeScene(&scene_);
      throw;
    }
  }
}

void SceneRenderer::CheckModel(const Scenario& scenario) {
  const KinematicChain chain =
      KinematicChain::FromUrdfFile(scenario.urdf_path, scenario.base_link, scenario.tip_link);
  const MjModelPtr model =
      LoadMujocoModel(scenario.urdf_path, scenario.package_dirs, chain.joint_names());
  JointQposAddresses(model.get(), chain.joint_names(), scenario.urdf_path);
  BodyId(model.get(), scenario.tip_link, scenario.urdf_path);
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::SetJointPositions(const std::vector<double>& q) {
  for (size_t j = 0; j < qpos_address_.size() && j < q.size(); ++j) {
    data_->qpos[qpos_address_[j]] = q[j];
  }
  mj_kinematics(model_.get(), data_.get());
  mj_camlight(model_.get(), data_.get());
}

std::array<double, 3> SceneRenderer::CalcEndEffectorPosition(const std::vector<double>& q) {
  SetJointPositions(q);
  // The tool point: the tip body's frame moved by the scenario's tool offset.
  const mjtNum* p = data_->xpos + 3 * ee_body_;
  const mjtNum* R = data_->xmat + 9 * ee_body_;
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) {
    out[k] = p[k] + R[3 * k] * tool_xyz_[0] + R[3 * k + 1] * tool_xyz_[1] + R[3 * k + 2] * tool_xyz_[2];
  }
  return out;
}

void SceneRenderer::ObserveState(double t, const std::vector<double>& q) {
  if (!trail_.empty() && t < trail_.back().t + kTrailSpacing) return;
  trail_.push_back({t, CalcEndEffectorPosition(q)});
  // Keep a little more than the window: frames may lag the newest observed state.
  while (!trail_.empty() && trail_.front().t < t - 2.0 * kTrailWindow) trail_.pop_front();
}

void SceneRenderer::AddFloor() {
  // Ground plane, and grid lines 1 mm above it (no z-fighting).
  const mjtNum plane_size[3] = {floor_half_size_, floor_half_size_, grid_spacing_};
  const mjtNum plane_pos[3] = {0, 0, floor_z_};
  AddGeom(&scene_, mjGEOM_PLANE, plane_size, plane_pos, kFloorRgba);
  if (style_ == Style::kBatched) return;  // the grid is drawn by DrawLines
  const double z = floor_z_ + 0.001;
  const int n = static_cast<int>(std::lround(floor_half_size_ / grid_spacing_));
  for (int i = -n; i <= n; ++i) {
    const double c = i * grid_spacing_;
    const double ax[3] = {-floor_half_size_, c, z};
    const double bx[3] = {floor_half_size_, c, z};
    const double ay[3] = {c, -floor_half_size_, z};
    const double by[3] = {c, floor_half_size_, z};
    AddConnector(&scene_, mjGEOM_LINE, 2.0, ax, bx, kGridRgba);
    AddConnector(&scene_, mjGEOM_LINE, 2.0, ay, by, kGridRgba);
  }
}

void SceneRenderer::AddMarkers(const FrameInput& in) {
  const double extent = model_->stat.extent > 0 ? model_->stat.extent : 1.0;
  const std::array<double, 3> p_WE = CalcEndEffectorPosition(in.q);

  // Desired end-effector position: x_d of the x/y/z rows, the actual component otherwise.
  if (in.has_status && parts_.markers) {
    mjtNum p_WD[3] = {p_WE[0], p_WE[1], p_WE[2]};
    for (int k = 0; k < 3; ++k) {
      const int row = position_row_[k];
      if (row >= 0 && row < static_cast<int>(in.x_desired.size())) p_WD[k] = in.x_desired[row];
    }
    const mjtNum size[3] = {0.025 * extent, 0, 0};
    AddGeom(&scene_, mjGEOM_SPHERE, size, p_WD, kDesiredRgba);
  }

  // Trail: segments between observed points up to this frame's time, fading with age; the
  // last one reaches the end-effector of this frame (points are kTrailSpacing apart).
  segments_.clear();
  if (!parts_.trail) return;
  const TrailPoint* previous = nullptr;
  auto add = [&](const std::array<double, 3>& a, const std::array<double, 3>& b, float alpha) {
    if (style_ == Style::kMujoco) {
      const float rgba[4] = {kTrailRgb[0], kTrailRgb[1], kTrailRgb[2], alpha};
      AddConnector(&scene_, mjGEOM_LINE, mujoco_trail_width_, a.data(), b.data(), rgba);
      return;
    }
    Segment s{};
    for (int k = 0; k < 3; ++k) {
      s.a[k] = static_cast<float>(a[k]);
      s.b[k] = static_cast<float>(b[k]);
    }
    s.alpha = alpha;
    segments_.push_back(s);
  };
  for (const TrailPoint& point : trail_) {
    if (point.t > in.t) break;
    const double age = in.t - point.t;
    if (age <= kTrailWindow && previous != nullptr) {
      add(previous->p_WE, point.p_WE, static_cast<float>(0.9 * (1.0 - age / kTrailWindow)));
    }
    previous = &point;
  }
  if (previous != nullptr && in.t - previous->t <= kTrailWindow) add(previous->p_WE, p_WE, 0.9f);
}

void SceneRenderer::LoadCameraMatrices() {
  // MuJoCo 2.2's setView for a mono camera: glFrustum matching the viewport's aspect, then
  // mjr_lookAt from the averaged scene camera (the scene is mono and has no model transform:
  // scene_.stereo and scene_.enabletransform are never set here).
  const mjvGLCamera cam = mjv_averageCamera(scene_.camera, scene_.camera + 1);
  const float halfwidth = 0.5f * static_cast<float>(width_) / static_cast<float>(height_) *
                          (cam.frustum_top - cam.frustum_bottom);
  glViewport(0, 0, width_, height_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(cam.frustum_center - halfwidth, cam.frustum_center + halfwidth, cam.frustum_bottom,
            cam.frustum_top, cam.frustum_near, cam.frustum_far);
  auto normalize = [](float* v) {
    const float n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (n > 1e-12f) {
      v[0] /= n;
      v[1] /= n;
      v[2] /= n;
    }
  };
  auto cross = [](float* r, const float* a, const float* b) {
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
  };
  float f[3] = {cam.forward[0], cam.forward[1], cam.forward[2]};
  float s[3], u[3];
  normalize(f);
  cross(s, f, cam.up);
  normalize(s);
  cross(u, s, f);
  normalize(u);
  auto dot = [](const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  // clang-format off
  const float view[16] = {s[0], u[0], -f[0], 0,
                          s[1], u[1], -f[1], 0,
                          s[2], u[2], -f[2], 0,
                          -dot(s, cam.pos), -dot(u, cam.pos), dot(f, cam.pos), 1};  // column-major
  // clang-format on
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(view);
}

void SceneRenderer::DrawLines() {
  // Into the buffers mjr_render just drew (depth kept), lit by nothing, as MuJoCo draws an
  // mjGEOM_LINE: 3 × vis.global.linewidth pixels wide.
  LoadCameraMatrices();
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_FOG);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glLineWidth(3.0f * context_.lineWidth);
  if (parts_.floor) {
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glColor4fv(kGridRgba);
    glBegin(GL_LINES);
    const double z = floor_z_ + 0.001;  // 1 mm above the plane (no z-fighting)
    const int n = static_cast<int>(std::lround(floor_half_size_ / grid_spacing_));
    for (int i = -n; i <= n; ++i) {
      const double c = i * grid_spacing_;
      glVertex3d(-floor_half_size_, c, z);
      glVertex3d(floor_half_size_, c, z);
      glVertex3d(c, -floor_half_size_, z);
      glVertex3d(c, floor_half_size_, z);
    }
    glEnd();
  }
  if (!segments_.empty()) {
    // As MuJoCo draws transparent geoms: sorted by distance to the camera, blended without
    // writing depth, front to back, then back to front. MuJoCo's key for a line is the
    // distance of its start less its bound, which for these lines was the same for all (the
    // connector width, 4 > any segment's length): the distance of the start orders them.
    const mjvGLCamera cam = mjv_averageCamera(scene_.camera, scene_.camera + 1);
    for (Segment& g : segments_) {
      float d = 0.0f;
      for (int k = 0; k < 3; ++k) d += (g.a[k] - cam.pos[k]) * (g.a[k] - cam.pos[k]);
      g.camera_distance = std::sqrt(d);
    }
    std::stable_sort(segments_.begin(), segments_.end(), [](const Segment& x, const Segment& y) {
      return x.camera_distance < y.camera_distance;
    });
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glBegin(GL_LINES);
    auto emit = [](const Segment& g) {
      glColor4f(kTrailRgb[0], kTrailRgb[1], kTrailRgb[2], g.alpha);
      glVertex3fv(g.a);
      glVertex3fv(g.b);
    };
    for (const Segment& g : segments_) emit(g);
    for (auto it = segments_.rbegin(); it != segments_.rend(); ++it) emit(*it);
    glEnd();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glLineWidth(context_.lineWidth);
}

void SceneRenderer::DrawOverlay(const FrameInput& in, unsigned char* rgb) {
  const mjrRect viewport = {0, 0, width_, height_};
  // Top left: sim time and the controller's schedule (ASCII: MuJoCo's font has no Greek).
  char values[256];
  if (in.has_status) {
    const char* status = in.status == 0 ? "ok" : (in.status > 0 ? "degraded" : "FAILED");
    std::snprintf(values, sizeof(values), "%.3f s\n%.5f\n%.5f\n%.5f\n%.4f\n%s", in.t, in.sigma_hat,
                  epsilon_, in.lambda, in.w, status);
  } else {
    std::snprintf(values, sizeof(values), "%.3f s\n-\n%.5f\n-\n-\n-", in.t, epsilon_);
  }
  const char* labels = "sim time\nsigma_hat\nepsilon\nlambda\nw\nstatus";
  const char* legend = "green: desired end-effector\nyellow: end-effector path (2 s)";
  // Top right: the scenario; bottom left: the legend.
  if (rgb != nullptr) {  // kBatched: painted into the read-back image
    overlay_->Paint(mjGRID_TOPLEFT, labels, values, rgb, width_, height_);
    overlay_->Paint(mjGRID_TOPRIGHT, scenario_name_.c_str(), nullptr, rgb, width_, height_);
    overlay_->Paint(mjGRID_BOTTOMLEFT, legend, nullptr, rgb, width_, height_);
    return;
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels, values, &context_);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, scenario_name_.c_str(), nullptr, &context_);
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, legend, nullptr, &context_);
}

namespace {

// Seconds of wall time, or while profiling of CPU time of the whole process (llvmpipe's
// rasterizer threads included), which a busy machine disturbs far less.
double StageClock(bool cpu) {
  timespec ts{};
  clock_gettime(cpu ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

void SceneRenderer::Render(const FrameInput& in, std::vector<unsigned char>* rgb) {
  const double t0 = StageClock(profile_);
  // Scene of the robot at q, plus floor, markers and trail.
  SetJointPositions(in.q);
  mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (parts_.floor) AddFloor();
  AddMarkers(in);
  const double t1 = StageClock(profile_);

  // Render into MuJoCo's off-screen buffer, add the lines (kBatched) or lines and text
  // (kMujoco), read back (bottom row first), flip, paint the text (kBatched).
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  if (style_ == Style::kBatched) DrawLines();
  if (parts_.overlay && style_ == Style::kMujoco) DrawOverlay(in, nullptr);
  if (profile_) glFinish();
  const double t2 = StageClock(profile_);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);

  // Flip to top row first (PNG and ffmpeg order).
  const size_t row_bytes = static_cast<size_t>(width_) * 3;
  rgb->resize(row_bytes * static_cast<size_t>(height_));
  for (int r = 0; r < height_; ++r) {
    std::memcpy(rgb->data() + static_cast<size_t>(r) * row_bytes,
                bottom_up_.data() + static_cast<size_t>(height_ - 1 - r) * row_bytes, row_bytes);
  }
  if (parts_.overlay && style_ == Style::kBatched) DrawOverlay(in, rgb->data());
  const double t3 = StageClock(profile_);
  stage_times_.scene += t1 - t0;
  stage_times_.draw += t2 - t1;
  stage_times_.read += t3 - t2;
  ++stage_times_.frames;
}

}  // namespace augtask
