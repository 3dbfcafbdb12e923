#include "io/cloud_io.h"

#include <gtest/gtest.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/io/PointCloudIO.h>
#include <open3d/io/TriangleMeshIO.h>
#include <open3d/utility/Logging.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/mesh_io.h"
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
  std::ofstream(dir / "odd_size.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 3\nTYPE F F U\nCOUNT 1 1 1\n"
                                         "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n0123456789ab";
  EXPECT_EQ(test::error_code_of([&] { read_point_cloud((dir / "odd_size.pcd").string()); }),
            ErrorCode::unreadable_file);
  // Headers that claim more than the data holds are refused before anything that size is allocated.
  std::ofstream(dir / "many_ascii.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                           "WIDTH 2000000000\nHEIGHT 1\nPOINTS 2000000000\nDATA ascii\n1 2 3\n";
  EXPECT_EQ(test::error_code_of([&] { read_point_cloud((dir / "many_ascii.pcd").string()); }),
            ErrorCode::unreadable_file);
  {
    std::ofstream forged(dir / "forged_lzf.pcd", std::ios::binary);
    forged << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100000000\nHEIGHT 1\n"
              "POINTS 100000000\nDATA binary_compressed\n";
    const std::uint32_t sizes[2] = {4, 1200000000};  // 4 compressed bytes said to hold 1.2 GB
    forged.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
    forged.write("\0abc", 4);
  }
  std::string why;
  EXPECT_EQ(test::error_code_of([&] { read_point_cloud((dir / "forged_lzf.pcd").string()); }, &why),
            ErrorCode::unreadable_file);
  EXPECT_NE(why.find("more data declared than LZF can hold"), std::string::npos) << why;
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

// Open3D 0.16's reading of the same file: points and colours with non-finite points dropped.
PointCloud open3d_read(const std::string& path) {
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  open3d::geometry::PointCloud o3d;
  EXPECT_TRUE(open3d::io::ReadPointCloud(path, o3d, {"auto", true, true, false})) << path;
  PointCloud cloud;
  cloud.points_m = o3d.points_;
  for (const auto& c : o3d.colors_) cloud.colors_rgb.push_back(c.cast<float>());
  return cloud;
}

void expect_same_cloud(const PointCloud& ours, const PointCloud& theirs, const std::string& what) {
  ASSERT_EQ(ours.size(), theirs.size()) << what;
  ASSERT_EQ(ours.colors_rgb.size(), theirs.colors_rgb.size()) << what;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    ASSERT_EQ(ours.points_m[i], theirs.points_m[i]) << what << " point " << i;
    if (ours.has_colors()) {
      ASSERT_EQ(ours.colors_rgb[i], theirs.colors_rgb[i]) << what << " colour " << i;
    }
  }
}

// Every cloud file of the recordings (PCD binary and binary_compressed, with and without colour) reads to exactly
// Open3D's points and colours.
TEST(CloudIo, EveryRealCloudReadsAsOpen3DReadsIt) {
  SWOOP_SKIP_WITHOUT_DATA();
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::data_dir())) {
    if (entry.path().extension() != ".pcd") continue;
    const std::string path = entry.path().string();
    expect_same_cloud(read_point_cloud(path), open3d_read(path), path);
    ++files;
  }
  EXPECT_GE(files, 17u);
}

