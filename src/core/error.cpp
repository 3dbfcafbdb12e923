#include "core/error.h"

namespace swoop {

Error::Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}

}  // namespace swoop
