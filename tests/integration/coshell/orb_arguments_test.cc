// Command lines split between the ORB and the program, and name paths.
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb_arguments.hh>

#include <gtest/gtest.h>

namespace sot::coshell {
namespace {

using Args = std::vector<std::string>;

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
  EXPECT_EQ(a.orb, (Args{"srv", "-ORBendPoint", "giop:tcp:127.0.0.1:"}));
  const OrbArguments b = splitOrbArguments(Args{"srv", "-ORBendPoint", "giop:tcp::5000"}, OrbRole::Server);
  EXPECT_EQ(b.orb, (Args{"srv", "-ORBendPoint", "giop:tcp::5000"}));
  EXPECT_EQ(splitOrbArguments(Args{"cli"}, OrbRole::Client).orb, (Args{"cli"}));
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