// What Open3D writes (PLY ascii and binary, PCD ascii, binary and compressed) we read as it does, and what we
// write Open3D reads back.
TEST(CloudIo, FilesOpen3DWritesAndReadsRoundTrip) {
  const auto dir = test::temp_dir("cloud_io_open3d");
  const PointCloud cloud = test::random_cloud(500, 7);
  open3d::geometry::PointCloud o3d;
  o3d.points_ = cloud.points_m;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    o3d.colors_.emplace_back(static_cast<double>(i % 256) / 255.0, 0.5, 1.0);
  for (const auto& [name, ascii, compressed] : {std::tuple{"a.ply", true, false},
                                                {"b.ply", false, false},
                                                {"c.pcd", true, false},
                                                {"d.pcd", false, false},
                                                {"e.pcd", false, true}}) {
    const std::string path = (dir / name).string();
    ASSERT_TRUE(open3d::io::WritePointCloud(path, o3d, {ascii, compressed}));
    expect_same_cloud(read_point_cloud(path), open3d_read(path), path);
  }
  PointCloud coloured = cloud;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    coloured.colors_rgb.emplace_back(static_cast<float>(i % 256) / 255.0f, 128.0f / 255.0f, 1.0f);
  for (const char* name : {"ours.ply", "ours.pcd"}) {
    const std::string path = (dir / name).string();
    write_point_cloud(path, coloured);
    const PointCloud theirs = open3d_read(path);
    const PointCloud back = read_point_cloud(path);
    expect_same_cloud(back, theirs, path);
    ASSERT_EQ(back.size(), coloured.size());
    const double tolerance = std::string(name).ends_with(".pcd") ? 1e-6 : 0.0;  // PCD holds float x y z
    for (std::size_t i = 0; i < back.size(); ++i) {
      EXPECT_LE((back.points_m[i] - coloured.points_m[i]).norm(), tolerance);
      EXPECT_LE((back.colors_rgb[i] - coloured.colors_rgb[i]).norm(), 1e-6f);
    }
  }
}

TEST(CloudIo, MeshesReadAsOpen3DReadsThem) {
  const auto dir = test::temp_dir("mesh_io");
  std::ofstream(dir / "quad.obj") << "# a square of two triangles, one face as a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\n"
                                     "v 0 1 0\nf 1/1/1 2/2/2 3/3/3 4/4/4\n";
  const MeshData obj = read_triangle_mesh((dir / "quad.obj").string());
  ASSERT_EQ(obj.triangles.size(), 2u);
  EXPECT_EQ(obj.triangles[1], Eigen::Vector3i(0, 2, 3));
  open3d::geometry::TriangleMesh mesh;
  mesh.vertices_ = obj.vertices;
  mesh.triangles_ = obj.triangles;
  for (const bool ascii : {true, false}) {
    const std::string path = (dir / (ascii ? "ascii.ply" : "binary.ply")).string();
    ASSERT_TRUE(open3d::io::WriteTriangleMesh(path, mesh, ascii));
    const MeshData ours = read_triangle_mesh(path);
    EXPECT_EQ(ours.vertices, mesh.vertices_) << path;
    EXPECT_EQ(ours.triangles, mesh.triangles_) << path;
  }
  std::ofstream(dir / "bad_face.obj") << "v 0 0 0\nf 1 2 3\n";
  std::ofstream(dir / "huge_index.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n";
  EXPECT_EQ(test::error_code_of([&] { read_triangle_mesh((dir / "huge_index.obj").string()); }),
            ErrorCode::unsupported_format);
  EXPECT_EQ(test::error_code_of([&] { read_triangle_mesh((dir / "bad_face.obj").string()); }),
            ErrorCode::unsupported_format);
}

TEST(CloudIo, DamagedCompressedPcdIsANamedError) {
  const auto dir = test::temp_dir("bad_pcd");
  open3d::geometry::PointCloud o3d;
  o3d.points_ = test::random_cloud(300, 3).points_m;
  const std::string path = (dir / "z.pcd").string();
  ASSERT_TRUE(open3d::io::WritePointCloud(path, o3d, {false, true}));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at : {bytes.size() - 40, bytes.size() / 2 + 200}) {
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x5A);
    std::ofstream(dir / "damaged.pcd", std::ios::binary) << damaged;
    try {
      const PointCloud read = read_point_cloud((dir / "damaged.pcd").string());
      EXPECT_EQ(read.size(), 300u) << "a damaged byte that still decodes must still give every point";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::unreadable_file) << e.what();
    }
  }
  std::ofstream(dir / "cut.pcd", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  EXPECT_EQ(test::error_code_of([&] { read_point_cloud((dir / "cut.pcd").string()); }), ErrorCode::unreadable_file);
}

}  // namespace
}  // namespace swoop
