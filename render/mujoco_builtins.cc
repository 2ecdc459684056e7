#include "render/mujoco_builtins.h"

#include <GL/gl.h>

#include <cmath>
#include <cstdio>

namespace augtask {
namespace {

// MuJoCo 2.2's built-in list numbers (src/render/render_context.h, not in its public headers).
constexpr int kCylinderList = 3;      // mjrCYLINDER: closed, z in [-1, 1], radius 1
constexpr int kOpenCylinderList = 4;  // mjrCYLINDEROPEN: the side only
constexpr int kBoxList = 6;           // mjrBOX: [-1, 1]^3
constexpr int kNumBuiltinLists = 8;   // mjrNUM

// MuJoCo's azimuth of slice j: computed in double (mjPI), stored as float, so that the ring
// meets MuJoCo's own sphere lists at a capsule's seams vertex for vertex.
float Azimuth(int j, int slices) {
  return static_cast<float>((2.0f * mjPI * j) / static_cast<float>(slices));
}

// The side of the unit cylinder in one ring of `slices` quads: MuJoCo's cylinder() with
// nStack = 1 (same vertex order, normals radial).
void CylinderSide(int slices) {
  glBegin(GL_QUADS);
  for (int j = 0; j < slices; ++j) {
    const float a1 = Azimuth(j, slices);
    const float a2 = Azimuth(j + 1, slices);
    const float c1 = std::cos(a1), s1 = std::sin(a1), c2 = std::cos(a2), s2 = std::sin(a2);
    glNormal3f(c1, s1, 0);
    glVertex3f(c1, s1, -1);
    glNormal3f(c2, s2, 0);
    glVertex3f(c2, s2, -1);
    glNormal3f(c2, s2, 0);
    glVertex3f(c2, s2, 1);
    glNormal3f(c1, s1, 0);
    glVertex3f(c1, s1, 1);
  }
  glEnd();
}

// A cap of the unit cylinder at z = sign as one fan of `slices` triangles: MuJoCo's disk()
// with nStack = 1 (its pole triangles, same winding).
void CylinderCap(int sign, int slices) {
  const float z = static_cast<float>(sign);
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 0, z);
  for (int j = 0; j < slices; ++j) {
    const float a1 = Azimuth(j, slices);
    const float a2 = Azimuth(j + 1, slices);
    if (sign > 0) {
      glVertex3f(std::cos(a1), std::sin(a1), z);
      glVertex3f(std::cos(a2), std::sin(a2), z);
      glVertex3f(0, 0, z);
    } else {
      glVertex3f(0, 0, z);
      glVertex3f(std::cos(a2), std::sin(a2), z);
      glVertex3f(std::cos(a1), std::sin(a1), z);
    }
  }
  glEnd();
}

// The unit box, one quad a face (MuJoCo's box with numquads = 1: same faces, normals, order).
void Box() {
  glBegin(GL_QUADS);
  glNormal3f(0, 0, 1);  // top
  glVertex3f(-1, -1, 1);
  glVertex3f(1, -1, 1);
  glVertex3f(1, 1, 1);
  glVertex3f(-1, 1, 1);
  glNormal3f(0, 0, -1);  // bottom
  glVertex3f(-1, 1, -1);
  glVertex3f(1, 1, -1);
  glVertex3f(1, -1, -1);
  glVertex3f(-1, -1, -1);
  glNormal3f(1, 0, 0);  // right
  glVertex3f(1, -1, -1);
  glVertex3f(1, 1, -1);
  glVertex3f(1, 1, 1);
  glVertex3f(1, -1, 1);
  glNormal3f(-1, 0, 0);  // left
  glVertex3f(-1, -1, 1);
  glVertex3f(-1, 1, 1);
  glVertex3f(-1, 1, -1);
  glVertex3f(-1, -1, -1);
  glNormal3f(0, -1, 0);  // front
  glVertex3f(-1, -1, -1);
  glVertex3f(1, -1, -1);
  glVertex3f(1, -1, 1);
  glVertex3f(-1, -1, 1);
  glNormal3f(0, 1, 0);  // back
  glVertex3f(-1, 1, 1);
  glVertex3f(1, 1, 1);
  glVertex3f(1, 1, -1);
  glVertex3f(-1, 1, -1);
  glEnd();
}

}  // namespace

bool UseFlatBuiltins(const mjModel* model, const mjrContext& con) {
  if (mj_version() / 10 != 22 || con.rangeBuiltin != kNumBuiltinLists) return false;
  const int slices = model->vis.quality.numslices;
  glNewList(con.baseBuiltin + kCylinderList, GL_COMPILE);
  CylinderCap(-1, slices);
  CylinderSide(slices);
  CylinderCap(+1, slices);
  glEndList();
  glNewList(con.baseBuiltin + kOpenCylinderList, GL_COMPILE);
  CylinderSide(slices);
  glEndList();
  glNewList(con.baseBuiltin + kBoxList, GL_COMPILE);
  Box();
  glEndList();
  return true;
}

}  // namespace augtask
