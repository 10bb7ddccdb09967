// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonArrayChanges
 * @brief   Which entries of a point array a filter's last execution may have changed, so a
 *          mapper uploads only those.
 *
 * The toon filters keep their per-point output arrays between executions and rewrite only
 * what a frame changes (the labels the search shaded, the projector ids around the
 * clusters). After such a write the filter records, in the array's vtkInformation, the
 * indices it may have changed (a superset) with the array's modification time before and
 * after the write. A consumer that holds the array's contents as of the earlier time (the
 * toon mappers' vertex buffers) needs only those entries; any other consumer, and anyone
 * after a modification the record does not describe (the array's time then differs from
 * the recorded one), reads the array whole. A write that may change everything clears the
 * record.
 */
#ifndef vtkToonArrayChanges_h
#define vtkToonArrayChanges_h

#include "ToonHighlightsFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <cstddef>          // for std::size_t
#include <initializer_list> // for std::initializer_list
#include <vector>           // for std::vector

class vtkDataArray;
class vtkIdTypeArray;
class vtkInformationIdTypeKey;
class vtkInformationObjectBaseKey;

class TOONHIGHLIGHTSFILTERS_EXPORT vtkToonArrayChanges : public vtkObject
{
public:
  static vtkToonArrayChanges* New();
  vtkTypeMacro(vtkToonArrayChanges, vtkObject);

  /// The array's modification time the recorded changes start from.
  static vtkInformationIdTypeKey* SINCE();
  /// The array's modification time right after the recorded write.
  static vtkInformationIdTypeKey* UNTIL();
  /// The indices that may differ between the two (a vtkIdTypeArray).
  static vtkInformationObjectBaseKey* INDICES();

#ifndef __VTK_WRAP__
  /**
   * After a write that changed at most the entries listed in `parts` of `array` (whose
   * contents, before, were those of modification time `since`): calls array->Modified()
   * and records the change. Indices may repeat and come in any order.
   */
  template <typename Index>
  static void Record(vtkDataArray* array, vtkMTimeType since,
    std::initializer_list<const std::vector<Index>*> parts);
#endif

  /// After a write that may have changed any entry: calls array->Modified() and drops the
  /// record.
  static void RecordEverything(vtkDataArray* array);

  /**
   * The indices of `array` that may have changed since its contents of modification time
   * `held` (what a consumer read last), or null when the consumer must read it whole.
   */
  static vtkIdTypeArray* Since(vtkDataArray* array, vtkMTimeType held);

protected:
  vtkToonArrayChanges() = default;
  ~vtkToonArrayChanges() override = default;

private:
  vtkToonArrayChanges(const vtkToonArrayChanges&) = delete;
  void operator=(const vtkToonArrayChanges&) = delete;

  static vtkIdTypeArray* Begin(vtkDataArray* array, vtkMTimeType since, std::size_t count);
};

#ifndef __VTK_WRAP__
#include "vtkIdTypeArray.h" // for the template

template <typename Index>
void vtkToonArrayChanges::Record(
  vtkDataArray* array, vtkMTimeType since, std::initializer_list<const std::vector<Index>*> parts)
{
  std::size_t count = 0;
  for (const std::vector<Index>* part : parts)
  {
    count += part->size();
  }
  vtkIdType* out = vtkToonArrayChanges::Begin(array, since, count)->GetPointer(0);
  for (const std::vector<Index>* part : parts)
  {
    for (const Index index : *part)
    {
      *out++ = static_cast<vtkIdType>(index);
    }
  }
}
#endif

#endif
