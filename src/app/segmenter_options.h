#pragma once
// The segmentation flags `swoop plan` and `swoop vision` share: each stands for a setting of the
// configuration's "segmentation" section (or vision.target_*), so the file and the flags are one configuration.

#include <CLI/CLI.hpp>
#include <string>

#include "app/config_options.h"

namespace swoop::app {

void add_segmenter_options(CLI::App* cmd, ConfigOptions& options, const std::string& segment_help);

}  // namespace swoop::app
