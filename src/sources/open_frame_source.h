#pragma once
// Where the camera process gets its RGB-D frames when no RealSense is attached
// (librealsense is not in Debian 12): the built-in synthetic scene, a folder of
// colour/depth PNG pairs, the real recordings of ../shared/data, or a recording
// made by swoop record. Apart from the camera library, so that the publisher
// links neither the simulator nor the file readers: the executables build the
// source and hand it to the publisher.

#include <memory>
#include <string>
#include <vector>

#include "camera/frame_source.h"

namespace swoop {

// "synthetic"     the built-in bottle scene (several depth-noise draws, cycled)
// "folder:DIR"    every NAME_color.png with its NAME_depth.png, in name order; DIR/intrinsics.json when
//                 present (Open3D layout or named fields), else the original's D455
// "data[:DIR]"    the RGB-D frames with colour in ../shared/data (or DIR), each with its own camera
// Throws swoop::Error: invalid_argument (unknown spec), file_not_found (no frames there), and the image
// readers' errors.
std::vector<SourceFrame> load_frame_source(const std::string& spec);

// Any of those, or "recording:FILE": the frames of a recording as recorded, read one at a time (the
// recording reader's errors: file_not_found, unsupported_format, and truncated_payload from next()).
std::unique_ptr<FrameSource> open_frame_source(const std::string& spec);

}  // namespace swoop
