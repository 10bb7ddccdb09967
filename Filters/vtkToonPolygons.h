// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkToonPolygons.h
 * @brief A vtkPolyData's polygons and the triangles of its strips as the core's compressed
 *        polygon list (toon::PolygonList), and a fingerprint of its connectivity. Private to
 *        ToonHighlights::Filters.
 */
#ifndef vtkToonPolygons_h
#define vtkToonPolygons_h

#include "MeshGraph.h"

#include "vtkCellArray.h"
#include "vtkSmartPointer.h"

#include <cstdint>
#include <vector>

class vtkPolyData;

/// The storage behind a toon::PolygonList.
struct vtkToonPolygons
{
  /**
   * Collects the polygons of `mesh`, then the triangles of its strips (every other one
   * reversed, so that all keep the strip's orientation). Polygons in 64-bit storage without
   * strips (VTK's default) are not copied: the list points into the mesh's own cell array,
   * which this object holds on to.
   */
  void Collect(vtkPolyData* mesh);

  toon::PolygonList List() const
  {
    if (this->Viewed)
    {
      // vtkTypeInt64 is long long, std::int64_t long: the same 64-bit integers.
      static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "64-bit cell storage");
      return { reinterpret_cast<const std::int64_t*>(
                 this->Viewed->GetOffsetsArray64()->GetPointer(0)),
        reinterpret_cast<const std::int64_t*>(
          this->Viewed->GetConnectivityArray64()->GetPointer(0)),
        this->Viewed->GetNumberOfCells() };
    }
    return { this->Offsets.data(), this->Connectivity.data(),
      static_cast<std::int64_t>(this->Offsets.size()) - 1 };
  }

  /**
   * A 64-bit fingerprint of the mesh's connectivity: its point count and the offsets and
   * point ids of its polygons and strips (whatever their storage width). Two meshes with
   * the same fingerprint are taken to have the same cells: a time step that moves the points
   * of the same cells (what a reader delivers as new arrays every step) is recognised by it,
   * and the graph, patches and polygon links are kept. A different mesh colliding has odds of
   * about 2^-64. O(cells), a few milliseconds per million cells (on vtkSMPTools' threads:
   * the same value on any number). The last few are remembered by the cell arrays and their
   * modification times, so the filters of one pipeline hash a time step's new arrays once.
   */
  static std::uint64_t Fingerprint(vtkPolyData* mesh);

  /**
   * One flag per polygon of List() (the polygons, then each strip's triangles): 1 for a
   * cell that vtkGhostType marks DUPLICATECELL, a ghost copy of another piece's cell.
   * Empty when the mesh has no ghost cells.
   */
  static std::vector<std::uint8_t> GhostPolygons(vtkPolyData* mesh);

  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Connectivity;
  vtkSmartPointer<vtkCellArray> Viewed; ///< the polygons listed in place, when set
};

#endif
