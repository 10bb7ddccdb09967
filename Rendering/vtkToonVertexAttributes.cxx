// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonVertexAttributes.h"

#include "vtkToonArrayChanges.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkShaderProgram.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <algorithm>

namespace
{
/// Changed entries closer than this are sent in one range (fewer calls, a few more bytes).
constexpr vtkIdType RangeGap = 32;

/// The piece's array of that name when it has one value per point.
vtkDataArray* PointArray(vtkPolyData* piece, const char* name)
{
  vtkDataArray* array = piece->GetPointData()->GetArray(name);
  return array && array->GetNumberOfComponents() == 1 &&
      array->GetNumberOfTuples() == piece->GetNumberOfPoints()
    ? array
    : nullptr;
}

/// Calls `visit(value)` with a function that gives entry i of `array` as a float: direct
/// reads for the filters' types (unsigned char labels, float projector ids).
template <typename Visitor>
void WithValues(vtkDataArray* array, Visitor&& visit)
{
  if (auto* bytes = vtkUnsignedCharArray::FastDownCast(array))
  {
    const unsigned char* values = bytes->GetPointer(0);
    visit([values](vtkIdType i) { return static_cast<float>(values[i]); });
  }
  else if (auto* floats = vtkFloatArray::FastDownCast(array))
  {
    const float* values = floats->GetPointer(0);
    visit([values](vtkIdType i) { return values[i]; });
  }
  else
  {
    visit([array](vtkIdType i) { return static_cast<float>(array->GetComponent(i, 0)); });
  }
}
}

vtkTypeInt64 vtkToonVertexAttributes::GetHeldBytes() const
{
  vtkTypeInt64 bytes = 0;
  for (const Attribute& attribute : this->Attributes)
  {
    bytes += static_cast<vtkTypeInt64>(attribute.Held.capacity() * sizeof(float)); // the copy
    bytes += static_cast<vtkTypeInt64>(attribute.Held.size() * sizeof(float));     // the buffer
  }
  return bytes;
}

vtkTypeInt64 vtkToonVertexAttributes::Update(const std::vector<Piece>& drawn)
{
  // In buffer order: a composite mapper's blocks come in the order of their addresses,
  // which change on every execution.
  std::vector<Piece> pieces = drawn;
  std::stable_sort(pieces.begin(), pieces.end(),
    [](const Piece& a, const Piece& b) { return a.StartVertex < b.StartVertex; });
  vtkTypeInt64 bytes = 0;
  for (Attribute& attribute : this->Attributes)
  {
    bytes += this->Update(attribute, pieces);
  }
  return bytes;
}

