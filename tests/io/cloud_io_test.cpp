#include "io/cloud_io.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "support/test_data.h"

namespace swoop {
namespace {

TEST(CloudIo, PlyRoundTripKeepsPointsAndColours) {
  const auto dir = test::temp_dir("cloud_io");
  PointCloud cloud;
  cloud.points_m = {{0.1, 0.2, 1.0}, {-0.3, 0.0, 2.5}};
  cloud.colors_rgb = {{1, 0, 0}, {0, 0.5f, 1}};
  write_point_cloud((dir / "c.ply").string(), cloud);
  const PointCloud back = read_point_cloud((dir / "c.ply").string());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR((back.points_m[1] - cloud.points_m[1]).norm(), 0.0, 1e-6);
  ASSERT_TRUE(back.has_colors());
  EXPECT_NEAR(back.colors_rgb[1].y(), 0.5f, 0.01f);
  const PointCloud flipped = read_point_cloud((dir / "c.ply").string(), true);
  EXPECT_NEAR(flipped.points_m[0].z(), -1.0, 1e-6);
}

TEST(CloudIo, BadFilesGiveNamedErrors) {
  const auto dir = test::temp_dir("bad_clouds");
  EXPECT_THROW(read_point_cloud((dir / "absent.pcd").string()), Error);
  std::ofstream(dir / "junk.pcd") << "this is not a point cloud\n";
  try {
    read_point_cloud((dir / "junk.pcd").string());
    ADD_FAILURE() << "junk accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::unreadable_file);
    EXPECT_NE(std::string(e.what()).find("junk.pcd"), std::string::npos);
  }
  std::ofstream(dir / "header_only.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                            "WIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\n";
  EXPECT_THROW(read_point_cloud((dir / "header_only.pcd").string()), Error);
}

TEST(CloudIo, ReadsEveryRealCloud) {
  SWOOP_SKIP_WITHOUT_DATA();
  for (const char* name : {"/d455_detectron_realsense/clouds/pointcloud_bottle_5.pcd",
                           "/rgbd_6dof_graspnet/mustard_object_pc.pcd", "/rgbd_pcl_kinect/test/milk_color.pcd"}) {
    const PointCloud cloud = read_point_cloud(test::data_dir() + name);
    EXPECT_GT(cloud.size(), 100u) << name;
  }
  // The original saved its clouds with every axis negated: z < 0 until flipped back.
  const PointCloud bottle =
      read_point_cloud(test::data_dir() + "/d455_detectron_realsense/clouds/pointcloud_bottle_5.pcd", true);
  EXPECT_EQ(bottle.size(), 195u);
  for (const auto& p : bottle.points_m) EXPECT_GT(p.z(), 0.0);
}

}  // namespace
}  // namespace swoop
