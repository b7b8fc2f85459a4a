// Camera: world↔screen round trips, the fitted view, pixel-centre rays and y-up orientation.
#include <catch2/catch.hpp>

#include <cmath>

#include "zsweep/raster/camera.hpp"

using namespace zs;

namespace {

Bounds box(const Vec3& lo, const Vec3& hi) {
  Bounds b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

}  // namespace

TEST_CASE("camera: to_screen and from_screen are inverse for both projections", "[camera]") {
  const Bounds scene = box({1e6 - 1, -2, 3}, {1e6 + 2, 5, 4});
  for (Projection p : {Projection::Orthographic, Projection::Perspective})
    for (double ry : {0.0, 37.0, -120.0})
      for (double rx : {0.0, 25.0, 89.0}) {
        CameraSpec spec;
        spec.width = 320;
        spec.height = 200;
        spec.rot_y_deg = ry;
        spec.rot_x_deg = rx;
        spec.projection = p;
        spec.zoom = 1.7;
        const Camera cam(spec, scene);
        for (const Vec3 w : {Vec3{1e6, 0, 3.5}, Vec3{1e6 + 1.5, 4, 3.1}, Vec3{1e6 - 0.5, -1.5, 3.9}}) {
          const Vec3 s = cam.to_screen(w);
          const Vec3 back = cam.from_screen(s);
          INFO("proj " << int(p) << " ry " << ry << " rx " << rx);
          REQUIRE(length(back - w) < 1e-8);
          REQUIRE(s.z > 0);  // in front of the eye plane
        }
      }
}

TEST_CASE("camera: the default view fits the bounding sphere and keeps y up", "[camera]") {
  const Bounds scene = box({-1, -1, -1}, {1, 1, 1});
  CameraSpec spec;
  spec.width = spec.height = 100;
  const Camera cam(spec, scene);
  const double r = std::sqrt(3.0);
  // The sphere's extreme points land on the image border.
  REQUIRE(cam.to_screen({r, 0, 0}).x == Approx(100.0));
  REQUIRE(cam.to_screen({-r, 0, 0}).x == Approx(0.0).margin(1e-9));
  // World up is screen up (row 0 is the top), world +x is screen right.
  REQUIRE(cam.to_screen({0, 1, 0}).y < cam.to_screen({0, -1, 0}).y);
  REQUIRE(cam.to_screen({1, 0, 0}).x > cam.to_screen({-1, 0, 0}).x);
  // The centre of the scene projects to the image centre at depth r (eye plane touches the sphere).
  const Vec3 c = cam.to_screen({0, 0, 0});
  REQUIRE(c.x == Approx(50.0));
  REQUIRE(c.y == Approx(50.0));
  REQUIRE(c.z == Approx(r));
}

TEST_CASE("camera: rotation about y by 90 degrees turns world -z into screen right", "[camera]") {
  const Bounds scene = box({-1, -1, -1}, {1, 1, 1});
  CameraSpec spec;
  spec.rot_y_deg = 90;
  const Camera cam(spec, scene);
  REQUIRE(cam.to_screen({0, 0, -1}).x > cam.to_screen({0, 0, 1}).x);
  REQUIRE(cam.to_screen({1, 0, 0}).x == Approx(cam.to_screen({0, 0, 0}).x));
}

TEST_CASE("camera: pixel-centre rays pass through the points that project there", "[camera]") {
  const Bounds scene = box({-2, -1, -3}, {2, 1, 3});
  for (Projection p : {Projection::Orthographic, Projection::Perspective}) {
    CameraSpec spec;
    spec.width = 64;
    spec.height = 48;
    spec.rot_y_deg = 30;
    spec.rot_x_deg = 10;
    spec.projection = p;
    const Camera cam(spec, scene);
    const Ray ray = cam.ray(10.5, 20.5);
    REQUIRE(length(ray.direction) == Approx(1.0));
    for (double t : {1.0, 4.0, 7.5}) {
      const Vec3 s = cam.to_screen(ray.origin + ray.direction * t);
      REQUIRE(s.x == Approx(10.5));
      REQUIRE(s.y == Approx(20.5));
    }
    // Depth grows along the ray at length_per_depth world units per unit of depth.
    const double d0 = cam.to_screen(ray.origin + ray.direction * 2.0).z;
    const double d1 = cam.to_screen(ray.origin + ray.direction * 3.0).z;
    REQUIRE(1.0 / (d1 - d0) == Approx(cam.length_per_depth(10.5, 20.5)));
  }
}
