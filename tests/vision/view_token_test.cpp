// The live view's token file: made once (owner-only), read back the same, and a weak one refused by name.

#include "vision/view_token.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "core/error.h"
#include "foxglove/foxglove_protocol.h"
#include "support/test_data.h"

namespace swoop {
namespace {

TEST(ViewToken, AMissingFileGetsANewTokenReadableByItsOwnerOnlyAndItIsReadBack) {
  const std::string path = (test::temp_dir("view_token") / "view.token").string();
  std::filesystem::remove(path);
  const ViewToken made = load_or_make_view_token(path);
  EXPECT_TRUE(made.made);
  EXPECT_EQ(made.token.size(), 32u);
  EXPECT_NO_THROW(check_view_token(made.token));
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  const ViewToken read = load_or_make_view_token(path);
  EXPECT_FALSE(read.made);
  EXPECT_EQ(read.token, made.token);
  std::filesystem::remove(path);
  EXPECT_NE(load_or_make_view_token(path).token, made.token) << "random, not fixed";
}

TEST(ViewToken, AWeakTokenOrAnUnreadablePlaceIsANamedError) {
  const std::string path = (test::temp_dir("view_token_weak") / "view.token").string();
  std::ofstream(path) << "password\n";
  EXPECT_EQ(test::error_code_of([&] { load_or_make_view_token(path); }), ErrorCode::invalid_config);
  EXPECT_EQ(test::error_code_of([] { load_or_make_view_token("/nonexistent/dir/view.token"); }),
            ErrorCode::unreadable_file);
}

}  // namespace
}  // namespace swoop
