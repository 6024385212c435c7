#include <sot/viewer/json.hh>
#include <sot/viewer/source.hh>

#include <gtest/gtest.h>

#include <cmath>

namespace sot::viewer {
namespace {

TEST(ViewerJsonTest, StringsAreEscaped) {
  EXPECT_EQ(jsonString("plain"), "\"plain\"");
  EXPECT_EQ(jsonString("a\"b\\c\nd"), "\"a\\\"b\\\\c\\nd\"");
  EXPECT_EQ(jsonString(std::string("\x01\xc3", 2)), "\"\\u0001\\u00c3\"");
  EXPECT_EQ(jsonNumber(0.5), "0.5");
  EXPECT_EQ(jsonNumber(std::nan("")), "null");
}

TEST(ViewerJsonTest, TheMessagesToThePagesAreTheDocumentedOnes) {
  EXPECT_EQ(helloMessage("live", {"J0", "J\"1"}, std::nan("")),
            R"({"type":"hello","mode":"live","joints":["J0","J\"1"],"duration":null})");
  EXPECT_EQ(helloMessage("replay", {}, 6.5), R"({"type":"hello","mode":"replay","joints":[],"duration":6.5})");
  EXPECT_EQ(signalsMessage({"dyn.com", "pg.zmpref"}), R"({"type":"signals","names":["dyn.com","pg.zmpref"]})");
  EXPECT_EQ(errorMessage("no \"x\""), R"({"type":"error","message":"no \"x\""})");
}

TEST(ViewerJsonTest, ThePagesMessagesAreRead) {
  const ClientMessage watch = parseClientMessage(R"({"type":"watch","signal":"dyn.com"})");
  EXPECT_EQ(watch.type, "watch");
  EXPECT_EQ(watch.signal, "dyn.com");
  const ClientMessage seek = parseClientMessage(R"( { "time" : 5.5 , "type" : "seek", "other": true } )");
  EXPECT_EQ(seek.type, "seek");
  EXPECT_EQ(seek.time, 5.5);
  const ClientMessage speed = parseClientMessage(R"({"type":"speed","value":2,"extra":null,"x":"\u0041"})");
  EXPECT_EQ(speed.value, 2.0);
  EXPECT_TRUE(std::isnan(speed.time));
}

TEST(ViewerJsonTest, MalformedMessagesAreRefusedWithTheReason) {
  const auto reason = [](std::string_view text) {
    try {
      parseClientMessage(text);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(reason("not json").find("expected '{'"), std::string::npos);
  EXPECT_NE(reason(R"({"signal":"a.b"})").find("no \"type\""), std::string::npos);
  EXPECT_NE(reason(R"({"type":"watch","type":"unwatch"})").find("twice"), std::string::npos);
  EXPECT_NE(reason(R"({"type":{"a":1}})").find("nested"), std::string::npos);
  EXPECT_NE(reason(R"({"type":"seek","time":"soon"})").find("must be a number"), std::string::npos);
  EXPECT_NE(reason(R"({"type":"seek","time":1e999})").find("finite"), std::string::npos);
  EXPECT_NE(reason(R"({"type":"watch"} trailing)").find("after the object"), std::string::npos);
  EXPECT_NE(reason(R"({"type":"wat)").find("unterminated"), std::string::npos);
  EXPECT_NE(reason(std::string(kMaxClientMessage + 1, ' ')).find("at most"), std::string::npos);
  EXPECT_NE(reason(R"({"type":"x\q"})").find("unknown escape"), std::string::npos);
}

// What a page names is only ever read with readVector; a name is checked before it is sent.
TEST(ViewerJsonTest, OnlySignalNamesAreSignalNames) {
  for (const char* name : {"dyn.com", "OpenHRP.forceRARM", "_a._b", "pg2.zmp_ref"})
    EXPECT_TRUE(isSignalName(name)) << name;
  for (const char* name : {"", "dyn", "dyn.", ".com", "dyn.com.x", "sot.push taskX", "dyn.com\n", "1a.b", "a.2b",
                           "pool.writegraph /tmp/x", "a-b.c", "a.b;c"})
    EXPECT_FALSE(isSignalName(name)) << name;
}

}  // namespace
}  // namespace sot::viewer
