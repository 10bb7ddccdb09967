// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPatternPass.h"

#include "vtkToonVertexAttributes.h"

#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtk_glew.h"

#include <algorithm>
#include <numeric>

namespace
{
template <typename T>
vtkTypeInt64 BytesOf(const std::vector<T>& values)
{
  return static_cast<vtkTypeInt64>(values.capacity()) * static_cast<vtkTypeInt64>(sizeof(T));
}
}

vtkToonPatternPass::vtkToonPatternPass()
{
  this->Helper.PrimitiveType = vtkOpenGLPolyDataMapper::PrimitiveTris;
}

void vtkToonPatternPass::Invalidate(const vtkStateStorage& triangles)
{
  if (triangles != this->Triangles)
  {
    this->Triangles = triangles;
    this->Read = false;
  }
}

vtkTypeInt64 vtkToonPatternPass::Group(vtkOpenGLIndexBufferObject* triangles, unsigned int vertices)
{
  // VTK's triangles as it drew them, read back in chunks (a bounded copy at any size) twice:
  // counted by their last (provoking) vertex, then placed.
  const auto count = static_cast<std::size_t>(triangles->IndexCount) / 3 * 3;
  const bool readable = count > 0 && triangles->GetHandle() != 0;
  constexpr std::size_t Chunk = std::size_t{ 3 } << 18; // indices, a multiple of 3
  std::vector<unsigned int> chunk(readable ? std::min(count, Chunk) : 0);
  vtkTypeInt64 bytes = 0;
  const auto forEachTriangle = [&](auto&& visit)
  {
    if (!readable)
    {
      return;
    }
    glBindBuffer(GL_COPY_READ_BUFFER, triangles->GetHandle());
    for (std::size_t begin = 0; begin < count; begin += Chunk)
    {
      const std::size_t n = std::min(Chunk, count - begin);
      glGetBufferSubData(GL_COPY_READ_BUFFER, static_cast<GLintptr>(begin * sizeof(unsigned int)),
        static_cast<GLsizeiptr>(n * sizeof(unsigned int)), chunk.data());
      bytes += static_cast<vtkTypeInt64>(n * sizeof(unsigned int));
      for (std::size_t t = 0; t < n; t += 3)
      {
        if (chunk[t] < vertices && chunk[t + 1] < vertices && chunk[t + 2] < vertices)
        {
          visit(&chunk[t]);
        }
      }
    }
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
  };
  this->First.assign(std::size_t{ vertices } + 1, 0);
  forEachTriangle([&](const unsigned int* triangle) { ++this->First[triangle[2] + 1U]; });
  std::partial_sum(this->First.begin(), this->First.end(), this->First.begin());
  this->ByVertex.assign(std::size_t{ 2 } * this->First.back(), 0);
  std::vector<unsigned int> next(this->First.begin(), this->First.end() - 1);
  forEachTriangle([&](const unsigned int* triangle)
    { std::copy_n(triangle, 2, &this->ByVertex[std::size_t{ 2 } * next[triangle[2]]++]); });
  return bytes;
}

vtkTypeInt64 vtkToonPatternPass::Update(vtkOpenGLIndexBufferObject* triangles,
  const vtkToonVertexAttributes& attributes,
  const std::vector<std::pair<vtkIdType, vtkIdType>>& pieces, std::vector<Range>& ranges)
{
  vtkTypeInt64 bytes = 0;
  const std::vector<float>& ids = attributes.GetProjectorIds();
  const auto vertices = static_cast<unsigned int>(ids.size());
  if (!this->Read)
  {
    bytes += this->Group(triangles, vertices);
    ++this->ReadCount;
    this->Read = true;
    this->Stale = true;
  }

  // The vertices with a projector: the changed ones merged into the last set, or all again
  // after a missed change or a new layout.
  const unsigned long generation = attributes.GetProjectorIdsGeneration();
  if (generation != this->Seen)
  {
    const std::vector<vtkIdType>& changed = attributes.GetProjectorIdsChanged();
    std::vector<unsigned int> marked;
    if (generation == this->Seen + 1 && this->Seen != 0 && !attributes.GetProjectorIdsRelaidOut())
    {
      marked.reserve(this->Marked.size() + changed.size());
      std::size_t i = 0;
      for (const vtkIdType index : changed)
      {
        const auto v = static_cast<unsigned int>(index);
        for (; i < this->Marked.size() && this->Marked[i] < v; ++i)
        {
          marked.push_back(this->Marked[i]);
        }
        i += i < this->Marked.size() && this->Marked[i] == v ? 1 : 0;
        if (v < vertices && ids[v] >= 0.0F)
        {
          marked.push_back(v);
        }
      }
      marked.insert(
        marked.end(), this->Marked.begin() + static_cast<std::ptrdiff_t>(i), this->Marked.end());
    }
    else
    {
      for (unsigned int v = 0; v < vertices; ++v)
      {
        if (ids[v] >= 0.0F)
        {
          marked.push_back(v);
        }
      }
    }
    this->Marked.swap(marked);
    this->Seen = generation;
    this->Stale = true;
  }

  if (this->Stale || pieces != this->Pieces)
  {
    this->Indices.clear();
    this->Ranges.assign(pieces.size(), Range{ 0, 0 });
    const auto grouped = static_cast<unsigned int>(this->First.size());
    std::size_t m = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p)
    {
      for (; m < this->Marked.size() && this->Marked[m] < pieces[p].first; ++m)
      {
      }
      this->Ranges[p].first = static_cast<vtkIdType>(this->Indices.size());
      for (; m < this->Marked.size() && this->Marked[m] < pieces[p].second; ++m)
      {
        const unsigned int v = this->Marked[m];
        for (unsigned int t = v + 1 < grouped ? this->First[v] : 0;
             v + 1 < grouped && t < this->First[v + 1]; ++t)
        {
          this->Indices.insert(this->Indices.end(),
            { this->ByVertex[std::size_t{ 2 } * t], this->ByVertex[std::size_t{ 2 } * t + 1], v });
        }
      }
      this->Ranges[p].second = static_cast<vtkIdType>(this->Indices.size());
    }
    if (!this->Indices.empty())
    {
      this->Helper.IBO->Upload(this->Indices, vtkOpenGLBufferObject::ElementArrayBuffer);
      bytes += static_cast<vtkTypeInt64>(this->Indices.size() * sizeof(unsigned int));
    }
    this->Helper.IBO->IndexCount = this->Indices.size();
    this->Pieces = pieces;
    this->Stale = false;
  }
  ranges = this->Ranges;
  return bytes;
}

vtkTypeInt64 vtkToonPatternPass::GetHeldBytes() const
{
  return BytesOf(this->ByVertex) + BytesOf(this->First) + BytesOf(this->Marked) +
    BytesOf(this->Indices) +
    static_cast<vtkTypeInt64>(this->Helper.IBO->IndexCount * sizeof(unsigned int));
}

void vtkToonPatternPass::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Helper.ReleaseGraphicsResources(window);
  this->Helper.IBO->IndexCount = 0;
  this->Read = false;
  this->Triangles.Clear();
  this->Seen = 0;
  this->Marked.clear();
  this->Pieces.clear();
  this->Stale = true;
}
