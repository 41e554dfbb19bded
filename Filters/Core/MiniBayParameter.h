// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayParameter.h
 * @brief One numeric parameter of a class as a fact: name, scene-file key, unit, default, range.
 *
 * The components keep their parameters in tables of these
 * (MiniBayCloudParameters.h, MiniBayCloudMapperParameters.h,
 * MiniBayTerrainParameters.h, MiniBayModelsParameters.h,
 * MiniBayMapParameters.h, MiniBayTransitParameters.h,
 * MiniBayStylizedParameters.h, MiniBayAtmosphereParameters.h), so that the
 * defaults, the set-clamps (vtkSetClampMacro with Min and Max), the scene
 * file's checks (JsonReader::Number and Integer with a parameter) and the
 * tests of the ParaView XML (Testing/Cxx/MiniBayParameterXMLCheck.h) read
 * one set of numbers.
 */
#ifndef MiniBayParameter_h
#define MiniBayParameter_h

namespace minibay
{
/// A numeric parameter of a class: its property, scene-file key, unit, default and range.
struct Parameter
{
  const char* Name;  ///< the property: Set<Name>/Get<Name>, the ParaView XML property
  const char* Key;   ///< the scene-file key, or nullptr when the scene file has none
  const char* Unit;  ///< "" when unitless
  double Default;
  double Min;        ///< inclusive
  double Max;        ///< inclusive
  bool Integer;
  bool Positive;     ///< must also be > 0 (the set-clamp keeps [Min, Max]; the request or scene file rejects 0)

  constexpr int IntDefault() const { return static_cast<int>(this->Default); }
  constexpr int IntMin() const { return static_cast<int>(this->Min); }
  constexpr int IntMax() const { return static_cast<int>(this->Max); }
  /// Whether `v` is valid (in range, > 0 when Positive; NaN is not).
  constexpr bool Accepts(double v) const
  {
    return v >= this->Min && v <= this->Max && (!this->Positive || v > 0.0);
  }
};
}

#endif
