// Which LCM URLs nhms accepts, and the loopback route rule with injected routes.
#include "nhms/transport/lcm_url.h"

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"
#include "nhms/transport/multicast_route.h"

namespace nhms {
namespace {

std::string InputErrorOf(const std::string& url) {
  try {
    ParseLcmUrl(url);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(LcmUrlTest, ParsesAUdpmUrl) {
  const LcmUrl url = ParseLcmUrl("udpm://239.255.76.67:7611?ttl=0");
  EXPECT_EQ(url.provider, "udpm");
  EXPECT_EQ(url.group, "239.255.76.67");
  EXPECT_EQ(url.port, 7611);
  EXPECT_EQ(url.ttl, 0);
  EXPECT_EQ(url.text, "udpm://239.255.76.67:7611?ttl=0");
}

TEST(LcmUrlTest, UdpmDefaultsAreLcms) {
  const LcmUrl url = ParseLcmUrl("udpm://239.255.76.67");
  EXPECT_EQ(url.port, 7667);
  EXPECT_EQ(url.ttl, 0);
  EXPECT_EQ(ParseLcmUrl("udpm://239.255.76.67:7611?recv_buf_size=65536").ttl, 0);
}

TEST(LcmUrlTest, EmptyResolvesAsLcmDoes) {
  unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(ParseLcmUrl("").text, kDefaultLcmUrl);
  setenv("LCM_DEFAULT_URL", "memq://", 1);
  EXPECT_EQ(ParseLcmUrl("").provider, "memq");
  setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7667?ttl=3", 1);
  EXPECT_THROW(ParseLcmUrl(""), InputError);
  unsetenv("LCM_DEFAULT_URL");
}

TEST(LcmUrlTest, TheDefaultIsTheVariableWhenSetAndNotEmpty) {
  unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(DefaultLcmUrl(), kDefaultLcmUrl);
  setenv("LCM_DEFAULT_URL", "", 1);
  EXPECT_EQ(DefaultLcmUrl(), kDefaultLcmUrl);
  setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7612?ttl=0", 1);
  EXPECT_EQ(DefaultLcmUrl(), "udpm://239.255.76.67:7612?ttl=0");
  EXPECT_EQ(ResolveLcmUrl("memq://"), "memq://");
  unsetenv("LCM_DEFAULT_URL");
}

TEST(LcmUrlTest, AcceptsMemqAndFile) {
  EXPECT_EQ(ParseLcmUrl("memq://").provider, "memq");
  EXPECT_EQ(ParseLcmUrl("file:///tmp/log.lcm?mode=r").provider, "file");
}

TEST(LcmUrlTest, RefusesTtlAboveZero) {
  const std::string error = InputErrorOf("udpm://239.255.76.67:7611?ttl=1");
  EXPECT_TRUE(Contains(error, "udpm://239.255.76.67:7611?ttl=1")) << error;
  EXPECT_TRUE(Contains(error, "ttl=1 would let LCM traffic leave this machine")) << error;
  EXPECT_FALSE(InputErrorOf("udpm://239.255.76.67:7611?ttl=0&ttl=2").empty());
}

TEST(LcmUrlTest, RefusesMalformedAndForeignUrlsWithOneLine) {
  const char* bad[] = {"239.255.76.67:7667",         "udpm://10.1.2.3:7667?ttl=0",
                       "udpm://localhost:7667",      "udpm://239.255.76.67:port",
                       "udpm://239.255.76.67:70000", "udpm://239.255.76.67:7667?ttl=x",
                       "tcpq://127.0.0.1:7700",      "udpm://239.255.76.67:0"};
  for (const char* url : bad) {
    const std::string error = InputErrorOf(url);
    EXPECT_FALSE(error.empty()) << url;
    EXPECT_TRUE(Contains(error, url)) << error;
    EXPECT_FALSE(Contains(error, "\n")) << error;
  }
  EXPECT_TRUE(Contains(InputErrorOf("udpm://10.1.2.3:7667"), "not a multicast group"));
}

constexpr char kUrl[] = "udpm://239.255.76.67:7611?ttl=0";
constexpr char kGroup[] = "239.255.76.67";

std::string RouteErrorOf(const MulticastRoute& route) {
  try {
    RequireLoopbackRoute(kUrl, kGroup, route);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LoopbackRouteTest, AcceptsLoopbackWithMulticast) {
  EXPECT_NO_THROW(RequireLoopbackRoute(kUrl, kGroup, {"lo", true}));
}

TEST(LoopbackRouteTest, RefusesARouteThroughAnotherDeviceNamingTheFix) {
  const std::string error = RouteErrorOf({"eth0", true});
  EXPECT_TRUE(Contains(error, kUrl)) << error;
  EXPECT_TRUE(Contains(error, "via dev eth0")) << error;
  EXPECT_TRUE(Contains(error, "ip route replace 224.0.0.0/4 dev lo")) << error;
  EXPECT_FALSE(Contains(error, "\n")) << error;
}

TEST(LoopbackRouteTest, RefusesNoRouteAndLoopbackWithoutMulticast) {
  EXPECT_TRUE(Contains(RouteErrorOf({"", false}), "has no route"));
  const std::string error = RouteErrorOf({"lo", false});
  EXPECT_TRUE(Contains(error, "multicast off")) << error;
  EXPECT_TRUE(Contains(error, "ip link set lo multicast on")) << error;
}

TEST(LoopbackRouteTest, QueryRefusesAnAddressThatIsNotIpv4) {
  EXPECT_THROW(QueryMulticastRoute("not-an-address"), InputError);
}

}  // namespace
}  // namespace nhms
