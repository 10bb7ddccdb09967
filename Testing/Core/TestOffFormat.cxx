// SPDX-License-Identifier: BSD-3-Clause
#include "OffFormat.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(OffFormat, ReadsCommentsColoursAndPolygons)
{
  const std::string text = "OFF # a quad and a triangle\n"
                           "5 2 0\n"
                           "0 0 0\n1 0 0\n1 1 0\n0 1 0 # comment\n0.5 2 1e-3\n"
                           "4 0 1 2 3 255 0 0\n"
                           "3 3 2 4\n";
  toon::OffMesh mesh;
  std::string error;
  ASSERT_TRUE(toon::ParseOff(text, mesh, &error)) << error;
  ASSERT_EQ(mesh.Points.size(), 15U);
  EXPECT_DOUBLE_EQ(mesh.Points[14], 1e-3);
  EXPECT_EQ(mesh.FaceOffsets, (std::vector<std::int64_t>{ 0, 4, 7 }));
  EXPECT_EQ(mesh.FaceIndices, (std::vector<std::int64_t>{ 0, 1, 2, 3, 3, 2, 4 }));
}

TEST(OffFormat, RejectsBrokenFiles)
{
  struct Case
  {
    const char* Text;
    const char* Message;
  };
  const Case cases[] = {
    { "", "empty file" },
    { "PLY\n", "not an OFF file" },
    { "OFF\n3 1\n", "expected the counts" },
    { "OFF\n1000000000 1 0\n0 0 0\n", "more than the file can hold" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n", "more than the file can hold" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1        \n", "vertex 2 needs three coordinates" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "uses vertex 7, outside 0..2" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "uses vertex -1" },
    { "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "face 1 has no valid vertex count" },
    { "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "vertex 1 needs three coordinates" },
  };
  for (const Case& c : cases)
  {
    toon::OffMesh mesh;
    std::string error;
    EXPECT_FALSE(toon::ParseOff(c.Text, mesh, &error)) << c.Text;
    EXPECT_NE(error.find(c.Message), std::string::npos) << "got: " << error;
    EXPECT_TRUE(mesh.Points.empty());
  }
}

TEST(OffFormat, KeepsNonFiniteCoordinatesForTheFiltersToReject)
{
  toon::OffMesh mesh;
  ASSERT_TRUE(toon::ParseOff("OFF\n3 1 0\nnan 0 0\n1e400 0 0\n0 1 0\n3 0 1 2\n", mesh, nullptr));
  EXPECT_TRUE(std::isnan(mesh.Points[0]));
  EXPECT_TRUE(std::isinf(mesh.Points[3]));
}
