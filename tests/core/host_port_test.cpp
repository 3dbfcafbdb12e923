#include "core/host_port.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

TEST(ParseHostPort, ReadsHostAndPort) {
  const auto at = parse_host_port("192.168.1.20:5555");
  ASSERT_TRUE(at);
  EXPECT_EQ(at->host, "192.168.1.20");
  EXPECT_EQ(at->port, 5555);
  EXPECT_EQ(at->text(), "192.168.1.20:5555");
}

TEST(ParseHostPort, StarPortIsAnyFreeOne) {
  const auto at = parse_host_port("*:*");
  ASSERT_TRUE(at);
  EXPECT_EQ(at->host, "*");
  EXPECT_EQ(at->port, 0);
}

TEST(ParseHostPort, TheLastColonSplits) {
  // A host that holds a colon itself is left whole: only the port after the last one is read.
  const auto at = parse_host_port("a:b:8765");
  ASSERT_TRUE(at);
  EXPECT_EQ(at->host, "a:b");
  EXPECT_EQ(at->port, 8765);
}

TEST(ParseHostPort, EdgesOfThePortRange) {
  EXPECT_EQ(parse_host_port("h:0")->port, 0);
  EXPECT_EQ(parse_host_port("h:65535")->port, 65535);
  EXPECT_FALSE(parse_host_port("h:65536"));
  EXPECT_FALSE(parse_host_port("h:-1"));
}

TEST(ParseHostPort, RefusesWhatIsNotHostColonPort) {
  for (const char* bad : {"", "localhost", ":5555", "h:", "h:55x", "h: 55", "h:5555 ", "h:99999999999999999999"}) {
    EXPECT_FALSE(parse_host_port(bad)) << "'" << bad << "'";
  }
}

TEST(IsLoopbackHost, OnlyAddressesOfThisMachineAlone) {
  for (const char* local : {"127.0.0.1", "127.1.2.3", "::1", "[::1]", "localhost"})
    EXPECT_TRUE(is_loopback_host(local));
  for (const char* wide : {"*", "0.0.0.0", "192.168.1.20", "10.0.0.2", "128.0.0.1", "localhost.evil"}) {
    EXPECT_FALSE(is_loopback_host(wide)) << wide;
  }
}

}  // namespace
}  // namespace swoop
