// The one-item slot between the vision server's threads: the newest wins, nothing queues, a waiting reader wakes.

#include "core/latest_slot.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>

namespace swoop {
namespace {

using namespace std::chrono_literals;

TEST(LatestSlot, TheNewestReplacesAnUnreadItemAndIsTakenOnce) {
  LatestSlot<std::string> slot;
  EXPECT_FALSE(slot.take().has_value());
  EXPECT_FALSE(slot.put("frame 1"));
  EXPECT_TRUE(slot.put("frame 2"));  // frame 1 replaced unread
  EXPECT_EQ(slot.take(), "frame 2");
  EXPECT_FALSE(slot.take().has_value());  // taken: the slot is empty again
}

TEST(LatestSlot, AWaitingReaderGetsTheItemPutByAnotherThread) {
  LatestSlot<int> slot;
  std::thread writer([&] {
    std::this_thread::sleep_for(20ms);
    slot.put(42);
  });
  const auto item = slot.take(5000ms);  // returns as soon as the item is in, long before the limit
  writer.join();
  EXPECT_EQ(item, 42);
}

TEST(LatestSlot, AWaitWithNothingPutEndsEmpty) {
  LatestSlot<int> slot;
  EXPECT_FALSE(slot.take(10ms).has_value());
}

}  // namespace
}  // namespace swoop