vtkTypeInt64 vtkToonVertexAttributes::Update(Attribute& attribute, const std::vector<Piece>& pieces)
{
  // The layout: a new one (pieces added, removed, resized or moved) is uploaded whole.
  bool sameLayout = attribute.Sources.size() == pieces.size() && attribute.Buffer->GetHandle();
  vtkIdType total = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i)
  {
    const vtkIdType count = pieces[i].Data->GetNumberOfPoints();
    total = std::max(total, pieces[i].StartVertex + count);
    sameLayout = sameLayout && attribute.Sources[i].Start == pieces[i].StartVertex &&
      attribute.Sources[i].Count == count;
  }
  if (!sameLayout || attribute.Held.size() != static_cast<std::size_t>(total))
  {
    ++attribute.Generation;
    attribute.RelaidOut = true;
    attribute.Changed.clear();
    attribute.Held.assign(static_cast<std::size_t>(total), attribute.Missing);
    attribute.Sources.clear();
    for (const Piece& piece : pieces)
    {
      const vtkIdType count = piece.Data->GetNumberOfPoints();
      vtkDataArray* array = PointArray(piece.Data, attribute.Array);
      if (array)
      {
        float* out = attribute.Held.data() + piece.StartVertex;
        WithValues(array,
          [&](auto value)
          {
            for (vtkIdType k = 0; k < count; ++k)
            {
              out[k] = value(k);
            }
          });
      }
      attribute.Sources.push_back(
        { piece.StartVertex, count, array, array ? array->GetMTime() : 0 });
    }
    if (attribute.Held.empty())
    {
      return 0;
    }
    attribute.Buffer->Upload(attribute.Held, vtkOpenGLBufferObject::ArrayBuffer);
    return static_cast<vtkTypeInt64>(attribute.Held.size()) * vtkTypeInt64{ sizeof(float) };
  }

  // The same layout: compare with what the buffer holds where the arrays may have changed.
  std::vector<vtkIdType>& changed = attribute.Scratch;
  changed.clear();
  bool ordered = true;
  for (Attribute::Source& source : attribute.Sources)
  {
    const Piece& piece = pieces[&source - attribute.Sources.data()];
    vtkDataArray* array = PointArray(piece.Data, attribute.Array);
    const vtkMTimeType time = array ? array->GetMTime() : 0;
    if (array == source.Array && time == source.Time)
    {
      continue;
    }
    float* held = attribute.Held.data() + source.Start;
    const auto note = [&](vtkIdType k, float value)
    {
      if (held[k] != value)
      {
        held[k] = value;
        ordered = ordered && (changed.empty() || changed.back() < source.Start + k);
        changed.push_back(source.Start + k);
      }
    };
    vtkIdTypeArray* hint =
      array && array == source.Array ? vtkToonArrayChanges::Since(array, source.Time) : nullptr;
    if (!array)
    {
      for (vtkIdType k = 0; k < source.Count; ++k)
      {
        note(k, attribute.Missing);
      }
    }
    else if (hint)
    {
      const vtkIdType* indices = hint->GetPointer(0);
      const vtkIdType n = hint->GetNumberOfValues();
      WithValues(array,
        [&](auto value)
        {
          for (vtkIdType j = 0; j < n; ++j)
          {
            const vtkIdType k = indices[j];
            if (k >= 0 && k < source.Count)
            {
              note(k, value(k));
            }
          }
        });
    }
    else
    {
      WithValues(array,
        [&](auto value)
        {
          for (vtkIdType k = 0; k < source.Count; ++k)
          {
            note(k, value(k));
          }
        });
    }
    source.Array = array;
    source.Time = time;
  }
  if (changed.empty())
  {
    return 0; // the last change stays what Changed holds
  }
  if (!ordered)
  {
    std::sort(changed.begin(), changed.end());
  }
  ++attribute.Generation;
  attribute.RelaidOut = false;
  attribute.Changed.swap(changed); // the old list becomes the next update's scratch
  attribute.Buffer->Bind();
  vtkTypeInt64 bytes = 0;
  const std::vector<vtkIdType>& sent = attribute.Changed;
  for (std::size_t i = 0; i < sent.size();)
  {
    const vtkIdType begin = sent[i];
    vtkIdType end = begin + 1;
    for (++i; i < sent.size() && sent[i] <= end + RangeGap; ++i)
    {
      end = sent[i] + 1;
    }
    const auto size = static_cast<GLsizeiptr>((end - begin) * vtkIdType{ sizeof(float) });
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(begin * vtkIdType{ sizeof(float) }),
      size, attribute.Held.data() + begin);
    bytes += size;
  }
  attribute.Buffer->Release();
  return bytes;
}

void vtkToonVertexAttributes::Bind(vtkShaderProgram* program, vtkOpenGLVertexArrayObject* vao)
{
  for (Attribute& attribute : this->Attributes)
  {
    if (program->IsAttributeUsed(attribute.Name) && attribute.Buffer->GetHandle())
    {
      vao->Bind();
      vao->AddAttributeArray(
        program, attribute.Buffer, attribute.Name, 0, sizeof(float), VTK_FLOAT, 1, false);
    }
  }
}

void vtkToonVertexAttributes::ReleaseGraphicsResources(vtkWindow*)
{
  for (Attribute& attribute : this->Attributes)
  {
    attribute.Buffer->ReleaseGraphicsResources();
    attribute.Sources.clear();
    attribute.Held.clear();
  }
}
