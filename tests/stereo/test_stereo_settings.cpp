// Matcher settings specs: names, keys on top of a name, the depth range,
// and refusals that say what is wrong.
#include <gtest/gtest.h>

#include "engine/stereo/stereo_settings.h"
#include "mission/camera/camera_stereo_source.h"

namespace nadir {
namespace {

TEST(StereoSettings, NamesAndKeysOnTopOfThem) {
  auto chosen = parse_stereo_settings("chosen");
  ASSERT_TRUE(chosen.ok());
  EXPECT_EQ(chosen->params.sgbm_mode, StereoParams{}.sgbm_mode);
  EXPECT_EQ(chosen->params.block_size, StereoParams{}.block_size);

  auto board = parse_stereo_settings("chessboard");
  ASSERT_TRUE(board.ok());
  EXPECT_EQ(board->params.sgbm_mode, SgbmMode::EightPaths);
  EXPECT_EQ(board->params.block_size, 9);
  EXPECT_EQ(board->params.p2_per_pixel, 128);

  auto tuned = parse_stereo_settings("chessboard;block=7;near=0.3;far=0.5");
  ASSERT_TRUE(tuned.ok()) << tuned.error().message;
  EXPECT_EQ(tuned->params.sgbm_mode, SgbmMode::EightPaths) << "the name's values stay";
  EXPECT_EQ(tuned->params.block_size, 7);
  const CameraStereoOptions o = camera_stereo_options(*tuned);
  EXPECT_DOUBLE_EQ(o.min_depth_m, 0.3);
  EXPECT_DOUBLE_EQ(o.max_depth_m, 0.5);
  EXPECT_EQ(o.matcher.block_size, 7);
  EXPECT_DOUBLE_EQ(camera_stereo_options(*chosen).max_depth_m, CameraStereoOptions{}.max_depth_m)
      << "no far=: the capture's own range";

  auto keys_only = parse_stereo_settings("mode=8path;p2=64");
  ASSERT_TRUE(keys_only.ok());
  EXPECT_EQ(keys_only->params.p2_per_pixel, 64);
  EXPECT_EQ(keys_only->params.block_size, StereoParams{}.block_size);
}

TEST(StereoSettings, RefusalsSayWhatIsWrong) {
  auto unknown = parse_stereo_settings("checkerboard");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("chosen, before, chessboard"), std::string::npos);
  auto late_name = parse_stereo_settings("block=5;chessboard");
  ASSERT_FALSE(late_name.ok()) << "a name comes first";
  auto bad_block = parse_stereo_settings("chessboard;block=4");
  ASSERT_FALSE(bad_block.ok()) << "even windows are refused";
  auto bad_far = parse_stereo_settings("far=-1");
  ASSERT_FALSE(bad_far.ok());
  EXPECT_NE(bad_far.error().message.find("expected a depth in metres"), std::string::npos);
}

}  // namespace
}  // namespace nadir
