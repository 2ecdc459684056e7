#pragma once

#include <mujoco/mujoco.h>

namespace augtask {

/// MuJoCo 2.2 draws its built-in cylinder and box from display lists made in
/// mjr_makeContext, subdivided for per-vertex lighting: a cylinder is numstacks (16) rings
/// of numslices (28) quads on its side and numstacks/2 rings on each cap, about 1,700
/// triangles, and a box 6 × numquads² (96) quads. In llvmpipe each of those triangles
/// costs setup and binning whatever its size: the 14 cylinders of puma7.urdf were about
/// 3.5 ms of a 10.5 ms frame at 640x480 with 4x MSAA (render/README.md).
///
/// This replaces the cylinder (closed and open) and box lists of `con` with the same
/// surfaces in one ring: the same vertices on every silhouette (numslices around), the
/// same normals, the same winding; only the interpolation of the specular highlight along a
/// side changes (MuJoCo's local-viewer lighting is per vertex). Measured on frames of a
/// synthetic puma7 run at 640x480: 0.01-0.4% of pixels differ, by at most 6 levels of 255 but
/// for single edge pixels (tests SceneRendererStyles.*). Spheres and capsule ends keep
/// MuJoCo's lists.
///
/// The list numbers are MuJoCo 2.2's own (render_context.h: mjrCYLINDER = 3,
/// mjrCYLINDEROPEN = 4, mjrBOX = 6 of mjrNUM = 8); with any other version, or a context whose
/// built-in range is not 8 lists, nothing is replaced and false is returned.
/// Precondition: the context's GL context is current.
bool UseFlatBuiltins(const mjModel* model, const mjrContext& con);

}  // namespace augtask
