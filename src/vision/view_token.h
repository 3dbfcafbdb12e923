#pragma once
// The live view's token file (`--view-token-file`): a secret kept out of the command line, where `ps` shows it.

#include <string>

namespace swoop {

struct ViewToken {
  std::string token;
  bool made = false;  // the file did not exist: a new token was written to it
};

// The token in the file (its first line; check_view_token's rules), or, when there is no such file, a new random
// one (32 characters, 190 bits) written to it readable by its owner only. Throws swoop::Error: unreadable_file (it
// cannot be read or written), invalid_config (the token in it breaks the rules).
ViewToken load_or_make_view_token(const std::string& path);

}  // namespace swoop
