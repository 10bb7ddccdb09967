// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ToonScene.h
 * @brief The built-in default scene shared by the command-line tools and the tests:
 *        a subdivided icosahedron on the unit sphere, a camera framing a mesh, a light.
 */
#ifndef ToonHighlights_ToonScene_h
#define ToonHighlights_ToonScene_h

#include "vtkSmartPointer.h"

#include <string>

class vtkCamera;
class vtkHighlightClusterFilter;
class vtkLight;
class vtkPolyData;
class vtkToonPolyDataMapper;

namespace toonscene
{

/// An icosahedron subdivided `levels` times (Loop), points pushed onto the unit sphere,
/// with exact sphere normals. Level 4 has 2,562 vertices, like the paper's sphere.
vtkSmartPointer<vtkPolyData> MakeSphere(int levels = 4);

/// Reads a mesh file; on failure returns nullptr and sets `error` to one line.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& fileName, std::string* error);

/// A perspective camera looking at the mesh's bounding sphere from +z (rotated by
/// azimuth/elevation degrees), at a distance that frames it.
vtkSmartPointer<vtkCamera> MakeCamera(
  vtkPolyData* mesh, double azimuth = 0.0, double elevation = 0.0, double zoom = 1.0);

/// The default key light: directional, from the upper left in front of the camera.
vtkSmartPointer<vtkLight> MakeKeyLight(vtkCamera* camera);

/// Copies the cluster filter's material, light and threshold into the mapper, so the
/// fragment mask and the tones use what the labels were computed with.
void MatchMapperToFilter(vtkToonPolyDataMapper* mapper, vtkHighlightClusterFilter* clusters);

/// Writes `mesh` as VTP through a temporary file and a rename, so a failure leaves nothing
/// half-written. Returns false and sets `error` on failure.
bool WriteMeshAtomically(vtkPolyData* mesh, const std::string& fileName, std::string* error);

}

#endif
