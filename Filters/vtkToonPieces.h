// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkToonPieces.h
 * @brief The ranks of ParaView's distributed engine as the cluster filter talks to them:
 *        collective calls over a vtkMultiProcessController. Private to ToonHighlights::Filters.
 *
 * Every call is collective: each rank of the controller makes it, in the same order, or
 * the ranks wait for each other forever. With no controller, or one process, there is one
 * piece and nothing travels.
 */
#ifndef vtkToonPieces_h
#define vtkToonPieces_h

#include "vtkSmartPointer.h"

#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <type_traits>
#include <vector>

class vtkCompositeDataSet;
class vtkDataArray;
class vtkInformation;
class vtkInformationVector;
class vtkMultiProcessController;
class vtkObject;
class vtkPolyData;

class vtkToonPieces
{
public:
  explicit vtkToonPieces(vtkMultiProcessController* controller);

  /// More than one rank.
  bool Distributed() const { return this->Ranks > 1; }
  int Rank() const { return this->LocalRank; }
  int NumberOfRanks() const { return this->Ranks; }

  /**
   * The order key of point `p` (toon::PieceMerge.h): its global id when the mesh has
   * `globalIds`, else this rank and `p` (rank * 2^40 + p).
   */
  long long OrderKey(vtkDataArray* globalIds, long long p) const;

  /// Whether `value` holds on any rank.
  bool Any(bool value) const;

  /// Every rank's `values`, in rank order (T trivially copyable).
  template <typename T>
  std::vector<std::vector<T>> Gather(const std::vector<T>& values) const
  {
    static_assert(std::is_trivially_copyable<T>::value, "sent as bytes");
    if (!this->Distributed())
    {
      return { values };
    }
    std::vector<long long> offsets;
    const std::unique_ptr<char[]> all = this->GatherBytes(
      reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T), offsets);
    std::vector<std::vector<T>> out(static_cast<std::size_t>(this->Ranks));
    for (std::size_t r = 0; r < out.size(); ++r)
    {
      out[r].resize(static_cast<std::size_t>(offsets[r + 1] - offsets[r]) / sizeof(T));
      if (!out[r].empty())
      {
        std::memcpy(out[r].data(), all.get() + offsets[r], out[r].size() * sizeof(T));
      }
    }
    return out;
  }

  /// Bytes sent by this rank through the calls above (for the scale-out report).
  long long GetSentBytes() const { return this->SentBytes; }

  /**
   * Composite input, handled by the filters themselves rather than by the composite
   * pipeline's loop: that loop runs a filter once per non-null leaf, so a rank whose leaf is
   * null (ParaView's multiblock readers leave each leaf on one rank) would skip the
   * collective calls and the others would wait forever.
   *
   * FillInputPortInformation / FillOutputPortInformation: the port takes vtkPolyData and
   * composite data of vtkPolyData leaves; the output is of the input's type
   * (RequestDataObject, for REQUEST_DATA_OBJECT).
   */
  static void FillPolyDataOrCompositeInput(vtkInformation* info);
  static void FillDataObjectOutput(vtkInformation* info);
  static int RequestDataObject(
    vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  /// One leaf's execution: its mesh, its output, its flat index and the pieces it is on.
  using LeafStep = std::function<bool(
    vtkPolyData* input, vtkPolyData* output, unsigned int leaf, const vtkToonPieces&)>;

  /**
   * `step` for each vtkPolyData leaf of `input`, into `output` (input's structure).
   * Distributed, every rank runs it for every leaf of the structure, in flat order: where
   * its leaf is null (or not a vtkPolyData, an error), with `empty[leaf]` (kept across
   * executions, so the filter keeps that leaf's state), and that output leaf holds no points
   * but what every rank gets (the cluster and projector tables). When the
   * ranks' structures differ (a collective check), an error, and each rank runs its own
   * leaves alone (a warning from `self`). False when a step failed or a leaf is not a
   * vtkPolyData (an error).
   */
  bool RunOnLeaves(vtkObject* self, vtkCompositeDataSet* input, vtkCompositeDataSet* output,
    std::map<unsigned int, vtkSmartPointer<vtkPolyData>>& empty, const LeafStep& step) const;

  /**
   * A filter's RequestData: `step` on its vtkPolyData input, or RunOnLeaves on composite
   * input (the output made by RequestDataObject). False when it failed (no usable output,
   * an input of another type, a failed step).
   */
  bool Execute(vtkObject* self, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, std::map<unsigned int, vtkSmartPointer<vtkPolyData>>& empty,
    const LeafStep& step) const;

private:
  /// Every rank's bytes one after the other; rank r's from offsets[r] to offsets[r + 1].
  std::unique_ptr<char[]> GatherBytes(
    const char* bytes, std::size_t length, std::vector<long long>& offsets) const;

  vtkMultiProcessController* Controller = nullptr;
  int LocalRank = 0;
  int Ranks = 1;
  mutable long long SentBytes = 0;
};

#endif
