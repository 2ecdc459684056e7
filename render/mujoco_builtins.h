#pragma once

#include <mujoco/mujoco.h>

namespace augtask {

/// MuJoCo 2.2 draws its built-in cylinder and box from display lists made in
/// mjr_makeContext, subdivided for per-vertex lighting: a cylinder is numstacks (16) rings
/// of numslices (28) quads on its side and numstacks/2 rings on each cap, about 1,700
/// triangles, and a box 6 × numquads² (96) quads. In llvmpipe each of those triangles
/// costs setup and binning whatever its size: the 14 cylinders of puma7.urdf were about
/// 3.5 ms of a 10.5 ms frame at 640x480 with 4x MSAA (docs/validation.md "Rendering").
///
/// This replaces the cylinder (closed and open) and box lists of `con` with the same
/// surfaces in one ring: the same vertices on every silhouette (numslices around), the
/// same normals, the same winding; only the interpolation of the specular highlight along a
/// side changes (MuJoCo's local-viewer lighting is per vertex). In the frames of the tests
/// SceneRendererStyles.* it changes no pixel that the tests can tell from the batched lines'
/// edges; an offline comparison of puma7 frames with only this change (2026-12-15) found
/// 0.01-0.4% of pixels differing, by at most 6 levels of 255 but for single edge pixels. The lists
/// are MuJoCo's for every geom that calls them: cylinders, capsule sides (between MuJoCo's own
/// half-sphere lists), boxes, arrows' shafts and the skybox (off here). Spheres and capsule ends
/// keep MuJoCo's lists. The highlight argument holds for directional lights, the only light here
/// (the headlight; the URDFs have none): point and spot lights would also lose attenuation detail
/// along a side.
///
/// The list numbers are MuJoCo 2.2's own (render_context.h: mjrCYLINDER = 3,
/// mjrCYLINDEROPEN = 4, mjrBOX = 6 of mjrNUM = 8); with any other version, or a context whose
/// built-in range is not 8 lists, nothing is replaced and false is returned.
/// Precondition: the context's GL context is current.
bool UseFlatBuiltins(const mjModel* model, const mjrContext& con);

}  // namespace augtask
