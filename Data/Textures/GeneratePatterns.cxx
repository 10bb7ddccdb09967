// SPDX-License-Identifier: BSD-3-Clause
// Writes the built-in highlight patterns (white with alpha, 128 x 128 PNG) into a folder:
// star, sparkle (four-point), cross, streak (along the texture's t axis, the projector's up
// vector), ring and dots (halftone). Run by the build.
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>

namespace
{
constexpr int Size = 128;
constexpr double Pi = 3.14159265358979323846;

/// Coverage of a shape given as a signed distance (negative inside) in texture units,
/// anti-aliased over about one and a half pixels.
double Coverage(double distance)
{
  const double edge = 1.5 / Size;
  return std::clamp(0.5 - distance / edge, 0.0, 1.0);
}

using Shape = std::function<double(double x, double y)>; // x, y in [-0.5, 0.5]

/// A radial shape: inside where r < radius(theta).
double Radial(double x, double y, const std::function<double(double)>& radius)
{
  return Coverage(std::hypot(x, y) - radius(std::atan2(y, x)));
}

bool Write(const std::string& folder, const std::string& name, const Shape& shape)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(Size, Size, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const double x = (i + 0.5) / Size - 0.5;
      const double y = (j + 0.5) / Size - 0.5;
      unsigned char* p = pixels + 4 * (static_cast<std::ptrdiff_t>(j) * Size + i);
      p[0] = p[1] = p[2] = 255;
      p[3] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(shape(x, y), 0.0, 1.0)));
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  const std::string file = folder + "/" + name + ".png";
  writer->SetFileName(file.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::cerr << "toon-generate-patterns: cannot write " << file << "\n";
    return false;
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: toon-generate-patterns FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  bool ok = true;
  ok &= Write(folder, "star",
    [](double x, double y)
    {
      // Five arms: the radius peaks every 72 degrees, the first one pointing up (+t).
      return Radial(x, y,
        [](double theta)
        { return 0.17 + 0.30 * std::pow(std::abs(std::cos(2.5 * (theta - Pi / 2))), 6.0); });
    });
  ok &= Write(folder, "sparkle",
    [](double x, double y)
    {
      // Four long thin arms and a round core.
      const double arms = Radial(x, y,
        [](double theta) { return 0.04 + 0.44 * std::pow(std::abs(std::cos(2.0 * theta)), 40.0); });
      return std::max(arms, Coverage(std::hypot(x, y) - 0.09));
    });
  ok &= Write(folder, "cross",
    [](double x, double y)
    {
      const double bar = std::min(std::abs(x), std::abs(y)) - 0.07;
      return Coverage(std::max(bar, std::hypot(x, y) - 0.45));
    });
  ok &= Write(folder, "streak",
    [](double x, double y)
    {
      // A long ellipse along t: it shows which way the up vector points.
      const double e = std::hypot(x / 0.09, y / 0.46);
      return Coverage((e - 1.0) * 0.09);
    });
  ok &= Write(folder, "ring",
    [](double x, double y) { return Coverage(std::abs(std::hypot(x, y) - 0.32) - 0.06); });
  ok &= Write(folder, "dots",
    [](double x, double y)
    {
      // Halftone: a grid of dots shrinking away from the centre.
      const double cell = 1.0 / 8.0;
      const double cx = (std::floor(x / cell) + 0.5) * cell;
      const double cy = (std::floor(y / cell) + 0.5) * cell;
      const double radius = 0.45 * cell * std::clamp(1.0 - std::hypot(cx, cy) / 0.5, 0.0, 1.0);
      return Coverage(std::hypot(x - cx, y - cy) - radius);
    });
  return ok ? 0 : 1;
}
