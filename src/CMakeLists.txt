# One library per concept (docs/layout.md); cmake/layers.cmake holds their layers.
swoop_library(core core/error.cpp core/memory.cpp core/config_table.cpp core/host_port.cpp)
target_link_libraries(swoop_core PUBLIC nlohmann_json::nlohmann_json)

find_library(ZSTD_LIBRARY zstd REQUIRED)  # the depth codec and MCAP chunks
find_package(ZLIB REQUIRED)               # MCAP's CRC-32
find_package(Protobuf REQUIRED)

swoop_library(geometry geometry/camera_intrinsics.cpp geometry/euler.cpp geometry/mounting.cpp geometry/ray_table.cpp)
target_link_libraries(swoop_geometry PUBLIC swoop_core Eigen3::Eigen)

swoop_library(io io/json_config.cpp io/image_io.cpp io/cloud_io.cpp io/pcd_file.cpp io/ply_file.cpp io/mesh_io.cpp
              io/real_data.cpp)
target_link_libraries(swoop_io PUBLIC swoop_geometry swoop_cloud nlohmann_json::nlohmann_json opencv_core
                      PRIVATE swoop_codec TIFF::TIFF opencv_imgproc)
target_compile_definitions(swoop_io PRIVATE SWOOP_DEFAULT_DATA_DIR="${SWOOP_DATA_DIR}")

swoop_library(cloud cloud/point_cloud.cpp cloud/grid_key.cpp cloud/rgbd_to_cloud.cpp cloud/voxel_downsample.cpp cloud/radius_outlier_removal.cpp
              cloud/principal_axes.cpp cloud/euclidean_clusters.cpp cloud/cloud_pipeline.cpp)
target_link_libraries(swoop_cloud PUBLIC swoop_geometry opencv_core PRIVATE opencv_imgproc)

# Lossy colour and lossless depth codecs for the camera -> vision stream.
find_package(JPEG REQUIRED)
find_package(PNG REQUIRED)
find_package(TIFF REQUIRED)
swoop_library(codec codec/image_header.cpp codec/depth_codec.cpp codec/compressed_depth.cpp codec/color_codec.cpp codec/jpeg_codec.cpp codec/png_codec.cpp codec/decode_limits.cpp)
target_link_libraries(swoop_codec PUBLIC swoop_core opencv_core PRIVATE PNG::PNG JPEG::JPEG ${ZSTD_LIBRARY})

