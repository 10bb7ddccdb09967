//VTK::Light::Impl
  toonPositionMCVSOutput = vertexMC;
  toonSpecularVSOutput = toonLabel > 1.5 ? 1.0 : 0.0;
  toonProjectorVSOutput = toonProjector;
