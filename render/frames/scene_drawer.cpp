#include "render/frames/scene_drawer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "render/frames/unit_sphere.h"

namespace spudsim {

namespace {

// An icosphere of subdivision s approximates the sphere's outline within r (1 - cos(a_s / 2)), a_s the
// angle an edge subtends: 0.038 r (s = 1), 0.0095 r (2), 0.0024 r (3). Up to these radii on screen
// (pixels) that is under 0.8 pixel, about the jag of an outline drawn without antialiasing:
constexpr double kLevel1MaxPixels = 20.0, kLevel2MaxPixels = 80.0;
constexpr double kFeatureEdgeCos = 0.866;  // edges whose faces meet at more than 30 degrees are drawn

Vec3 face_normal(const TriangleMesh& m, const std::array<int, 3>& t) {
  const Vec3& a = m.vertices[std::size_t(t[0])];
  const Vec3 n = (m.vertices[std::size_t(t[1])] - a).cross(m.vertices[std::size_t(t[2])] - a);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::UnitZ();
}

unsigned compile_sphere(int subdivisions) {
  const UnitSphere s = unit_sphere(subdivisions);
  const unsigned list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (const auto& t : s.triangles)
    for (const int i : t) {
      const Vec3& v = s.vertices[std::size_t(i)];
      glNormal3d(v.x(), v.y(), v.z());  // on a unit sphere the normal is the position
      glVertex3d(v.x(), v.y(), v.z());
    }
  glEnd();
  glEndList();
  return list;
}

unsigned compile_faces(const TriangleMesh& m) {
  const unsigned list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (const auto& t : m.triangles) {
    const Vec3 n = face_normal(m, t);  // flat: the parts are sheets and boxes, not smooth surfaces
    glNormal3d(n.x(), n.y(), n.z());
    for (const int i : t) glVertex3dv(m.vertices[std::size_t(i)].data());
  }
  glEnd();
  glEndList();
  return list;
}

// Smooth: each vertex's normal the area-weighted mean of its faces' (the cross products, unnormalised).
unsigned compile_surface(const TriangleMesh& m) {
  std::vector<Vec3> normals(m.vertices.size(), Vec3::Zero());
  for (const auto& t : m.triangles) {
    const Vec3& a = m.vertices[std::size_t(t[0])];
    const Vec3 n = (m.vertices[std::size_t(t[1])] - a).cross(m.vertices[std::size_t(t[2])] - a);
    for (const int i : t) normals[std::size_t(i)] += n;
  }
  const unsigned list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (const auto& t : m.triangles)
    for (const int i : t) {
      glNormal3dv(normals[std::size_t(i)].data());  // GL_NORMALIZE makes it unit
      glVertex3dv(m.vertices[std::size_t(i)].data());
    }
  glEnd();
  glEndList();
  return list;
}

// Boundary edges and edges between faces meeting at a crease: the outline a drawing of the part shows.
unsigned compile_edges(const TriangleMesh& m) {
  std::map<std::pair<int, int>, std::vector<Vec3>> faces_of_edge;  // std::map: a fixed drawing order
  for (const auto& t : m.triangles)
    for (std::size_t k = 0; k < 3; ++k) faces_of_edge[std::minmax(t[k], t[(k + 1) % 3])].push_back(face_normal(m, t));
  const unsigned list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_LINES);
  for (const auto& [edge, normals] : faces_of_edge) {
    bool feature = normals.size() != 2;
    for (std::size_t i = 1; i < normals.size() && !feature; ++i)
      feature = std::abs(normals[0].dot(normals[i])) < kFeatureEdgeCos;
    if (!feature) continue;
    glVertex3dv(m.vertices[std::size_t(edge.first)].data());
    glVertex3dv(m.vertices[std::size_t(edge.second)].data());
  }
  glEnd();
  glEndList();
  return list;
}

// Draws display list `list`, made in a body's own frame, at the body's pose.
void call_at_pose(unsigned list, const Pose& pose) {
  const Eigen::Affine3d m = Eigen::Translation3d(pose.position) * pose.orientation;
  glPushMatrix();
  glMultMatrixd(m.matrix().data());
  glCallList(list);
  glPopMatrix();
}

void set_lights() {
  // Directions towards the lights in eye coordinates (w = 0), set under an identity modelview so they
  // stay fixed to the camera.
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  // Ambient + key + fill stay below 1 for a surface facing the camera (0.22 + 0.62 x 0.70 + 0.22 x 0.70 =
  // 0.81), so a pure map colour such as the slow end's blue is not clipped flat.
  const GLfloat key_dir[] = {-0.45f, 0.55f, 0.70f, 0.0f}, key[] = {0.62f, 0.62f, 0.62f, 1.0f};
  const GLfloat fill_dir[] = {0.60f, -0.35f, 0.70f, 0.0f}, fill[] = {0.22f, 0.22f, 0.22f, 1.0f};
  const GLfloat ambient[] = {0.22f, 0.22f, 0.22f, 1.0f}, none[] = {0.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat specular[] = {0.25f, 0.25f, 0.25f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, key_dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glLightfv(GL_LIGHT1, GL_SPECULAR, none);
  glLightfv(GL_LIGHT1, GL_AMBIENT, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // mesh windings vary; a sheet is lit from either side
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
}

}  // namespace

SceneDrawer::SceneDrawer(const ResultsGeometry& geometry) : geometry_(geometry) {
  for (const int level : {1, 2, 3}) sphere_lists_.push_back(compile_sphere(level));
  for (const TemplateShape& t : geometry.templates)
    surface_lists_.push_back(t.surface.triangles.empty() ? 0u : compile_surface(t.surface));
  for (const PartShape& p : geometry.parts) {
    face_lists_.push_back(compile_faces(p.mesh));
    edge_lists_.push_back(compile_edges(p.mesh));
  }
}

SceneDrawer::~SceneDrawer() {
  for (const unsigned l : sphere_lists_) glDeleteLists(l, 1);
  for (const unsigned l : surface_lists_)
    if (l != 0) glDeleteLists(l, 1);
  for (const unsigned l : face_lists_) glDeleteLists(l, 1);
  for (const unsigned l : edge_lists_) glDeleteLists(l, 1);
}

// The frame in order: the view, the potatoes (opaque, first), the parts (edges, then faces blended over
// the potatoes), the polylines (last, over everything).
void SceneDrawer::draw(const FrameState& frame, const std::vector<Rgb>& colours, const Camera& camera,
                       const ClipRange& clip, int width, int height, const DrawStyle& style,
                       const std::vector<Polyline>& lines) const {
  set_up_view(camera, clip, width, height, style);
  draw_potatoes(frame, colours, camera, height);
  draw_parts(frame, style);
  draw_lines(lines, style);
}

void SceneDrawer::set_up_view(const Camera& camera, const ClipRange& clip, int width, int height,
                              const DrawStyle& style) const {
  const double aspect = double(width) / height;
  glClearColor(GLfloat(style.background.r), GLfloat(style.background.g), GLfloat(style.background.b), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);  // Gouraud
  glDisable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  const Mat4 projection = projection_matrix(camera, aspect, clip);
  glLoadMatrixd(projection.data());  // Eigen stores column-major, as OpenGL expects
  set_lights();
  glMatrixMode(GL_MODELVIEW);
  const Mat4 view = view_matrix(camera);
  glLoadMatrixd(view.data());
}

void SceneDrawer::draw_potatoes(const FrameState& frame, const std::vector<Rgb>& colours, const Camera& camera,
                                int height) const {
  // Potatoes: opaque, drawn first so that see-through parts blend over them.
  glEnable(GL_LIGHTING);
  // The unit sphere is scaled per sphere: normals are renormalised after the modelview transform
  // (GL_RESCALE_NORMAL, the cheaper fix for uniform scales, left llvmpipe's small spheres unevenly lit).
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat potato_specular[] = {0.3f, 0.3f, 0.3f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, potato_specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  const auto sphere_list = [&](const Vec3& centre, double radius) {
    const double pixels = radius * pixels_per_metre(camera, height, centre);
    return sphere_lists_[pixels < kLevel1MaxPixels ? 0 : pixels < kLevel2MaxPixels ? 1 : 2];
  };
  for (std::size_t i = 0; i < frame.position.size(); ++i) {
    const Rgb& c = colours[i];
    glColor4d(c.r, c.g, c.b, 1.0);
    const Pose pose{frame.position[i], frame.orientation[i]};
    const std::size_t k = std::size_t(frame.template_id[i]);
    if (surface_lists_[k] != 0) {
      call_at_pose(surface_lists_[k], pose);
      continue;
    }
    for (const Sphere& s : geometry_.templates[k].spheres) {
      const Vec3 centre = pose.to_world(s.centre);
      glPushMatrix();
      glTranslated(centre.x(), centre.y(), centre.z());
      glScaled(s.radius, s.radius, s.radius);
      glCallList(sphere_list(centre, s.radius));
      glPopMatrix();
    }
  }
}

void SceneDrawer::draw_parts(const FrameState& frame, const DrawStyle& style) const {
  // Part edges, unlit and opaque; then the faces of the moving parts (blended, writing depth) and of the
  // static ones (blended, not writing depth, so what lies behind a see-through wall still shows), all
  // pulled back a little in depth so the edges on them are not half hidden.
  const GLfloat no_specular[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, no_specular);
  enum Which { kAll, kMoving, kStatic };
  const auto each_part = [&](const std::vector<unsigned>& lists, Which which) {
    for (std::size_t k = 0; k < lists.size() && k < frame.parts.size(); ++k) {
      const bool moves = geometry_.parts[k].moves;
      if ((which == kMoving && !moves) || (which == kStatic && moves)) continue;
      call_at_pose(lists[k], frame.parts[k]);
    }
  };
  glDisable(GL_LIGHTING);
  glLineWidth(GLfloat(style.edge_width));
  glColor4d(style.edge_colour.r, style.edge_colour.g, style.edge_colour.b, 1.0);
  each_part(edge_lists_, kAll);

  if (style.part_opacity > 0.0) {  // 0: edges only, for every part
    glEnable(GL_LIGHTING);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const Rgb& m = style.moving_part_colour;
    glColor4d(m.r, m.g, m.b, std::max(style.part_opacity, style.moving_part_opacity));
    each_part(face_lists_, kMoving);
    glDepthMask(style.part_opacity < 1.0 ? GL_FALSE : GL_TRUE);
    glColor4d(style.part_colour.r, style.part_colour.g, style.part_colour.b, style.part_opacity);
    each_part(face_lists_, kStatic);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
}

void SceneDrawer::draw_lines(const std::vector<Polyline>& lines, const DrawStyle& style) const {
  // Polylines last, unlit, at full colour: the static walls wrote no depth, so lines behind them show.
  glDisable(GL_LIGHTING);
  glLineWidth(GLfloat(style.line_width));
  for (const Polyline& l : lines) {
    glBegin(GL_LINE_STRIP);
    for (std::size_t i = 0; i < l.points.size() && i < l.colours.size(); ++i) {
      glColor4d(l.colours[i].r, l.colours[i].g, l.colours[i].b, 1.0);
      glVertex3dv(l.points[i].data());
    }
    glEnd();
    if (l.dot_size > 0.0) {
      glPointSize(GLfloat(l.dot_size));
      glBegin(GL_POINTS);
      for (std::size_t i = 0; i < l.points.size() && i < l.colours.size(); ++i) {
        glColor4d(l.colours[i].r, l.colours[i].g, l.colours[i].b, 1.0);
        glVertex3dv(l.points[i].data());
      }
      glEnd();
    }
  }
}

}  // namespace spudsim
