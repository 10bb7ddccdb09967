// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonVertexAttributes
 * @brief   The toon mappers' per-vertex attributes in vertex buffers of their own, sent to
 *          the GPU only where they changed. Private to ToonHighlights::Rendering.
 *
 * The label (`ToonLabel` -> `toonLabel`) and the projector id (`HighlightProjectorId` ->
 * `toonProjector`) change on every camera move, but only around the highlights. VTK's
 * buffers would upload them whole (and the composite mapper every buffer of every block), so
 * the mappers keep them here instead: one float buffer per attribute for all the pieces
 * drawn, laid out as VTK lays out the pieces' points, and a copy of what the buffer holds.
 * Update() compares the arrays with that copy where they may have changed (the indices the
 * filter recorded with vtkToonArrayChanges, else every entry of an array whose modification
 * time moved) and uploads the changed ranges with glBufferSubData. A piece without the array
 * (or with one of the wrong size) reads the attribute's neutral value.
 */
#ifndef vtkToonVertexAttributes_h
#define vtkToonVertexAttributes_h

#include "vtkToonShading.h"

#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkType.h"

#include <array>
#include <vector>

class vtkDataArray;
class vtkOpenGLVertexArrayObject;
class vtkPolyData;
class vtkShaderProgram;
class vtkWindow;

class vtkToonVertexAttributes
{
public:
  using Piece = vtkToonShading::Piece;

  /// Brings the buffers up to date with `pieces` (the GL context current); returns the
  /// bytes sent to the GPU.
  vtkTypeInt64 Update(const std::vector<Piece>& pieces);

  /// Bytes held: each attribute's copy of its buffer (4 bytes a vertex on the CPU) and the
  /// buffer itself (as many on the GPU).
  vtkTypeInt64 GetHeldBytes() const;

  /// Adds the attributes the program reads to `vao` (the program bound).
  void Bind(vtkShaderProgram* program, vtkOpenGLVertexArrayObject* vao);

  /// The projector ids as the buffer holds them (buffer order: every piece's points at its
  /// StartVertex), for the pattern pass (vtkToonPatternPass).
  const std::vector<float>& GetProjectorIds() const { return this->Attributes[1].Held; }
  /// Counts the updates that changed the projector ids; after one, the indices that changed
  /// (sorted), or all of them when GetProjectorIdsRelaidOut() (a new layout).
  unsigned long GetProjectorIdsGeneration() const { return this->Attributes[1].Generation; }
  const std::vector<vtkIdType>& GetProjectorIdsChanged() const
  {
    return this->Attributes[1].Changed;
  }
  bool GetProjectorIdsRelaidOut() const { return this->Attributes[1].RelaidOut; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  struct Attribute
  {
    Attribute(const char* name, const char* array, float missing)
      : Name(name)
      , Array(array)
      , Missing(missing)
    {
    }
    const char* Name;  ///< in the shader
    const char* Array; ///< the point array
    float Missing;     ///< the value without the array
    vtkNew<vtkOpenGLBufferObject> Buffer;
    std::vector<float> Held; ///< what Buffer holds
    /// Per piece: where it starts, its point count, the array and its time Held is of.
    struct Source
    {
      vtkIdType Start;
      vtkIdType Count;
      vtkDataArray* Array;
      vtkMTimeType Time;
    };
    std::vector<Source> Sources;
    std::vector<vtkIdType> Changed; ///< indices into Held the last change sent
    std::vector<vtkIdType> Scratch; ///< the next change, while it is found
    unsigned long Generation = 0;   ///< updates that changed Held
    bool RelaidOut = false;         ///< the last change was a new layout (Changed empty)
  };

  vtkTypeInt64 Update(Attribute& attribute, const std::vector<Piece>& pieces);

  std::array<Attribute, 2> Attributes{ { { "toonLabel", "ToonLabel", 0.0F },
    { "toonProjector", "HighlightProjectorId", -1.0F } } };
};

#endif
