// SPDX-License-Identifier: BSD-3-Clause
#include "ToonScene.h"

#include "vtkToonMeshReader.h"
#include "vtkToonSphereSource.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtksys/CommandLineArguments.hxx"
#include "vtksys/SystemTools.hxx"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace toonscene
{

vtkSmartPointer<vtkPolyData> MakeSphere(int levels)
{
  vtkNew<vtkToonSphereSource> source;
  source->SetSubdivisionLevels(levels);
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& fileName, std::string* error)
{
  vtkNew<vtkToonMeshReader> reader;
  reader->SetFileName(fileName.c_str());
  reader->Update();
  if (*reader->GetErrorMessage())
  {
    if (error)
    {
      *error = reader->GetErrorMessage();
    }
    return nullptr;
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutput());
  return mesh;
}

vtkSmartPointer<vtkCamera> MakeCamera(
  vtkPolyData* mesh, double azimuth, double elevation, double zoom)
{
  // Bounds of the finite points only: one NaN or Inf must not throw the camera away.
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = mesh->GetPoint(p);
    if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
    {
      for (std::size_t k = 0; k < 3; ++k)
      {
        bounds[2 * k] = std::min(bounds[2 * k], x[k]);
        bounds[2 * k + 1] = std::max(bounds[2 * k + 1], x[k]);
      }
    }
  }
  if (bounds[0] > bounds[1])
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      bounds[2 * k] = -1.0;
      bounds[2 * k + 1] = 1.0;
    }
  }
  const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetFocalPoint(center);
  camera->SetViewUp(0.0, 1.0, 0.0);
  // Frames the bounding sphere in the 30-degree view angle, as vtkRenderer::ResetCamera.
  const double distance =
    (radius > 0.0 ? radius : 1.0) / std::sin(vtkMath::RadiansFromDegrees(15.0));
  camera->SetPosition(center[0], center[1], center[2] + distance);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(zoom);
  return camera;
}

vtkSmartPointer<vtkLight> MakeKeyLight()
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToCameraLight();
  light->SetPositional(false);
  light->SetPosition(-1.0, 1.0, 2.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  return light;
}

vtkSmartPointer<vtkRenderer> MakeRenderer(
  vtkCamera* camera, std::initializer_list<vtkLight*> lights)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetActiveCamera(camera);
  for (vtkLight* light : lights)
  {
    renderer->AddLight(light);
  }
  return renderer;
}

vtkSmartPointer<vtkActor> MakeActor(double ka, double kd, double ks, double n)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkProperty* property = actor->GetProperty();
  property->SetAmbient(ka);
  property->SetDiffuse(kd);
  property->SetSpecular(ks);
  property->SetSpecularPower(n);
  return actor;
}

const std::string* CommandLine::Last(const std::string& option) const
{
  const auto found = this->Values.find(option);
  return found != this->Values.end() && !found->second.empty() ? &found->second.back() : nullptr;
}

std::string ParseCommandLine(int argc, char* argv[], const std::vector<std::string>& valued,
  const std::vector<std::string>& flags, CommandLine& line)
{
  vtksys::CommandLineArguments arguments;
  arguments.Initialize(argc, argv);
  arguments.StoreUnusedArguments(true);
  for (const std::string& option : valued)
  {
    arguments.AddArgument(
      option.c_str(), vtksys::CommandLineArguments::SPACE_ARGUMENT, &line.Values[option], "");
  }
  std::map<std::string, bool> given;
  for (const std::string& option : flags)
  {
    arguments.AddBooleanArgument(option.c_str(), &given[option], "");
  }
  if (!arguments.Parse())
  {
    // vtksys stops at an option whose value is missing: the last argument.
    return std::string(argv[argc - 1]) + " needs a value (see --help)";
  }
  for (const auto& flag : given)
  {
    if (flag.second)
    {
      line.Flags.insert(flag.first);
    }
  }
  int unusedCount = 0;
  char** unused = nullptr;
  arguments.GetUnusedArguments(&unusedCount, &unused);
  std::string problem;
  for (int i = 1; i < unusedCount; ++i) // unused[0] is the program
  {
    const std::string argument = unused[i];
    if (argument.rfind('-', 0) == 0 && problem.empty())
    {
      problem = "unknown option or extra argument '" + argument + "' (see --help)";
    }
    line.Positional.push_back(argument);
  }
  arguments.DeleteRemainingArguments(unusedCount, &unused);
  return problem;
}

