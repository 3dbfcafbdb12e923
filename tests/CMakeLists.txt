# Unit tests per library, plus end-to-end tests that run the real `swoop` binary.
find_package(GTest REQUIRED)
find_package(Protobuf REQUIRED)
find_package(Boost 1.74 REQUIRED)  # the Foxglove server tests' own WebSocket client
include(GoogleTest)

function(swoop_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  swoop_warnings(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SWOOP_TEST_DATA_DIR="${SWOOP_DATA_DIR}"
                             SWOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  set(serial "")
  if(T_SERIAL)
    set(serial RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${serial})
endfunction()

# The drone side's libraries: built and run in the drone's build too (as aarch64 binaries under qemu,
# scripts/cross_build.sh), with the tool that prints what its codecs and cloud stage make of fixed inputs.
swoop_test(core_tests SOURCES core/clock_test.cpp core/latest_slot_test.cpp core/config_table_test.cpp core/host_port_test.cpp
           LIBS swoop_core)
swoop_test(geometry_tests SOURCES geometry/camera_intrinsics_test.cpp geometry/frames_test.cpp
           LIBS swoop_geometry)
swoop_test(wire_tests SOURCES wire/detection_message_test.cpp wire/frame_message_test.cpp wire/imagezmq_message_test.cpp
           LIBS swoop_wire swoop_wire_proto swoop_sim nlohmann_json::nlohmann_json)
swoop_test(zmq_tests SOURCES zmq/zmq_socket_test.cpp zmq/zmtp_inspector_test.cpp zmq/curve_server_session_test.cpp
           LIBS swoop_zmq swoop_cloud zmq sodium)
swoop_test(curve_tests SOURCES curve/curve_certificate_test.cpp curve/link_security_test.cpp LIBS swoop_curve swoop_cloud zmq sodium)
swoop_test(transport_tests SOURCES transport/links_test.cpp LIBS swoop_transport swoop_sim zmq)
swoop_test(recording_tests SOURCES recording/frame_recording_test.cpp recording/frame_mcap_test.cpp
           recording/mcap_writer_test.cpp LIBS swoop_recording swoop_io swoop_sim)
swoop_test(camera_tests SOURCES camera/camera_publisher_test.cpp LIBS swoop_camera swoop_transport)
swoop_test(sources_tests SOURCES sources/open_frame_source_test.cpp LIBS swoop_sources swoop_io swoop_sim)
swoop_test(bridge_tests SOURCES bridge/pose_script_test.cpp LIBS swoop_bridge)
swoop_test(rosmsg_tests SOURCES rosmsg/ros_messages_test.cpp rosmsg/message_definitions_test.cpp rosmsg/qos_test.cpp LIBS swoop_rosmsg swoop_core nlohmann_json::nlohmann_json)
add_executable(swoop-test-digests cross/digests.cpp)
swoop_warnings(swoop-test-digests)
target_include_directories(swoop-test-digests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swoop-test-digests PRIVATE swoop_codec swoop_cloud swoop_sim swoop_io swoop_vision)
# A frame's work on the drone (camera side, vision onboard), whose instructions scripts/bench_drone_work.sh counts
# on each architecture.
add_executable(swoop-test-drone-work cross/drone_work.cpp)
swoop_warnings(swoop-test-drone-work)
target_include_directories(swoop-test-drone-work PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swoop-test-drone-work PRIVATE swoop_wire swoop_sim swoop_io swoop_vision)
# The tests build tiny ONNX models with Debian's ONNX protobuf messages. Its libonnx-dev cannot be installed for
# arm64 beside amd64 (both ship /usr/lib/libonnxifi.so), so the drone's build compiles them from its onnx.proto.
if(SWOOP_DRONE_BUILD)
  set(onnx_out ${CMAKE_CURRENT_BINARY_DIR}/onnx_proto)
  add_custom_command(OUTPUT ${onnx_out}/onnx/onnx.pb.cc ${onnx_out}/onnx/onnx.pb.h
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${onnx_out}
                     COMMAND ${Protobuf_PROTOC_EXECUTABLE} --cpp_out=${onnx_out} -I/usr/include /usr/include/onnx/onnx.proto
                     DEPENDS /usr/include/onnx/onnx.proto)
  add_library(onnx_proto STATIC ${onnx_out}/onnx/onnx.pb.cc)
  target_include_directories(onnx_proto SYSTEM PUBLIC ${onnx_out})
  target_link_libraries(onnx_proto PUBLIC protobuf::libprotobuf)
  set(SWOOP_TEST_ONNX_DEFINITIONS ONNX_NAMESPACE=onnx)
else()
  set(SWOOP_TEST_ONNX_DEFINITIONS ONNX_ML=1 ONNX_NAMESPACE=onnx)
endif()

# What the vision server links, run in the drone's build too (a fully onboard set-up), less what compares with
# Open3D (not in that build: *_reference_tests below).
swoop_test(cloud_tests SOURCES cloud/point_cloud_test.cpp cloud/rgbd_to_cloud_test.cpp cloud/principal_axes_test.cpp
           cloud/euclidean_clusters_test.cpp LIBS swoop_cloud swoop_io)
swoop_test(grasp_tests SOURCES grasp/centre_estimate_test.cpp grasp/grasp_steps_test.cpp LIBS swoop_grasp swoop_io swoop_sim)
swoop_test(inference_tests SOURCES inference/network_test.cpp
           LIBS swoop_inference swoop_io onnx_proto protobuf::libprotobuf)
target_compile_definitions(inference_tests PRIVATE ${SWOOP_TEST_ONNX_DEFINITIONS})
swoop_test(segmentation_tests SOURCES segmentation/instance_test.cpp segmentation/geometric_segmenter_test.cpp
           segmentation/mask_rcnn_segmenter_test.cpp segmentation/yolo_seg_segmenter_test.cpp
           segmentation/yolox_detector_test.cpp segmentation/depth_mask_test.cpp segmentation/detection_fusion_test.cpp
           segmentation/detect_then_track_test.cpp segmentation/clutter_test.cpp
           segmentation/support_planes_test.cpp segmentation/creases_test.cpp segmentation/object_clusters_test.cpp
           segmentation/cluster_scoring_test.cpp segmentation/target_rules_test.cpp
           segmentation/prompted_mask_model_test.cpp segmentation/prompted_fusion_test.cpp
           segmentation/colour_split_test.cpp segmentation/detection_passes_test.cpp
           segmentation/prompted_track_test.cpp
           LIBS swoop_segmentation swoop_io swoop_sim opencv_imgproc onnx_proto protobuf::libprotobuf)
target_compile_definitions(segmentation_tests PRIVATE ${SWOOP_TEST_ONNX_DEFINITIONS})
swoop_test(foxglove_tests SOURCES foxglove/foxglove_protocol_test.cpp foxglove/foxglove_server_test.cpp
           LIBS swoop_foxglove Boost::headers nlohmann_json::nlohmann_json)
swoop_test(vision_tests SOURCES vision/overlay_test.cpp vision/view_messages_test.cpp vision/view_token_test.cpp vision/reply_policy_test.cpp vision/target_smoother_test.cpp vision/pose_history_test.cpp vision/latency_test.cpp vision/vision_config_test.cpp
           vision/support_up_test.cpp vision/workspace_test.cpp vision/run_recorder_test.cpp vision/range_test.cpp vision/server_parts_test.cpp
           LIBS swoop_vision swoop_sim)
swoop_test(ros2_tests SOURCES ros2/dds_node_test.cpp ros2/pose_topic_test.cpp LIBS swoop_ros2 swoop_core nlohmann_json::nlohmann_json)
if(SWOOP_DRONE_BUILD)
  return()
endif()
swoop_test(cloud_reference_tests SOURCES cloud/voxel_downsample_test.cpp cloud/radius_outlier_removal_test.cpp
           cloud/real_data_equivalence_test.cpp LIBS swoop_cloud swoop_io swoop_reference)
swoop_test(grasp_reference_tests SOURCES grasp/grasp_planner_test.cpp grasp/real_data_plan_test.cpp
           LIBS swoop_grasp swoop_io swoop_sim swoop_reference)
# The QEMU plugin that counts an emulated program's instructions (for the aarch64 side of that benchmark).
enable_language(C)
add_library(swoop-qemu-insn-count MODULE cross/qemu_insn_count.c)

swoop_test(io_tests SOURCES io/json_config_test.cpp io/image_io_test.cpp io/cloud_io_test.cpp
           LIBS swoop_io swoop_sim opencv_imgcodecs Open3D::Open3D)
swoop_test(codec_tests SOURCES codec/compressed_depth_test.cpp codec/depth_codec_test.cpp codec/image_codec_test.cpp LIBS swoop_codec swoop_io swoop_sim opencv_imgcodecs opencv_imgproc)
swoop_test(sim_tests SOURCES sim/synthetic_scene_test.cpp sim/farther_view_test.cpp sim/shapes_test.cpp sim/scene_render_test.cpp
           LIBS swoop_sim swoop_cloud swoop_segmentation opencv_imgproc)
swoop_test(app_tests SOURCES app/swoop_cli_test.cpp LIBS swoop_io swoop_sim swoop_segmentation nlohmann_json::nlohmann_json)
target_compile_definitions(app_tests PRIVATE SWOOP_EXE="$<TARGET_FILE:swoop>"
                           SWOOP_CAMERA_EXE="$<TARGET_FILE:swoop-camera>" SWOOP_BENCH_EXE="$<TARGET_FILE:swoop-bench>")
add_dependencies(app_tests swoop swoop-camera swoop-bench swoop-vision)

# A second DDS implementation for the ROS 2 tests: Debian's Cyclone DDS (the DDS under rmw_cyclonedds), with the
# ROS 2 message types as rosidl writes them for DDS.
find_package(CycloneDDS REQUIRED)
enable_language(C)
idlc_generate(TARGET swoop_test_ros2_idl FILES cyclone/ros2_messages.idl DEFAULT_EXTENSIBILITY final)
add_executable(swoop-test-cyclone-peer cyclone/cyclone_peer.cpp)
target_link_libraries(swoop-test-cyclone-peer PRIVATE swoop_test_ros2_idl CycloneDDS::ddsc nlohmann_json::nlohmann_json)

# The three processes (camera, vision, bridge) started for real and talking over loopback.
swoop_test(system_tests SOURCES system/three_process_test.cpp system/live_view_test.cpp system/ros2_topics_test.cpp
           system/ros2_cyclone_test.cpp system/wifi_links_test.cpp system/cross_arch_test.cpp
           LIBS swoop_camera swoop_sources swoop_vision swoop_transport swoop_wire_proto onnx_proto protobuf::libprotobuf)
target_compile_definitions(system_tests PRIVATE ${SWOOP_TEST_ONNX_DEFINITIONS})
target_compile_definitions(system_tests PRIVATE SWOOP_EXE="$<TARGET_FILE:swoop>"
                           SWOOP_CAMERA_EXE="$<TARGET_FILE:swoop-camera>"
                           SWOOP_VISION_EXE="$<TARGET_FILE:swoop-vision>"
                           SWOOP_CYCLONE_PEER_EXE="$<TARGET_FILE:swoop-test-cyclone-peer>"
                           SWOOP_DIGESTS_EXE="$<TARGET_FILE:swoop-test-digests>")
add_dependencies(system_tests swoop swoop-camera swoop-test-cyclone-peer swoop-test-digests)
swoop_test(eval_tests SOURCES eval/localization_test.cpp LIBS swoop_eval)

# The documentation's runnable blocks and quoted help, run against this build. The blocks use the default ports
# (a user's commands): never beside another test.
swoop_test(docs_tests SERIAL SOURCES docs/docs_test.cpp LIBS swoop_cloud)
target_compile_definitions(docs_tests PRIVATE SWOOP_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(docs_tests swoop swoop-full swoop-vision swoop-camera)
