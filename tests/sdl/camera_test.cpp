// Camera vectors: POV-Ray's defaults, closed forms of its rules, and ray directions measured
// from POV-Ray 3.7 renders with scripts/sdl-camera-probe.py (16-bit output, so 2e-4 tolerance).
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace strale::sdl::test {
namespace {

using math::Vec3;
constexpr double kPi = 3.14159265358979323846;

void expect_near(const Vec3& a, const Vec3& b, double tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

scene::Camera camera(const std::string& body) {
  return parse("camera { " + body + " }").camera;
}

// The normalised primary ray through image point (u, v), v up, as in the description's comment.
Vec3 ray(const scene::Camera& c, double u, double v) {
  return math::normalize(c.direction + c.right * u + c.up * v);
}

TEST(Camera, DefaultsArePovRays) {
  scene::Camera c = parse("sphere { 0, 1 }").camera;
  expect_near(c.location, {0, 0, 0}, 0, "location");
  expect_near(c.direction, {0, 0, 1}, 0, "direction");
  expect_near(c.up, {0, 1, 0}, 0, "up");
  expect_near(c.right, {1.33, 0, 0}, 0, "right");
}

TEST(Camera, Ex3LookAtAndAngleClosedForm) {
  scene::Camera c = camera("location <1, 1, -7> look_at <0, 0, 0> angle 56");
  Vec3 d = math::normalize(Vec3(-1, -1, 7));
  double len = 0.5 * 1.33 / std::tan(28 * kPi / 180);
  expect_near(c.direction, d * len, 1e-12, "direction");
  Vec3 r = math::normalize(math::cross(Vec3(0, 1, 0), d)) * 1.33;
  expect_near(c.right, r, 1e-12, "right");
  expect_near(c.up, math::normalize(math::cross(d, r)), 1e-12, "up");
  EXPECT_EQ(c.angle, 56);
}

TEST(Camera, AngleUsesTheFinalRightWhateverTheOrder) {
  scene::Camera a = camera("angle 90 right 2*x");
  scene::Camera b = camera("right 2*x angle 90");
  expect_near(a.direction, {0, 0, 1}, 1e-12, "0.5*2/tan(45)");
  expect_near(a.direction, b.direction, 1e-12, "order");
}

TEST(Camera, LookAtAlongTheSkyKeepsRightAndTurnsUp) {
  // Measured: povray warns and shows +x to the right, +z up (slopemt_dat_36.pov looks down so).
  std::string warnings;
  scene::Scene s = parse_string("camera { location 22*y up y right x look_at 0 }", "cam.pov",
                                options(nullptr, &warnings));
  const scene::Camera& c = s.camera;
  EXPECT_NEAR(c.direction.y, -1, 1e-12);
  EXPECT_NEAR(c.right.x, 1, 1e-12);
  EXPECT_NEAR(c.up.z, 1, 1e-12);
  EXPECT_NEAR(c.up.y, 0, 1e-12);
  EXPECT_NE(warnings.find("cam.pov:1:45: warning: the direction to look_at is along the sky"),
            std::string::npos)
      << warnings;
}

TEST(Camera, TransformsApplyAfterLookAt) {
  scene::Camera a = camera("location <1,2,-3> rotate <10,20,30> look_at <0,0,1>");
  scene::Camera b = camera("location <1,2,-3> look_at <0,0,1> rotate <10,20,30>");
  expect_near(a.direction, b.direction, 1e-12, "direction");
  expect_near(a.location, b.location, 1e-12, "location");
}

struct Measured {
  const char* camera;
  Vec3 centre, right, top;  // POV-Ray's rays at (0,0), (1/3,0), (0,1/3)
};

// Measured with POV-Ray 3.7.0.10 (Debian) at 3x3 pixels.
const Measured kMeasured[] = {
    {"location <1,1,-7> look_at <0,0,0> angle 56",
     {-0.1400, -0.1400, 0.9802},
     {0.1988, -0.1320, 0.9711},
     {-0.1404, 0.1197, 0.9828}},
    {"location <1,2,-3> sky <0.3,1,0.2> look_at <0,0,1>",
     {-0.2182, -0.4364, 0.8729},
     {0.1853, -0.5214, 0.8329},
     {-0.1355, -0.1460, 0.9799}},
    {"location <1,2,-3> up <0,2,0> right <-1.5,0,0> direction <0,0,2> look_at <0,1,0>",
     {-0.3015, -0.3015, 0.9045},
     {-0.5226, -0.2925, 0.8008},
     {-0.3162, 0.0155, 0.9486}},
    {"location <1,2,-3> look_at <0,1,0> up <0,2,0> right <-1.5,0,0>",
     {-0.3015, -0.3015, 0.9045},
     {-0.6939, -0.2697, 0.6676},
     {-0.3038, 0.2780, 0.9113}},
    {"location <0,0,-5> angle 60 direction <0,0,5>",
     {0, 0, 1},
     {0.3592, 0, 0.9333},
     {0, 0.2780, 0.9606}},
    {"location <0,0,-5> right <2,0,0.5> up <0,1,0.3> angle 50",
     {0, 0, 1},
     {0.2700, 0, 0.9629},
     {0, 0.1428, 0.9897}},
    {"location <0,0,-5> look_at <0,0,0> sky z",
     {0, 0, 1},
     {0.4053, 0, 0.9142},
     {0, 0.3162, 0.9487}},
};

TEST(Camera, RaysMatchPovRayMeasurements) {
  for (const auto& m : kMeasured) {
    scene::Camera c = camera(m.camera);
    expect_near(ray(c, 0, 0), m.centre, 2e-4, m.camera);
    expect_near(ray(c, 1.0 / 3, 0), m.right, 2e-4, m.camera);
    expect_near(ray(c, 0, 1.0 / 3), m.top, 2e-4, m.camera);
  }
}

// Orthographic view sizes measured from POV-Ray 3.7 (hit points on the plane z = 0).
TEST(Camera, OrthographicSizing) {
  scene::Camera a = camera("orthographic location <0,0,-5>");  // look_at defaults to <0,0,1>
  EXPECT_EQ(a.kind, scene::CameraKind::Orthographic);
  EXPECT_NEAR(math::length(a.right), 7.98, 0.01);
  EXPECT_NEAR(math::length(a.up), 6.0, 0.01);
  scene::Camera b = camera("orthographic location <0,0,-5> look_at 0 angle 60");
  EXPECT_NEAR(math::length(b.right), 2 * 5 * std::tan(kPi / 6), 0.01);
  scene::Camera c = camera("orthographic location <0,0,-5> right 4*x");
  EXPECT_NEAR(math::length(c.right), 4.0, 1e-12);
  EXPECT_NEAR(math::length(c.up), 1.0, 1e-12);
}

TEST(Camera, IdentifierAndTypes) {
  auto s = parse("#declare C = camera { location <0,0,-4> look_at 0 }\ncamera { C translate x }");
  expect_near(s.camera.location, {1, 0, -4}, 1e-12, "location");
  EXPECT_EQ(camera("fisheye angle 180").kind, scene::CameraKind::Fisheye);
  EXPECT_EQ(camera("cylinder 2").cylinder_type, 2);
}

// mesh_camera: its numbers, its meshes (declared with transforms, or written out) and smooth.
TEST(Camera, MeshCameraKeepsItsMeshes) {
  scene::Scene sc = parse(
      "#declare M = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } triangle { <1,0,0>, <1,1,0>, "
      "<0,1,0> } }\n"
      "camera { mesh_camera { 4 2 0.5 mesh { M translate x } mesh { triangle { 0, x, y } } smooth "
      "} "
      "location <0, 0, -0.01> }");
  const scene::Camera& c = sc.camera;
  ASSERT_EQ(c.kind, scene::CameraKind::Mesh);
  ASSERT_TRUE(c.mesh);
  EXPECT_EQ(c.mesh->rays_per_pixel, 4);
  EXPECT_EQ(c.mesh->distribution, 2);
  EXPECT_DOUBLE_EQ(c.mesh->max_distance, 0.5);
  EXPECT_TRUE(c.mesh->smooth);
  ASSERT_EQ(c.mesh->meshes.size(), 2u);
  // A declared mesh is shared: a union holding it, with the modifiers.
  const auto& wrap = std::get<scene::Csg>(c.mesh->meshes[0]->shape);
  ASSERT_EQ(wrap.children.size(), 1u);
  EXPECT_EQ(std::get<scene::Mesh>(wrap.children[0]->shape).faces.size(), 2u);
  expect_near(c.mesh->meshes[0]->transform.point({0, 0, 0}), {1, 0, 0}, 0, "translate");
  EXPECT_EQ(std::get<scene::Mesh>(c.mesh->meshes[1]->shape).faces.size(), 1u);
  EXPECT_TRUE(sc.objects.empty());  // the camera's meshes are not scene objects
}

TEST(Camera, MeshCameraErrorsAsPovRay) {
  EXPECT_NE(error_of("camera { mesh_camera { 1 0 } }").find("at least one mesh"),
            std::string::npos);
  EXPECT_NE(error_of("camera { mesh_camera { 1 7 mesh { triangle { 0, x, y } } } }")
                .find("distribution type"),
            std::string::npos);
  EXPECT_NE(error_of("#declare S = sphere { 0, 1 }\ncamera { mesh_camera { 1 0 mesh { S } } }")
                .find("not a mesh"),
            std::string::npos);
}

}  // namespace
}  // namespace strale::sdl::test
