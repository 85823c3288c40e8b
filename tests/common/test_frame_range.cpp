#include "lidar_slam/common/frame_range.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

constexpr std::size_t kOpen = std::numeric_limits<std::size_t>::max();

TEST(FrameRange, EverySpellingIsAHalfOpenRange) {
  const auto is = [](const std::string& text, std::size_t first, std::size_t end) {
    const FrameRange r = parse_frame_range(text);
    EXPECT_EQ(r.first, first) << text;
    EXPECT_EQ(r.end, end) << text;
  };
  is("0:50", 0, 50);
  is("10:20", 10, 20);
  is("7:", 7, kOpen);
  is(":30", 0, 30);
  is("200", 0, 200);  // simulate's old count: the first 200 frames
  is(":", 0, kOpen);
}

TEST(FrameRange, BadSpellingsNameTheTextAndTheAcceptedOnes) {
  for (const std::string text :
       {"5:2", "3:3", "0", "abc", "-1:4", "1:2:3", "", "1.5", "99999999999999999999999"}) {
    try {
      parse_frame_range(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage) << text;
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + text + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("A:B (frames A to B-1), A:, :B or N (= 0:N)"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace lidar_slam
