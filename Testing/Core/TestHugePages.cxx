// SPDX-License-Identifier: BSD-3-Clause
// toon::ReserveHuge and toon::AdviseHugePages against the kernel's own account of the
// process's memory: the mapping that holds a large array reserved by ReserveHuge carries the
// huge-page advice ("hg" in its VmFlags in /proc/self/smaps) where the kernel has
// transparent huge pages, and no advice is given to small arrays or when
// TOONHIGHLIGHTS_HUGE_PAGES=0.
#include "HugePages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// The VmFlags of the mapping that holds `address` ("" when none is found).
std::string FlagsAt(const void* address)
{
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line))
  {
    std::uintptr_t begin = 0;
    std::uintptr_t end = 0;
    char dash = 0;
    std::istringstream header(line);
    if (header >> std::hex >> begin >> dash >> end && dash == '-')
    {
      inside = begin <= at && at < end;
    }
    else if (inside && line.rfind("VmFlags:", 0) == 0)
    {
      return line.substr(8) + " ";
    }
  }
  return "";
}

bool Advised(const void* address)
{
  return FlagsAt(address).find(" hg ") != std::string::npos;
}

bool KernelHasHugePages()
{
  return std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled").good();
}
}

TEST(HugePages, LargeArraysAskForThemBeforeTheirFirstWrite)
{
  std::vector<double> large;
  toon::ReserveHuge(large, std::size_t{ 8 } << 20); // 64 MiB
  ASSERT_GE(large.capacity(), std::size_t{ 8 } << 20);
  EXPECT_FALSE(FlagsAt(large.data() + large.capacity() / 2).empty());
  EXPECT_EQ(Advised(large.data() + large.capacity() / 2), KernelHasHugePages());
  large.assign(std::size_t{ 8 } << 20, 1.0); // written after the advice: the same storage
  EXPECT_EQ(Advised(large.data() + large.capacity() / 2), KernelHasHugePages());

  // Reserving less than the capacity changes nothing.
  const double* storage = large.data();
  toon::ReserveHuge(large, 16);
  EXPECT_EQ(large.data(), storage);
}

TEST(HugePages, SmallArraysAndTheOffSwitchAskForNone)
{
  std::vector<char> small(toon::MinimumHugeBytes - 1);
  EXPECT_FALSE(toon::AdviseHugePages(small.data(), small.size()));
  EXPECT_FALSE(toon::AdviseHugePages(nullptr, std::size_t{ 64 } << 20));

  ASSERT_EQ(setenv("TOONHIGHLIGHTS_HUGE_PAGES", "0", 1), 0);
  std::vector<double> off;
  toon::ReserveHuge(off, std::size_t{ 8 } << 20);
  EXPECT_FALSE(Advised(off.data() + off.capacity() / 2));
  EXPECT_FALSE(toon::AdviseHugePages(off.data(), off.capacity() * sizeof(double)));
  ASSERT_EQ(unsetenv("TOONHIGHLIGHTS_HUGE_PAGES"), 0);
  EXPECT_EQ(
    toon::AdviseHugePages(off.data(), off.capacity() * sizeof(double)), KernelHasHugePages());
  EXPECT_EQ(Advised(off.data() + off.capacity() / 2), KernelHasHugePages());
}
