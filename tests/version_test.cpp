#include <gtest/gtest.h>

#include "chutedyn/version.hpp"

TEST(VersionTest, HeaderMatchesTheCMakeProject) {
  EXPECT_STREQ(CHUTEDYN_VERSION_STRING, CHUTEDYN_PROJECT_VERSION);
}
