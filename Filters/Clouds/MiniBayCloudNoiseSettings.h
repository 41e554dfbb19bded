// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudNoiseSettings.h
 * @brief The noise and shape settings every cloud baker hands vtkMiniBayCloudSource.
 *
 * One set of values, with the sources' defaults (MiniBayCloudParameters.h),
 * for whoever configures a cloud source: a scene file's `clouds` section and
 * `minibay bake`'s options. ApplyTo() sets them on a vtkMiniBayCloudSource or
 * vtkMiniBayCloudFieldSource.
 */
#ifndef MiniBayCloudNoiseSettings_h
#define MiniBayCloudNoiseSettings_h

#include "MiniBayCloudParameters.h" // For the defaults

namespace minibay
{
struct CloudNoiseSettings
{
  double VoxelSize = CloudSourceParameters::VoxelSize.Default;
  int Octaves = CloudSourceParameters::Octaves.IntDefault();
  double Persistence = CloudSourceParameters::Persistence.Default;
  double Lacunarity = CloudSourceParameters::Lacunarity.Default;
  double Frequency = CloudSourceParameters::Frequency.Default;
  double NoiseStrength = CloudSourceParameters::NoiseStrength.Default;
  double FalloffStart = CloudSourceParameters::FalloffStart.Default;
  double FalloffEnd = CloudSourceParameters::FalloffEnd.Default;
  double DensityScale = CloudSourceParameters::DensityScale.Default;
  double Wind[3] = { 1.0, 0.0, 0.0 };
  double WindSpeed = CloudSourceParameters::WindSpeed.Default;
  int Seed = CloudSourceParameters::Seed.IntDefault();
  double MemoryBudget = CloudSourceParameters::MemoryBudget.Default;

  /// Set every value on a cloud source (vtkMiniBayCloudSource or vtkMiniBayCloudFieldSource).
  template <class Source>
  void ApplyTo(Source* source) const
  {
    source->SetVoxelSize(this->VoxelSize);
    source->SetOctaves(this->Octaves);
    source->SetPersistence(this->Persistence);
    source->SetLacunarity(this->Lacunarity);
    source->SetFrequency(this->Frequency);
    source->SetNoiseStrength(this->NoiseStrength);
    source->SetFalloffStart(this->FalloffStart);
    source->SetFalloffEnd(this->FalloffEnd);
    source->SetDensityScale(this->DensityScale);
    source->SetWind(this->Wind[0], this->Wind[1], this->Wind[2]);
    source->SetWindSpeed(this->WindSpeed);
    source->SetSeed(this->Seed);
    source->SetMemoryBudget(this->MemoryBudget);
  }
};
}

#endif
