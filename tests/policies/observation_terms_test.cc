// The one observation-term catalogue: names, sizes, which terms are privileged, which follow the commanded gait.
#include "policies/observation_terms.h"

#include <gtest/gtest.h>

namespace locobench::policies {
namespace {

TEST(ObservationTerms, CatalogueRoundTrips) {
  for (const std::string& name : ObsTermNames()) {
    const auto term = ObsTermFromName(name);
    ASSERT_TRUE(term.has_value()) << name;
    EXPECT_EQ(ObsTermName(*term), name);
  }
  EXPECT_EQ(ObsTermNames().size(), 13u);
  EXPECT_FALSE(ObsTermFromName("gait_command").has_value());
  EXPECT_EQ(ObsTermSize(ObsTerm::kHeightScan, 12, 187), 187);
  EXPECT_EQ(ObsTermSize(ObsTerm::kGaitClock, 12, 187), 8);
  EXPECT_EQ(ObsTermSize(ObsTerm::kJointVelocities, 12, 187), 12);
  EXPECT_EQ(ObsTermSize(ObsTerm::kBaseOrientation, 12, 187), 4);
  // The terrain map is a query for built-in controllers: no network reads it.
  EXPECT_FALSE(IsNetworkInput(ObsTerm::kTerrainMap));
  EXPECT_EQ(ObsTermSize(ObsTerm::kTerrainMap, 12, 187), 0);
  EXPECT_TRUE(IsNetworkInput(ObsTerm::kHeightScan));
}

TEST(ObservationTerms, OnlySimulatorQuantitiesArePrivileged) {
  int privileged = 0;
  for (const std::string& name : ObsTermNames()) privileged += IsPrivileged(*ObsTermFromName(name));
  EXPECT_EQ(privileged, 4);
  EXPECT_TRUE(IsPrivileged(ObsTerm::kTerrainMap));
  EXPECT_TRUE(IsPrivileged(ObsTerm::kBaseLinearVelocity));
  EXPECT_TRUE(IsPrivileged(ObsTerm::kHeightScan));
  EXPECT_TRUE(IsPrivileged(ObsTerm::kFootContacts));
  EXPECT_FALSE(IsPrivileged(ObsTerm::kBaseAngularVelocity));
}

TEST(ObservationTerms, ReadingTheGaitMeansFollowingIt) {
  EXPECT_FALSE(FollowsCommandedGait({ObsTerm::kJointPositions, ObsTerm::kVelocityCommand}));
  EXPECT_TRUE(FollowsCommandedGait({ObsTerm::kJointPositions, ObsTerm::kGaitClock}));
  EXPECT_TRUE(FollowsCommandedGait({ObsTerm::kGaitParameters}));
}

}  // namespace
}  // namespace locobench::policies
