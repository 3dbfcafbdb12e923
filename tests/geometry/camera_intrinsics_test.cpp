#include "geometry/camera_intrinsics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swoop {
namespace {

TEST(CameraIntrinsics, PinholeDeprojectMatchesHandComputedValue) {
  CameraIntrinsics k = d455_color_640x480();
  k.distortion = Distortion::none;
  // x = (400 - 323.432) / 384.879 * 2 m, y = (300 - 242.815) / 384.372 * 2 m
  const Eigen::Vector3d p = deproject(k, {400.0, 300.0}, 2.0);
  EXPECT_NEAR(p.x(), 0.397880892436324, 1e-12);
  EXPECT_NEAR(p.y(), 0.29755028982340026, 1e-12);
  EXPECT_DOUBLE_EQ(p.z(), 2.0);
}

TEST(CameraIntrinsics, InverseBrownConradyProjectMatchesHandComputedValue) {
  // rsutil.h: x,y *= 1 + k1 r^2 + k2 r^4 + k3 r^6, then tangential terms on the scaled x,y.
  const Eigen::Vector2d px = project(d455_color_640x480(), {0.3, -0.2, 1.5});
  EXPECT_NEAR(px.x(), 400.22505948922833, 1e-9);
  EXPECT_NEAR(px.y(), 191.69025173016286, 1e-9);
}

TEST(CameraIntrinsics, BrownConradyProjectMatchesHandComputedValue) {
  CameraIntrinsics k = d455_color_640x480();
  k.distortion = Distortion::brown_conrady;
  // Tangential terms use the unscaled x,y here.
  const Eigen::Vector2d px = project(k, {0.3, -0.2, 1.5});
  EXPECT_NEAR(px.x(), 400.2252058147463, 1e-9);
  EXPECT_NEAR(px.y(), 191.69015430832036, 1e-9);
}

class DistortionRoundTrip : public ::testing::TestWithParam<Distortion> {};

TEST_P(DistortionRoundTrip, DeprojectInvertsProjectAcrossTheImage) {
  CameraIntrinsics k = d455_color_640x480();
  k.distortion = GetParam();
  for (int v = 0; v < k.height_px; v += 40) {
    for (int u = 0; u < k.width_px; u += 40) {
      const Eigen::Vector3d p = deproject(k, {u, v}, 1.7);
      const Eigen::Vector2d back = project(k, p);
      EXPECT_NEAR(back.x(), u, 1e-3) << "pixel " << u << "," << v;
      EXPECT_NEAR(back.y(), v, 1e-3) << "pixel " << u << "," << v;
      EXPECT_DOUBLE_EQ(p.z(), 1.7);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, DistortionRoundTrip,
                         ::testing::Values(Distortion::none, Distortion::brown_conrady,
                                           Distortion::inverse_brown_conrady),
                         [](const auto& param_info) { return kDistortionNames.name(param_info.param); });

TEST(CameraIntrinsics, DistortionChangesOffCentreRays) {
  CameraIntrinsics plain = d455_color_640x480();
  plain.distortion = Distortion::none;
  const Eigen::Vector2d corner{10.0, 10.0};
  EXPECT_GT((pixel_to_ray(plain, corner) - pixel_to_ray(d455_color_640x480(), corner)).norm(), 1e-3);
}

TEST(CameraIntrinsics, DistortionNamesRoundTripAndUnknownNamesAreRejected) {
  for (Distortion d : {Distortion::none, Distortion::brown_conrady, Distortion::inverse_brown_conrady}) {
    EXPECT_EQ(kDistortionNames.parse(kDistortionNames.name(d)), d);
  }
  EXPECT_THROW(kDistortionNames.parse("fisheye"), std::invalid_argument);
}

TEST(CameraIntrinsics, ValidateRejectsImpossibleCameras) {
  CameraIntrinsics k = d455_color_640x480();
  EXPECT_NO_THROW(validate(k));
  k.fx_px = 0.0;
  EXPECT_THROW(validate(k), std::invalid_argument);
  k = d455_color_640x480();
  k.width_px = -1;
  EXPECT_THROW(validate(k), std::invalid_argument);
  k = d455_color_640x480();
  k.coeffs[0] = std::nan("");
  EXPECT_THROW(validate(k), std::invalid_argument);
}

}  // namespace
}  // namespace swoop
