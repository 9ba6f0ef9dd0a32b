// The figures and the pass rule on hand-made images, so that a broken comparer cannot pass everything.
#include "image_diff.h"

#include <gtest/gtest.h>

#include <cmath>

namespace conformance {
namespace {

Image solid(int width, int height, std::uint8_t value) {
    return {width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, value)};
}

TEST(ImageDiff, IdenticalImagesHaveNoDifference) {
    const auto stats = compareImages(solid(10, 10, 7), solid(10, 10, 7));
    EXPECT_TRUE(stats.comparable);
    EXPECT_EQ(stats.maxChannelDiff, 0);
    EXPECT_EQ(stats.shareDiffering, 0);
    EXPECT_TRUE(std::isinf(stats.psnr));
}

TEST(ImageDiff, CountsPixelsByThreshold) {
    Image candidate = solid(10, 10, 100);
    candidate.pixel(0, 0)[0] = 101; // 1 LSB: differs, but not by more than 1
    candidate.pixel(1, 0)[1] = 102; // 2 LSB
    candidate.pixel(2, 0)[3] = 109; // 9 LSB, in alpha
    const auto stats = compareImages(solid(10, 10, 100), candidate);
    EXPECT_EQ(stats.maxChannelDiff, 9);
    EXPECT_DOUBLE_EQ(stats.shareDiffering, 0.03);
    EXPECT_DOUBLE_EQ(stats.shareOver1, 0.02);
    EXPECT_DOUBLE_EQ(stats.shareOver8, 0.01);
}

TEST(ImageDiff, SizeMismatchIsNotComparableAndFails) {
    const auto stats = compareImages(solid(10, 10, 0), solid(10, 11, 0));
    EXPECT_FALSE(stats.comparable);
    EXPECT_FALSE(judge(stats, allowanceFrom(DiffStats{})).pass);
}

TEST(PassRule, FloorsApplyWhenSoftpipeAgreesExactly) {
    const Allowance allowance = allowanceFrom(compareImages(solid(4, 4, 0), solid(4, 4, 0)));
    EXPECT_DOUBLE_EQ(allowance.shareOver1, kFloorShareOver1);
    EXPECT_DOUBLE_EQ(allowance.shareOver8, kFloorShareOver8);
}

TEST(PassRule, CandidateMayNotExceedSoftpipe) {
    DiffStats softpipe;
    softpipe.comparable = true;
    softpipe.shareOver1 = 0.01;
    softpipe.shareOver8 = 0.005;
    const Allowance allowance = allowanceFrom(softpipe);
    DiffStats candidate = softpipe;
    EXPECT_TRUE(judge(candidate, allowance).pass);
    candidate.shareOver1 = 0.0101;
    EXPECT_FALSE(judge(candidate, allowance).pass);
    candidate.shareOver1 = 0.01;
    candidate.shareOver8 = 0.0051;
    EXPECT_FALSE(judge(candidate, allowance).pass);
}

} // namespace
} // namespace conformance
