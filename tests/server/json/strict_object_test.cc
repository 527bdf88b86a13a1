#include "server/json/strict_object.h"

#include <gtest/gtest.h>

#include <limits>

namespace vlpg::server {
namespace {

using nlohmann::json;

// The error a read throws; fails the test when it throws none.
template <typename Read>
JsonFieldError error_of(Read read) {
  try {
    read();
  } catch (const JsonFieldError& e) {
    return e;
  }
  ADD_FAILURE() << "no JsonFieldError";
  return JsonFieldError(JsonFault::kMissing, "(none)", "", "", "");
}

TEST(StrictObjectTest, PathsNameMembersAndElements) {
  EXPECT_EQ(json_member_path("", "x"), "x");
  EXPECT_EQ(json_member_path("pose", "x"), "pose.x");
  EXPECT_EQ(json_element_path("rooms", 1), "rooms[1]");
  EXPECT_EQ(json_member_path(json_element_path("rooms", 1), "objects"), "rooms[1].objects");
}

TEST(StrictObjectTest, ReadsTypedMembersAndNamesTheOneAtFault) {
  const json doc = {{"name", "w"}, {"n", 3}, {"seed", 7u}, {"ok", true}, {"x", 1.5}};
  StrictObject o(doc, "doc");
  EXPECT_EQ(o.non_empty_string("name"), "w");
  EXPECT_EQ(o.integer("n"), 3);
  EXPECT_EQ(o.unsigned_integer("seed"), 7u);
  EXPECT_TRUE(o.boolean("ok"));
  EXPECT_DOUBLE_EQ(o.number("x"), 1.5);
  EXPECT_EQ(o.optional("absent"), nullptr);

  const JsonFieldError missing = error_of([&] { o.required("colour"); });
  EXPECT_EQ(missing.fault(), JsonFault::kMissing);
  EXPECT_EQ(missing.path(), "doc.colour");
  EXPECT_EQ(missing.key(), "colour");
  EXPECT_STREQ(missing.what(), "doc.colour is missing");

  const JsonFieldError wrong = error_of([&] { o.number("name"); });
  EXPECT_EQ(wrong.fault(), JsonFault::kWrongType);
  EXPECT_EQ(wrong.path(), "doc.name");
  EXPECT_EQ(wrong.expected(), "a finite number");
  EXPECT_EQ(wrong.got(), "string");
  EXPECT_EQ(error_of([&] { o.string("n"); }).expected(), "a string");
  EXPECT_EQ(error_of([&] { o.boolean("x"); }).description(), "must be true or false");
}

TEST(StrictObjectTest, NullIsPresentButOfNoTypeAndNonFiniteNumbersAreNamed) {
  const json doc = {{"p", nullptr}, {"big", std::numeric_limits<double>::infinity()}};
  StrictObject o(doc, "");
  ASSERT_NE(o.optional("p"), nullptr);
  EXPECT_EQ(error_of([&] { o.number("p"); }).fault(), JsonFault::kWrongType);
  // A number built in code (a request body cannot hold one) may still be infinite.
  const JsonFieldError big = error_of([&] { o.number("big"); });
  EXPECT_EQ(big.fault(), JsonFault::kNonFinite);
  EXPECT_EQ(big.path(), "big");
  EXPECT_EQ(error_of([&] { non_empty_string_at(json(""), "name"); }).path(), "name");
}

TEST(StrictObjectTest, RejectsUnknownKeysUpFrontOrAfterReading) {
  const json doc = {{"x", 1}, {"y", 2}, {"colour", "red"}};
  const JsonFieldError upfront = error_of([&] {
    StrictObject(doc, "pose").allow_only({"x", "y"});
  });
  EXPECT_EQ(upfront.fault(), JsonFault::kUnknownKey);
  EXPECT_EQ(upfront.path(), "pose.colour");
  EXPECT_EQ(upfront.key(), "colour");
  EXPECT_STREQ(upfront.what(), "pose.colour is not a known key");

  StrictObject read(doc, "");
  read.number("x");
  read.optional("y");  // Asking for a key counts, whether or not it was there.
  const JsonFieldError after = error_of([&] { read.reject_unknown(); });
  EXPECT_EQ(after.path(), "colour");
  read.required("colour");
  read.reject_unknown();
}

TEST(StrictObjectTest, ANonObjectIsRejectedAtItsOwnPath) {
  const JsonFieldError e = error_of([] { StrictObject(json::array(), "rooms[0]"); });
  EXPECT_EQ(e.fault(), JsonFault::kNotObject);
  EXPECT_EQ(e.path(), "rooms[0]");
  EXPECT_EQ(e.got(), "array");
  EXPECT_EQ(e.description(), "must be an object");
}

}  // namespace
}  // namespace vlpg::server
