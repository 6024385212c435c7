// Command lines split between the ORB and the program, and name paths.
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb_arguments.hh>

#include <gtest/gtest.h>

namespace sot::coshell {
namespace {

using Args = std::vector<std::string>;
// What a server's ORB is given unless told otherwise: a remote call gives up after 10 s.
const Args kTimeout{"-ORBclientCallTimeOutPeriod", "10000"};

Args operator+(Args a, const Args& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(OrbArguments, NamingShorthandBecomesAnInitialReference) {
  const OrbArguments a = splitOrbArguments(Args{"prog", "--naming", "127.0.0.1:2809", "-c", "x"}, OrbRole::Client);
  EXPECT_EQ(a.orb, (Args{"prog", "-ORBInitRef", "NameService=corbaname::127.0.0.1:2809"}));
  EXPECT_EQ(a.program, (Args{"prog", "-c", "x"}));
  EXPECT_EQ(a.namingService, "corbaname::127.0.0.1:2809");
  const OrbArguments b = splitOrbArguments(Args{"prog", "--naming=host.example:1"}, OrbRole::Client);
  EXPECT_EQ(b.namingService, "corbaname::host.example:1");
}

TEST(OrbArguments, ServersListenOnLoopbackUnlessToldOtherwise) {
  const OrbArguments a = splitOrbArguments(Args{"srv"}, OrbRole::Server);
  EXPECT_EQ(a.orb, (Args{"srv", "-ORBendPoint", "giop:tcp:127.0.0.1:"} + kTimeout));
  const OrbArguments b = splitOrbArguments(Args{"srv", "-ORBendPoint", "giop:tcp::5000"}, OrbRole::Server);
  EXPECT_EQ(b.orb, (Args{"srv", "-ORBendPoint", "giop:tcp::5000"} + kTimeout));
  EXPECT_EQ(splitOrbArguments(Args{"cli"}, OrbRole::Client).orb, (Args{"cli"}));
}

TEST(OrbArguments, ListenGivesEndpointsThatPublishTheirAddress) {
  const OrbArguments a =
      splitOrbArguments(Args{"srv", "--listen", "10.7.0.1", "--listen=10.8.0.1:4000", "--x"}, OrbRole::Server);
  EXPECT_EQ(a.orb,
            (Args{"srv", "-ORBendPoint", "giop:tcp:10.7.0.1:", "-ORBendPoint", "giop:tcp:10.8.0.1:4000"} + kTimeout));
  EXPECT_EQ(a.program, (Args{"srv", "--x"}));
  // A client's --listen is its program's (sot-viewer's page, say).
  EXPECT_EQ(splitOrbArguments(Args{"cli", "--listen", "127.0.0.1:8080"}, OrbRole::Client).program,
            (Args{"cli", "--listen", "127.0.0.1:8080"}));
  for (const std::string bad : {"", ":4000", "10.0.0.1:70000", "10.0.0.1:x", "a b", "[::1]:80"})
    EXPECT_THROW(splitOrbArguments(Args{"srv", "--listen", bad}, OrbRole::Server), std::invalid_argument) << bad;
  EXPECT_THROW(splitOrbArguments(Args{"srv", "--listen"}, OrbRole::Server), std::invalid_argument);
}

TEST(OrbArguments, CallTimeoutIsASettingInSeconds) {
  EXPECT_EQ(splitOrbArguments(Args{"cli", "--call-timeout", "2.5"}, OrbRole::Client).orb,
            (Args{"cli", "-ORBclientCallTimeOutPeriod", "2500"}));
  EXPECT_EQ(splitOrbArguments(Args{"cli", "-ORBclientCallTimeOutPeriod", "700"}, OrbRole::Client).orb,
            (Args{"cli", "-ORBclientCallTimeOutPeriod", "700"}));
  EXPECT_EQ(splitOrbArguments(Args{"cli", "--call-timeout", "0.0015"}, OrbRole::Client).orb,
            (Args{"cli", "-ORBclientCallTimeOutPeriod", "2"}));
  // Publishing options make no endpoint: the server still listens on loopback only.
  EXPECT_EQ(splitOrbArguments(Args{"srv", "-ORBendPointPublish", "all(addr)"}, OrbRole::Server).orb,
            (Args{"srv", "-ORBendPointPublish", "all(addr)", "-ORBendPoint", "giop:tcp:127.0.0.1:"} + kTimeout));
  for (const std::string bad : {"0", "-1", "x", "7200", "0.0001"})
    EXPECT_THROW(splitOrbArguments(Args{"cli", "--call-timeout", bad}, OrbRole::Client), std::invalid_argument) << bad;
}

TEST(OrbArguments, OrbOptionsPassThroughWithTheirValue) {
  const OrbArguments a = splitOrbArguments(
      Args{"p", "-ORBInitRef", "NameService=corbaloc::h:1/NameService", "--dt", "0.01", "-ORBtraceLevel", "5"},
      OrbRole::Client);
  EXPECT_EQ(a.orb, (Args{"p", "-ORBInitRef", "NameService=corbaloc::h:1/NameService", "-ORBtraceLevel", "5"}));
  EXPECT_EQ(a.program, (Args{"p", "--dt", "0.01"}));
  EXPECT_EQ(a.namingService, "corbaloc::h:1/NameService");
  EXPECT_NE(splitOrbArguments(Args{"p"}, OrbRole::Client).namingService.find("omniORB"), std::string::npos);
}

TEST(OrbArguments, MalformedNamingIsRefused) {
  for (const std::string bad : {"host", "host:", ":2809", "host:0", "host:65536", "host:12x", "host:-1"}) {
    EXPECT_THROW(splitOrbArguments(Args{"p", "--naming", bad}, OrbRole::Client), std::invalid_argument) << bad;
  }
  EXPECT_THROW(splitOrbArguments(Args{"p", "--naming"}, OrbRole::Client), std::invalid_argument);
  EXPECT_THROW(splitOrbArguments(Args{"p", "-ORBtraceLevel"}, OrbRole::Client), std::invalid_argument);
}

TEST(NamePath, SplitsOnSlashes) {
  EXPECT_EQ(parseNamePath("sot/coshell"), (Args{"sot", "coshell"}));
  EXPECT_EQ(parseNamePath("coshell"), (Args{"coshell"}));
  EXPECT_EQ(parseNamePath("a/b/c"), (Args{"a", "b", "c"}));
  EXPECT_EQ(formatNamePath({"a", "b", "c"}), "a/b/c");
  for (const char* bad : {"", "/", "sot/", "/coshell", "a//b"})
    EXPECT_THROW(parseNamePath(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace sot::coshell