# The bytes on each wire, without a socket: the bridge's Vision.Detection (byte-compatible with the original),
# swoop's native frames, imagezmq's messages; and the receiver interface every frame transport implements.
protobuf_generate_cpp(WIRE_PROTO_SRCS WIRE_PROTO_HDRS wire/proto/vision_detection.proto wire/proto/frame_header.proto)
add_library(swoop_wire_proto STATIC ${WIRE_PROTO_SRCS})
target_include_directories(swoop_wire_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(swoop_wire_proto PUBLIC protobuf::libprotobuf)
swoop_library(wire wire/detection_message.cpp wire/frame_message.cpp wire/imagezmq_message.cpp)
target_link_libraries(swoop_wire PUBLIC swoop_geometry swoop_codec PRIVATE swoop_wire_proto nlohmann_json::nlohmann_json)

# ZeroMQ sockets with every wait bounded, the ZMTP gate in front of them, reconnecting links, lazy pirate.
find_library(ZMQ_LIBRARY zmq REQUIRED)
find_package(Threads REQUIRED)
find_library(SODIUM_LIBRARY sodium REQUIRED)
swoop_library(zmq zmq/zmq_socket.cpp zmq/persistent_connection.cpp zmq/zmtp_inspector.cpp zmq/gate_codec.cpp
              zmq/curve_server_session.cpp zmq/zmtp_gate.cpp zmq/lazy_pirate.cpp)
target_link_libraries(swoop_zmq PUBLIC swoop_core PRIVATE ${ZMQ_LIBRARY} ${SODIUM_LIBRARY} Threads::Threads)

# CurveZMQ: certificates, the allow-lists of a server's clients (ZAP), each link's security.
swoop_library(curve curve/curve_certificate.cpp curve/client_allow_list.cpp curve/link_security.cpp)
target_link_libraries(swoop_curve PUBLIC swoop_zmq PRIVATE ${ZMQ_LIBRARY} Threads::Threads)

# The links between swoop's processes: camera -> vision frames, vision <-> bridge.
swoop_library(transport transport/bridge_link.cpp transport/frame_link.cpp)
target_link_libraries(swoop_transport PUBLIC swoop_wire swoop_zmq swoop_curve PRIVATE swoop_codec)

# The Foxglove WebSocket server (Boost.Beast, header-only) and the Foxglove message types it and MCAP carry.
find_package(Boost 1.74 REQUIRED)
protobuf_generate_cpp(FOXGLOVE_PROTO_SRCS FOXGLOVE_PROTO_HDRS foxglove/proto/CompressedImage.proto
                      foxglove/proto/RawImage.proto foxglove/proto/PoseInFrame.proto foxglove/proto/PointCloud.proto
                      foxglove/proto/SceneUpdate.proto foxglove/proto/FrameTransforms.proto
                      foxglove/proto/CameraCalibration.proto foxglove/proto/ImageAnnotations.proto)
add_library(swoop_foxglove_proto STATIC ${FOXGLOVE_PROTO_SRCS})
target_include_directories(swoop_foxglove_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(swoop_foxglove_proto PUBLIC protobuf::libprotobuf)
swoop_library(foxglove foxglove/foxglove_protocol.cpp foxglove/foxglove_server.cpp foxglove/foxglove_messages.cpp)
target_link_libraries(swoop_foxglove PUBLIC swoop_cloud PRIVATE swoop_codec swoop_foxglove_proto
                      nlohmann_json::nlohmann_json Boost::headers Threads::Threads)

# Recordings: swoop's frame files and MCAP (chunks, Foxglove channels, the native frames).
protobuf_generate_cpp(RECORDING_PROTO_SRCS RECORDING_PROTO_HDRS recording/proto/NativeFrame.proto)
add_library(swoop_recording_proto STATIC ${RECORDING_PROTO_SRCS})
target_include_directories(swoop_recording_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(swoop_recording_proto PUBLIC protobuf::libprotobuf)
swoop_library(recording recording/frame_recording.cpp recording/mcap_writer.cpp recording/frame_mcap.cpp)
target_link_libraries(swoop_recording PUBLIC swoop_wire swoop_foxglove swoop_rosmsg swoop_geometry PRIVATE swoop_recording_proto
                      ${ZSTD_LIBRARY} ZLIB::ZLIB)

# The onboard publisher: frame sources, encoding, sending.
swoop_library(camera camera/camera_publisher.cpp)
target_link_libraries(swoop_camera PUBLIC swoop_transport swoop_recording)

# What the camera sends when no RealSense is attached: built by the executables, handed to the publisher.
swoop_library(sources sources/open_frame_source.cpp)
target_link_libraries(swoop_sources PUBLIC swoop_camera PRIVATE swoop_io swoop_sim)

# A stand-in for the flight-side bridge: scripted poses out, replies logged.
swoop_library(bridge bridge/pose_script.cpp bridge/bridge_standin.cpp)
target_link_libraries(swoop_bridge PUBLIC swoop_transport)

# ROS 2 messages without ROS or DDS: CDR field for field as published, and their definitions as rosbag2 stores them.
swoop_library(rosmsg rosmsg/cdr.cpp rosmsg/ros_messages.cpp rosmsg/message_definitions.cpp rosmsg/qos.cpp)
target_link_libraries(swoop_rosmsg PUBLIC swoop_cloud swoop_geometry Eigen3::Eigen PRIVATE swoop_core)

swoop_library(sim sim/shapes.cpp sim/scene.cpp sim/renderer.cpp sim/sensor_model.cpp sim/mask_model.cpp
              sim/synthetic_scene.cpp sim/farther_view.cpp)
target_link_libraries(swoop_sim PUBLIC swoop_geometry swoop_cloud opencv_core PRIVATE swoop_io opencv_imgproc)

# The camera side alone, for the drone's companion computer: no segmentation, no DNN runtime.
add_executable(swoop-camera app/camera_main.cpp app/reporting.cpp app/camera_command.cpp app/peer_key_options.cpp
               app/stop_signal.cpp)
swoop_warnings(swoop-camera)
target_include_directories(swoop-camera PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swoop-camera PRIVATE swoop_camera swoop_sources CLI11::CLI11)

swoop_library(grasp grasp/centre_estimate.cpp grasp/mirror.cpp grasp/grasp_json.cpp grasp/slab.cpp grasp/contact_pair.cpp grasp/grasp_planner.cpp)
target_link_libraries(swoop_grasp PUBLIC swoop_cloud swoop_geometry nlohmann_json::nlohmann_json)

# Neural networks from ONNX files, on ONNX Runtime (loaded when first needed) or OpenCV DNN.
if(SWOOP_HAVE_ONNXRUNTIME)
  set(ONNXRUNTIME_ENGINE_SRC inference/onnxruntime_network.cpp)
else()
  set(ONNXRUNTIME_ENGINE_SRC inference/onnxruntime_absent.cpp)
endif()
swoop_library(inference inference/tensor.cpp inference/model_file.cpp inference/network.cpp inference/opencv_network.cpp
              ${ONNXRUNTIME_ENGINE_SRC})
target_link_libraries(swoop_inference PUBLIC swoop_core opencv_core opencv_dnn PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(swoop_inference PRIVATE SWOOP_DEFAULT_MODEL_DIR="${SWOOP_MODEL_DIR}")
if(SWOOP_HAVE_ONNXRUNTIME)
  target_include_directories(swoop_inference SYSTEM PRIVATE ${ONNXRUNTIME_INCLUDE_DIR})
  target_compile_definitions(swoop_inference PRIVATE SWOOP_ONNXRUNTIME_DEFAULT_LIBRARY="${SWOOP_ONNXRUNTIME_LIBRARY}")
endif()

swoop_library(segmentation segmentation/instance.cpp segmentation/geometric_segmenter.cpp segmentation/support_planes.cpp segmentation/creases.cpp segmentation/object_clusters.cpp segmentation/cluster_scoring.cpp
              segmentation/dnn_support.cpp segmentation/mask_rcnn_segmenter.cpp segmentation/yolo_seg_segmenter.cpp
              segmentation/depth_components.cpp segmentation/object_measures.cpp segmentation/target_rules.cpp segmentation/prompted_mask_model.cpp segmentation/prompted_fusion.cpp segmentation/colour_split.cpp segmentation/detection_passes.cpp segmentation/earlier_instances.cpp segmentation/prompted_track.cpp segmentation/yolox_detector.cpp segmentation/depth_mask.cpp segmentation/detection_fusion.cpp segmentation/detect_then_track.cpp segmentation/segmenter.cpp)
target_link_libraries(swoop_segmentation PUBLIC swoop_cloud swoop_geometry swoop_inference opencv_core opencv_dnn
                      PRIVATE opencv_imgproc)

# ROS 2 topics without ROS: those messages with ROS 2's names and QoS over Fast DDS (Debian's libfastrtps-dev).
find_package(fastrtps REQUIRED)
swoop_library(ros2 ros2/dds_node.cpp ros2/realsense_receiver.cpp ros2/pose_topic.cpp)
target_link_libraries(swoop_ros2 PUBLIC swoop_rosmsg swoop_cloud swoop_wire Eigen3::Eigen PRIVATE swoop_core swoop_codec opencv_imgproc fastrtps)

# The offboard server: frames and poses in, targets out.
swoop_library(vision vision/vision_config.cpp vision/server_keys.cpp vision/perception.cpp vision/pose_history.cpp vision/target_smoother.cpp vision/latency.cpp vision/workspace.cpp vision/reply.cpp vision/reply_log.cpp vision/reply_policy.cpp vision/plan_json.cpp vision/run_recorder.cpp vision/overlay.cpp vision/view_messages.cpp vision/live_view.cpp vision/view_token.cpp vision/ros2_plan_messages.cpp vision/ros2_outputs.cpp vision/server_log.cpp vision/shared_poses.cpp vision/observers.cpp vision/frame_intake.cpp vision/frame_planner.cpp vision/bridge_responder.cpp vision/vision_server.cpp)
# The live view's page, built in from its HTML.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/vision/view_page.html VIEW_PAGE_HTML)
configure_file(vision/view_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS vision/view_page.html)
target_sources(swoop_vision PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp)
target_link_libraries(swoop_vision PUBLIC swoop_segmentation swoop_grasp swoop_transport swoop_recording swoop_foxglove swoop_io swoop_ros2 PRIVATE swoop_codec
                      opencv_imgproc)

# The vision server alone: the one command that loads Fast DDS (ROS 2 topics).
add_executable(swoop-vision app/vision_main.cpp app/reporting.cpp app/vision_command.cpp app/segmenter_options.cpp
               app/server_key_options.cpp app/stop_signal.cpp app/config_options.cpp)
swoop_warnings(swoop-vision)
target_include_directories(swoop-vision PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swoop-vision PRIVATE swoop_vision swoop_segmentation swoop_io CLI11::CLI11)

# The drone's build (SWOOP_DRONE_BUILD, scripts/cross_build.sh) ends here: what runs on the drone, no Open3D,
# no evaluation, no benchmarks.
if(SWOOP_DRONE_BUILD)
  return()
endif()

# The paper's experiments, reproduced in simulation with ground truth.
swoop_library(eval eval/localization_experiment.cpp eval/localization_report.cpp)
target_link_libraries(swoop_eval PUBLIC swoop_sim swoop_grasp swoop_segmentation nlohmann_json::nlohmann_json
                      PRIVATE swoop_io opencv_imgproc)

# Open3D implementations of the same steps: the yardstick for equivalence tests and benchmarks.
swoop_library(reference reference/open3d_reference.cpp)
target_link_libraries(swoop_reference PUBLIC swoop_cloud Open3D::Open3D PRIVATE OpenMP::OpenMP_CXX opencv_imgproc)

# `swoop` is a front that loads only the C++ runtime: it lists the commands and runs their executables.
add_executable(swoop app/front_main.cpp)
swoop_warnings(swoop)
target_include_directories(swoop PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(swoop swoop-full swoop-vision)

add_executable(swoop-full app/main.cpp app/reporting.cpp app/plan_command.cpp app/demo_command.cpp
               app/segmenter_options.cpp app/peer_key_options.cpp app/server_key_options.cpp app/stop_signal.cpp
               app/camera_command.cpp app/keys_command.cpp app/bridge_command.cpp
               app/record_command.cpp app/eval_command.cpp app/config_options.cpp app/config_command.cpp)
swoop_warnings(swoop-full)
target_include_directories(swoop-full PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swoop-full PRIVATE swoop_io swoop_grasp swoop_segmentation swoop_codec swoop_sim
                      swoop_camera swoop_sources swoop_vision swoop_bridge swoop_eval CLI11::CLI11
                      opencv_imgproc)
# It uses the vision library's configuration and overlay, not its server: no Fast DDS, no TLS libraries at start.
target_link_options(swoop-full PRIVATE -Wl,--as-needed)

# The benchmarks time swoop against Open3D: apart, so that no other command loads Open3D.
add_executable(swoop-bench app/bench_main.cpp app/reporting.cpp app/bench_command.cpp app/bench_codecs.cpp
               app/bench_segmenters.cpp app/bench_range.cpp app/bench_transport.cpp)
swoop_warnings(swoop-bench)
target_include_directories(swoop-bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swoop-bench PRIVATE swoop_io swoop_grasp swoop_segmentation swoop_codec swoop_sim
                      swoop_reference swoop_camera swoop_sources swoop_vision CLI11::CLI11 opencv_imgproc opencv_imgcodecs)
