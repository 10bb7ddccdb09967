// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkToonPolygons.h
 * @brief A vtkPolyData's polygons and the triangles of its strips as the core's compressed
 *        polygon list (toon::PolygonList). Private to ToonHighlights::Filters.
 */
#ifndef vtkToonPolygons_h
#define vtkToonPolygons_h

#include "MeshGraph.h"

#include <cstdint>
#include <vector>

class vtkPolyData;

/// The storage behind a toon::PolygonList.
struct vtkToonPolygons
{
  /// Collects the polygons of `mesh`, then the triangles of its strips (every other one
  /// reversed, so that all keep the strip's orientation).
  void Collect(vtkPolyData* mesh);

  toon::PolygonList List() const
  {
    return { this->Offsets.data(), this->Connectivity.data(),
      static_cast<std::int64_t>(this->Offsets.size()) - 1 };
  }

  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Connectivity;
};

#endif
