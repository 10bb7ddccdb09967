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

#include <cstring>
#include <memory>
#include <type_traits>
#include <vector>

class vtkDataArray;
class vtkMultiProcessController;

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