bool WriteAtomically(const std::string& fileName,
  const std::function<bool(const std::string& temporary)>& write, std::string* error)
{
  const std::string temporary =
    fileName + ".part" + vtksys::SystemTools::GetFilenameLastExtension(fileName);
  std::string problem;
  if (!write(temporary))
  {
    problem = fileName + ": cannot write the file";
  }
  else if (std::rename(temporary.c_str(), fileName.c_str()) != 0)
  {
    problem = fileName + ": cannot rename the temporary file into place";
  }
  if (problem.empty())
  {
    return true;
  }
  std::remove(temporary.c_str());
  if (error)
  {
    *error = problem;
  }
  return false;
}

bool WriteMeshAtomically(vtkPolyData* mesh, const std::string& fileName, std::string* error)
{
  return WriteAtomically(
    fileName,
    [mesh](const std::string& temporary)
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputData(mesh);
      writer->SetFileName(temporary.c_str());
      writer->SetDataModeToBinary();
      return writer->Write() != 0 && writer->GetErrorCode() == 0;
    },
    error);
}

bool WritePNGAtomically(vtkImageData* image, const std::string& fileName, std::string* error)
{
  return WriteAtomically(
    fileName,
    [image](const std::string& temporary)
    {
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputData(image);
      writer->SetFileName(temporary.c_str());
      writer->Write();
      return writer->GetErrorCode() == 0;
    },
    error);
}

void EventRecorder::Execute(vtkObject*, unsigned long, void* callData)
{
  ++this->Count;
  if (callData)
  {
    this->LastMessage = static_cast<const char*>(callData);
    if (this->FirstMessage.empty())
    {
      this->FirstMessage = this->LastMessage;
    }
  }
}

std::string EventRecorder::FirstLine() const
{
  const std::string trimmed =
    this->FirstMessage.substr(0, this->FirstMessage.find_last_not_of("\n ") + 1);
  return trimmed.substr(trimmed.rfind('\n') + 1);
}

vtkStandardNewMacro(TimeSeriesSource);

TimeSeriesSource::TimeSeriesSource()
{
  this->SetNumberOfInputPorts(0);
}

void TimeSeriesSource::AddStep(vtkPolyData* mesh)
{
  this->Steps.emplace_back(mesh);
  this->Modified();
}

int TimeSeriesSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  std::vector<double> times(this->Steps.size());
  for (std::size_t k = 0; k < times.size(); ++k)
  {
    times[k] = static_cast<double>(k);
  }
  info->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { 0.0, times.empty() ? 0.0 : times.back() };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int TimeSeriesSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (this->Steps.empty())
  {
    vtkErrorMacro("no time steps");
    return 0;
  }
  double time = 0.0;
  if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    time = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  const auto last = static_cast<double>(this->Steps.size() - 1);
  const auto step = static_cast<std::size_t>(std::lround(std::clamp(time, 0.0, last)));
  output->ShallowCopy(this->Steps[step]);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), static_cast<double>(step));
  return 1;
}

void UseHugePages(char* argv[])
{
  const char* choice = std::getenv("TOONHIGHLIGHTS_HUGE_PAGES");
  if (std::getenv("GLIBC_TUNABLES") || (choice && std::string(choice) == "0"))
  {
    return; // the user's tunables, or the user's choice
  }
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(mode, modes);
  if (modes.find("[madvise]") == std::string::npos)
  {
    return; // always: nothing to ask for; never: nothing to get
  }
  if (setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) == 0)
  {
    execv("/proc/self/exe", argv); // returns only on failure: go on as we are
    unsetenv("GLIBC_TUNABLES");
  }
}

}
