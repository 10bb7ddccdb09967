// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HeldBytes.h
 * @brief What the core's structures hold in memory, for the filters' memory report
 *        (vtkHighlightClusterFilter::GetStateBytes and the projector filter's).
 */
#ifndef ToonHighlights_HeldBytes_h
#define ToonHighlights_HeldBytes_h

#include <cstdint>

namespace toon
{

/// The bytes `vectors` hold (their capacity, not their size).
template <typename... Vectors>
std::int64_t HeldBytes(const Vectors&... vectors)
{
  return (std::int64_t{ 0 } + ... +
    static_cast<std::int64_t>(vectors.capacity() * sizeof(typename Vectors::value_type)));
}

}

#endif
