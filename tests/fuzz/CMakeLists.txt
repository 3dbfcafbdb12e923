# libFuzzer targets for every decoder; configure with clang++ and -DSWOOP_FUZZ=ON (scripts/fuzz.sh).
foreach(target fuzz_depth_decoders fuzz_color_decoder fuzz_wire_messages fuzz_recordings fuzz_ros2_messages
               fuzz_gate_codecs)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE swoop_codec)
endforeach()
target_link_libraries(fuzz_wire_messages PRIVATE swoop_wire)
target_link_libraries(fuzz_recordings PRIVATE swoop_recording)
target_link_libraries(fuzz_ros2_messages PRIVATE swoop_ros2)
target_link_libraries(fuzz_gate_codecs PRIVATE swoop_zmq)
