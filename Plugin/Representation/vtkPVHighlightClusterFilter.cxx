// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVHighlightClusterFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkPVHighlightClusterFilter);

vtkPVHighlightClusterFilter::vtkPVHighlightClusterFilter()
{
  this->ViewCamera->ParallelProjectionOn();
  this->DirectionalLight->SetLightTypeToSceneLight();
  this->DirectionalLight->PositionalOff();
  this->ViewRenderer->SetActiveCamera(this->ViewCamera);
  this->UpdateView();
  this->SetRenderer(this->ViewRenderer);
  this->SetProp3D(this->Material);
}

void vtkPVHighlightClusterFilter::SetAmbient(double ka)
{
  this->Material->GetProperty()->SetAmbient(ka);
  this->Modified();
}

void vtkPVHighlightClusterFilter::SetDiffuse(double kd)
{
  this->Material->GetProperty()->SetDiffuse(kd);
  this->Modified();
}

void vtkPVHighlightClusterFilter::SetSpecular(double ks)
{
  this->Material->GetProperty()->SetSpecular(ks);
  this->Modified();
}

void vtkPVHighlightClusterFilter::SetSpecularPower(double power)
{
  this->Material->GetProperty()->SetSpecularPower(power);
  this->Modified();
}

void vtkPVHighlightClusterFilter::SetLightIntensity(double intensity)
{
  this->DirectionalLight->SetIntensity(intensity);
  this->Modified();
}

vtkPVHighlightClusterFilter::~vtkPVHighlightClusterFilter() = default;

void vtkPVHighlightClusterFilter::SetViewDirection(double x, double y, double z)
{
  this->ViewDirection[0] = x;
  this->ViewDirection[1] = y;
  this->ViewDirection[2] = z;
  this->UpdateView();
  this->Modified();
}

void vtkPVHighlightClusterFilter::SetViewUp(double x, double y, double z)
{
  this->ViewUp[0] = x;
  this->ViewUp[1] = y;
  this->ViewUp[2] = z;
  this->UpdateView();
  this->Modified();
}

void vtkPVHighlightClusterFilter::SetUseHeadlight(bool headlight)
{
  this->UseHeadlight = headlight;
  this->UpdateView();
  this->Modified();
}

void vtkPVHighlightClusterFilter::SetLightDirection(double x, double y, double z)
{
  this->LightDirection[0] = x;
  this->LightDirection[1] = y;
  this->LightDirection[2] = z;
  this->UpdateView();
  this->Modified();
}

void vtkPVHighlightClusterFilter::UpdateView()
{
  // Under a parallel projection only the direction matters: the camera looks at the origin
  // from one unit back along the view direction.
  double direction[3] = { this->ViewDirection[0], this->ViewDirection[1], this->ViewDirection[2] };
  if (vtkMath::Normalize(direction) > 0.0)
  {
    this->ViewCamera->SetFocalPoint(0.0, 0.0, 0.0);
    this->ViewCamera->SetPosition(-direction[0], -direction[1], -direction[2]);
    this->ViewCamera->SetViewUp(this->ViewUp);
    this->ViewCamera->OrthogonalizeViewUp();
  }
  this->DirectionalLight->SetFocalPoint(0.0, 0.0, 0.0);
  this->DirectionalLight->SetPosition(this->LightDirection);
  this->ViewRenderer->RemoveAllLights();
  if (!this->UseHeadlight)
  {
    this->ViewRenderer->AddLight(this->DirectionalLight);
  }
}

int vtkPVHighlightClusterFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* output)
{
  if (vtkMath::Norm(this->ViewDirection) == 0.0)
  {
    vtkErrorMacro("ViewDirection is zero: give the direction the view looks along");
    return 0;
  }
  if (!this->UseHeadlight && vtkMath::Norm(this->LightDirection) == 0.0)
  {
    vtkErrorMacro("LightDirection is zero: give the direction towards the light");
    return 0;
  }
  return this->Superclass::RequestData(request, inputs, output);
}

void vtkPVHighlightClusterFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ViewDirection: " << this->ViewDirection[0] << " " << this->ViewDirection[1]
     << " " << this->ViewDirection[2] << "\n";
  os << indent << "ViewUp: " << this->ViewUp[0] << " " << this->ViewUp[1] << " " << this->ViewUp[2]
     << "\n";
  os << indent << "UseHeadlight: " << (this->UseHeadlight ? "On" : "Off") << "\n";
  os << indent << "LightDirection: " << this->LightDirection[0] << " " << this->LightDirection[1]
     << " " << this->LightDirection[2] << "\n";
}
