// SPDX-License-Identifier: BSD-3-Clause
// The hostile corpus (Testing/Data/hostile/generate_hostile.py) through the reader and the
// filters directly, in every search mode: an output with no NaN in any array, or an error.
#include "FilterTestUtilities.h"
#include "ToonScene.h"
#include "vtkHighlightClusterFilter.h"
#include "vtkHighlightProjectorFilter.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtksys/Directory.hxx"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
/// Arrays of `data` holding a NaN, by name.
std::vector<std::string> ArraysWithNaN(vtkFieldData* data)
{
  std::vector<std::string> bad;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a);
    if (!array || !array->GetName())
    {
      continue;
    }
    const std::string name = array->GetName();
    if (name == "Normals")
    {
      continue; // the input's own normals are passed through as given
    }
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      if (std::isnan(array->GetComponent(i / array->GetNumberOfComponents(),
            static_cast<int>(i % array->GetNumberOfComponents()))))
      {
        bad.push_back(name);
        break;
      }
    }
  }
  return bad;
}
}

TEST(HostileInput, FiltersGiveAnOutputWithoutNaNOrAnError)
{
  vtksys::Directory corpus;
  ASSERT_TRUE(corpus.Load(TOONHIGHLIGHTS_HOSTILE_DIR)) << TOONHIGHLIGHTS_HOSTILE_DIR;
  int meshes = 0;
  for (unsigned long f = 0; f < corpus.GetNumberOfFiles(); ++f)
  {
    const std::string name = corpus.GetFile(f);
    if (name == "." || name == "..")
    {
      continue;
    }
    std::string error;
    vtkSmartPointer<vtkPolyData> mesh =
      toonscene::ReadMesh(std::string(TOONHIGHLIGHTS_HOSTILE_DIR) + "/" + name, &error);
    if (!mesh)
    {
      EXPECT_FALSE(error.empty()) << name;
      EXPECT_EQ(error.find('\n'), std::string::npos) << name << ": " << error;
      continue;
    }
    ++meshes;
    for (int mode = 0; mode < 3; ++mode)
    {
      vtkNew<vtkHighlightClusterFilter> clusters;
      clusters->GlobalWarningDisplayOff();
      clusters->SetInputData(mesh);
      clusters->SetCamera(toonscene::MakeCamera(mesh));
      clusters->SetSearchMode(mode);
      vtkNew<vtkHighlightProjectorFilter> projectors;
      projectors->SetInputConnection(clusters->GetOutputPort());
      projectors->Update();
      vtkPolyData* out = projectors->GetOutput();
      const std::string label = name + " mode " + std::to_string(mode);
      EXPECT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints()) << label;
      const auto pointNaN = ArraysWithNaN(out->GetPointData());
      const auto fieldNaN = ArraysWithNaN(out->GetFieldData());
      EXPECT_TRUE(pointNaN.empty())
        << label << ": NaN in " << (pointNaN.empty() ? "" : pointNaN[0]);
      EXPECT_TRUE(fieldNaN.empty())
        << label << ": NaN in " << (fieldNaN.empty() ? "" : fieldNaN[0]);
    }
  }
  EXPECT_GT(meshes, 10);
  vtkObject::GlobalWarningDisplayOn();
}
