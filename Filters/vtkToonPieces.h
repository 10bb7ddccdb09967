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
#include <type_traits>
#include <vector>

class vtkMultiProcessController;

class vtkToonPieces
{
public:
  explicit vtkToonPieces(vtkMultiProcessController* controller);

  /// More than one rank.
  bool Distributed() const { return this->Ranks > 1; }
  int Rank() const { return this->LocalRank; }
  int NumberOfRanks() const { return this->Ranks; }

  /// Whether `value` holds on any rank.
  bool Any(bool value) const;

  /// Every rank's `values`, in rank order (T trivially copyable).
  template <typename T>
  std::vector<std::vector<T>> Gather(const std::vector<T>& values) const
  {
    static_assert(std::is_trivially_copyable<T>::value, "sent as bytes");
    std::vector<char> bytes(values.size() * sizeof(T));
    if (!bytes.empty())
    {
      std::memcpy(bytes.data(), values.data(), bytes.size());
    }
    const std::vector<std::vector<char>> gathered = this->GatherBytes(bytes);
    std::vector<std::vector<T>> out(gathered.size());
    for (std::size_t r = 0; r < gathered.size(); ++r)
    {
      out[r].resize(gathered[r].size() / sizeof(T));
      if (!out[r].empty())
      {
        std::memcpy(out[r].data(), gathered[r].data(), out[r].size() * sizeof(T));
      }
    }
    return out;
  }

  /// Bytes sent by this rank through the calls above (for the scale-out report).
  long long GetSentBytes() const { return this->SentBytes; }

private:
  std::vector<std::vector<char>> GatherBytes(const std::vector<char>& bytes) const;

  vtkMultiProcessController* Controller = nullptr;
  int LocalRank = 0;
  int Ranks = 1;
  mutable long long SentBytes = 0;
};

#endif
