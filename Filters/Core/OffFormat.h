// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OffFormat.h
 * @brief Reader for the Object File Format (OFF) used by CGAL's data sets.
 *
 * Accepts the `OFF`, `COFF`, `NOFF` and `CNOFF` headers (per-vertex colours and normals
 * are skipped), `#` comments, and per-face colours after the indices. The counts in the
 * header are checked against the size of the file before anything is allocated, so a
 * header that promises a billion vertices is an error, not an allocation.
 */
#ifndef ToonHighlights_OffFormat_h
#define ToonHighlights_OffFormat_h

#include <cstdint>
#include <string>
#include <vector>

namespace toon
{

struct OffMesh
{
  std::vector<double> Points;            ///< xyz interleaved
  std::vector<std::int64_t> FaceOffsets; ///< NumberOfFaces + 1 entries
  std::vector<std::int64_t> FaceIndices;
};

/**
 * Parses OFF text. Returns false and sets `error` (one line naming the problem and, where
 * it applies, the line number) for a malformed file; `mesh` is then left empty.
 */
bool ParseOff(const std::string& text, OffMesh& mesh, std::string* error);

}

#endif
