// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HugePages.h
 * @brief Transparent huge pages for the core's large arrays: at 10^7 points a mesh's first
 *        execution is mostly first touches of new memory, and a kernel that gives huge
 *        pages only where asked (Debian 12: `[madvise]`) serves them one 4 KiB page fault
 *        at a time.
 *
 * A library cannot set glibc's `glibc.malloc.hugetlb` tunable (read when a process starts),
 * so the arrays that dominate set-up ask for huge pages themselves, before their first
 * write: ReserveHuge(v, n) in place of v.reserve(n). Arrays under MinimumHugeBytes, and
 * every array when the environment has TOONHIGHLIGHTS_HUGE_PAGES=0, are left as they are.
 */
#ifndef ToonHighlights_HugePages_h
#define ToonHighlights_HugePages_h

#include <cstddef>

namespace toon
{

/// Arrays from this size on ask for huge pages (two of them, 2 MiB each).
constexpr std::size_t MinimumHugeBytes = std::size_t{ 4 } << 20;

/**
 * Advises the kernel to back the whole 2 MiB pages inside [data, data + bytes) with
 * transparent huge pages (madvise MADV_HUGEPAGE; memory already touched keeps its pages
 * until the kernel collapses them). True when the advice was given: `bytes` at least
 * MinimumHugeBytes, TOONHIGHLIGHTS_HUGE_PAGES not 0, and the platform has the call.
 */
bool AdviseHugePages(const void* data, std::size_t bytes);

/// v.reserve(size), and when that allocated, AdviseHugePages on the new storage (before
/// anything is written to it).
template <typename Vector>
void ReserveHuge(Vector& v, std::size_t size)
{
  if (v.capacity() < size)
  {
    v.reserve(size);
    AdviseHugePages(v.data(), size * sizeof(typename Vector::value_type));
  }
}

/// AdviseHugePages on the storage of a VTK data array just sized (anything with
/// GetVoidPointer, GetDataSize and GetDataTypeSize), before it is written.
template <typename Array>
void AdviseHugePages(Array* array)
{
  AdviseHugePages(array->GetVoidPointer(0),
    static_cast<std::size_t>(array->GetDataSize()) *
      static_cast<std::size_t>(array->GetDataTypeSize()));
}

}

#endif
