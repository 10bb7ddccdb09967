// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVHighlightClusterFilter
 * @brief   vtkHighlightClusterFilter with its view given as properties (ParaView's filter).
 *
 * ParaView filters do not see the render view's camera, so the "Highlight Clusters" filter
 * proxy describes the view by a direction instead: a parallel projection looking along
 * ViewDirection (default -z, ParaView's initial view), lit by a headlight or by a
 * directional light towards LightDirection. Eq. (1) depends only on these directions under
 * a parallel projection, so the labels and clusters do not depend on where the data are.
 * The "Toon Highlights" representation uses the view's real camera instead.
 */
#ifndef vtkPVHighlightClusterFilter_h
#define vtkPVHighlightClusterFilter_h

#include "ToonHighlightsParaViewModule.h" // for export macro
#include "vtkHighlightClusterFilter.h"
#include "vtkNew.h" // for vtkNew

#include "vtkActor.h"    // for vtkNew<vtkActor>
#include "vtkCamera.h"   // for vtkNew<vtkCamera>
#include "vtkLight.h"    // for vtkNew<vtkLight>
#include "vtkRenderer.h" // for vtkNew<vtkRenderer>

class TOONHIGHLIGHTSPARAVIEW_EXPORT vtkPVHighlightClusterFilter : public vtkHighlightClusterFilter
{
public:
  static vtkPVHighlightClusterFilter* New();
  vtkTypeMacro(vtkPVHighlightClusterFilter, vtkHighlightClusterFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The direction the view looks along (default 0 0 -1) and its up vector (default 0 1 0).
  /// A zero direction is an error at update.
  void SetViewDirection(double x, double y, double z);
  vtkGetVector3Macro(ViewDirection, double);
  void SetViewUp(double x, double y, double z);
  vtkGetVector3Macro(ViewUp, double);
  ///@}

  ///@{
  /// A headlight (default) or a directional light shining from LightDirection (the vector
  /// towards the light, default 1 1 1).
  void SetUseHeadlight(bool headlight);
  vtkGetMacro(UseHeadlight, bool);
  void SetLightDirection(double x, double y, double z);
  vtkGetVector3Macro(LightDirection, double);
  ///@}

  ///@{
  /// The material (the filter's own vtkProperty, VTK's defaults) and the directional light's
  /// intensity, for a pipeline filter that has no actor.
  void SetAmbient(double ka);
  void SetDiffuse(double kd);
  void SetSpecular(double ks);
  void SetSpecularPower(double power);
  void SetLightIntensity(double intensity);
  ///@}

  /// RandomSeed for the randomized search, as an int for ParaView's properties.
  void SetSeed(int seed) { this->SetRandomSeed(static_cast<vtkTypeUInt64>(seed)); }

protected:
  vtkPVHighlightClusterFilter();
  ~vtkPVHighlightClusterFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double ViewDirection[3] = { 0.0, 0.0, -1.0 };
  double ViewUp[3] = { 0.0, 1.0, 0.0 };
  bool UseHeadlight = true;
  double LightDirection[3] = { 1.0, 1.0, 1.0 };

private:
  vtkPVHighlightClusterFilter(const vtkPVHighlightClusterFilter&) = delete;
  void operator=(const vtkPVHighlightClusterFilter&) = delete;

  void UpdateView();

  vtkNew<vtkCamera> ViewCamera;
  vtkNew<vtkLight> DirectionalLight;
  vtkNew<vtkRenderer> ViewRenderer;
  vtkNew<vtkActor> Material;
};

#endif
