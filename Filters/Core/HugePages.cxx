// SPDX-License-Identifier: BSD-3-Clause
#include "HugePages.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace toon
{

bool AdviseHugePages(const void* data, std::size_t bytes)
{
  const char* choice = std::getenv("TOONHIGHLIGHTS_HUGE_PAGES");
  if (!data || bytes < MinimumHugeBytes || (choice && std::strcmp(choice, "0") == 0))
  {
    return false;
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t Huge = std::uintptr_t{ 2 } << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + Huge - 1) & ~(Huge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(Huge - 1);
  if (first >= last)
  {
    return false;
  }
  // NOLINTNEXTLINE(performance-no-int-to-ptr): madvise takes the page-aligned address
  return madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) == 0;
#else
  return false;
#endif
}

}
