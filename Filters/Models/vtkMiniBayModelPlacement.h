// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayModelPlacement
 * @brief   places a model at a longitude/latitude/altitude in the scene frame
 *
 * Input 0 is a model in its own units: a vtkPointSet (vtkPolyData, ...) or a
 * composite of them (the output of vtkMiniBayGLTFModelReader). The output is
 * the same data moved into the scene frame (vtkMiniBayFrame) and stamped
 * with it. Optional input 1 is the terrain (polydata in the same frame, e.g.
 * vtkMiniBayTerrainSource) for AltitudeMode RELATIVE_TO_TERRAIN.
 *
 * The model matrix is, applied right to left:
 * `T(position) * Rz(-heading) * Rx(pitch) * Ry(roll) * S(scale * k) * A`
 * where A turns the model's axes into scene axes (glTF: +Y up, +Z forward,
 * so +X is the model's left; or already Z-up with +Y forward), heading turns
 * clockwise from north (90 faces east), pitch lifts the nose, roll lowers
 * the right side, and k = vtkMiniBayFrame::AltitudeScale(latitude) keeps a
 * meter a meter away from the frame's origin latitude.
 *
 * With RELATIVE_TO_TERRAIN the model is ground clamped: its lowest point
 * (after rotation and scale) sits at the terrain height under its position
 * (MiniBayTerrainProbe, shared with every other ground clamp of the terrain;
 * or at GroundHeight, if no terrain is connected and
 * UseGroundHeight is on), plus Altitude meters.
 *
 * Bad parameters are not clamped silently: a non-finite value, a latitude
 * outside Web Mercator, a longitude outside [-180, 180], a pitch outside
 * [-90, 90], a scale <= 0, a position off the terrain, or inputs in two
 * different frames fail the request with an error naming the parameter.
 *
 * The placement matrix is also stored in the output's field data
 * (`MiniBayPlacementMatrix`, 16 doubles, row-major) and is available from
 * GetPlacementMatrix() after an update.
 *
 * @sa vtkMiniBayFrame, vtkMiniBayGLTFModelReader, vtkMiniBaySceneCatalog
 */
#ifndef vtkMiniBayModelPlacement_h
#define vtkMiniBayModelPlacement_h

#include "MiniBayModelsModule.h" // For export macro
#include "MiniBayModelsParameters.h" // For the parameters' defaults and ranges
#include "vtkPassInputTypeAlgorithm.h"
#include <memory> // For the terrain probe

class vtkTransform;

#include <string> // For CheckPlacement

class vtkAlgorithmOutput;
class vtkCompositeDataSet;
class vtkMiniBayFrame;
class vtkPolyData;
namespace minibay
{
class TerrainProbe;
}
class vtkMatrix4x4;

class MINIBAYMODELS_EXPORT vtkMiniBayModelPlacement : public vtkPassInputTypeAlgorithm
{
public:
  static vtkMiniBayModelPlacement* New();
  vtkTypeMacro(vtkMiniBayModelPlacement, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum AltitudeModes
  {
    ABSOLUTE = 0,
    RELATIVE_TO_TERRAIN = 1
  };
  enum ModelAxesTypes
  {
    GLTF_Y_UP = 0, ///< +Y up, +Z forward (glTF's convention)
    Z_UP = 1       ///< +Z up, +Y forward (already scene axes)
  };

  ///@{
  /**
   * The scene frame's origin (lon, lat degrees; alt meters). Default
   * vtkMiniBayFrame::GetDefaultOrigin().
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /**
   * Position: longitude and latitude in degrees (WGS84), altitude in meters
   * (above sea level, or above the terrain in RELATIVE_TO_TERRAIN mode).
   * Default (-122.4375, 37.75, 0). Checked at execution, not clamped
   * (ranges: MiniBayModelsParameters.h, ModelPlacementParameters).
   */
  vtkSetMacro(Longitude, double);
  vtkGetMacro(Longitude, double);
  vtkSetMacro(Latitude, double);
  vtkGetMacro(Latitude, double);
  vtkSetMacro(Altitude, double);
  vtkGetMacro(Altitude, double);
  void SetPosition(double lon, double lat, double alt);
  ///@}

  ///@{
  /**
   * Orientation in degrees: heading clockwise from north (any value, default
   * 0), pitch nose up in [-90, 90] (default 0), roll right side down (any
   * value, default 0).
   */
  vtkSetMacro(Heading, double);
  vtkGetMacro(Heading, double);
  vtkSetMacro(Pitch, double);
  vtkGetMacro(Pitch, double);
  vtkSetMacro(Roll, double);
  vtkGetMacro(Roll, double);
  ///@}

  ///@{
  /**
   * Meters per model unit, in (0, 1e6]. Default 1. Checked at execution.
   */
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * ABSOLUTE (default) or RELATIVE_TO_TERRAIN (ground clamped; needs input 1).
   */
  vtkSetClampMacro(AltitudeMode, int, ABSOLUTE, RELATIVE_TO_TERRAIN);
  vtkGetMacro(AltitudeMode, int);
  void SetAltitudeModeToAbsolute() { this->SetAltitudeMode(ABSOLUTE); }
  void SetAltitudeModeToRelativeToTerrain() { this->SetAltitudeMode(RELATIVE_TO_TERRAIN); }
  ///@}

  ///@{
  /**
   * The model's axes: GLTF_Y_UP (default) or Z_UP.
   */
  vtkSetClampMacro(ModelAxes, int, GLTF_Y_UP, Z_UP);
  vtkGetMacro(ModelAxes, int);
  ///@}

  ///@{
  /**
   * A known ground height (scene z, meters) under the model, used in
   * RELATIVE_TO_TERRAIN mode when no terrain is connected to input 1 (for
   * example when the caller samples the terrain itself). Default off, 0.
   */
  vtkSetMacro(UseGroundHeight, bool);
  vtkGetMacro(UseGroundHeight, bool);
  vtkBooleanMacro(UseGroundHeight, bool);
  vtkSetMacro(GroundHeight, double);
  vtkGetMacro(GroundHeight, double);
  ///@}

  /// The terrain for ground clamping (input port 1).
  void SetTerrainConnection(vtkAlgorithmOutput* port);
  void SetTerrainData(vtkDataObject* terrain);

  /// The matrix of the last execution (model units -> scene meters).
  void GetPlacementMatrix(vtkMatrix4x4* matrix) const;

  /// Number of times RequestData ran (to verify that pipelines re-execute only what changed).
  vtkGetMacro(ExecutionCount, int);

  /**
   * Rotation from model axes to scene axes for a heading/pitch/roll (degrees)
   * and model-axes convention, as a row-major 3x3 matrix.
   */
  static void OrientationMatrix(double heading, double pitch, double roll, int modelAxes,
    double m[3][3]);

  /**
   * Set `out` to the model-to-scene axes turn of a model-axes convention
   * (heading, pitch and roll 0), scaled by `scale`: a model in scene axes and
   * meters, ready to be placed (instanced cars, vtkMiniBayTrainCars).
   */
  static void SceneAxesTransform(int modelAxes, double scale, vtkTransform* out);

  /**
   * Check placement values; on failure return false with a one-line message
   * naming the parameter.
   */
  static bool CheckPlacement(double lon, double lat, double alt, double heading, double pitch,
    double roll, double scale, std::string* message);

  /// Field-data name of the placement matrix.
  static const char* MatrixFieldName() { return "MiniBayPlacementMatrix"; }

protected:
  vtkMiniBayModelPlacement();
  ~vtkMiniBayModelPlacement() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Origin[3];
  double Longitude;
  double Latitude;
  double Altitude = minibay::ModelPlacementParameters::Altitude.Default;
  double Heading = 0.0;
  double Pitch = minibay::ModelPlacementParameters::Pitch.Default;
  double Roll = 0.0;
  double Scale = minibay::ModelPlacementParameters::Scale.Default;
  int AltitudeMode = ABSOLUTE;
  int ModelAxes = GLTF_Y_UP;
  bool UseGroundHeight = false;
  double GroundHeight = 0.0;
  int ExecutionCount = 0;
  double Matrix[16];

  // Ground sampling (the shared MiniBayTerrainProbe), looked up again only
  // when the terrain changes.
  std::shared_ptr<const minibay::TerrainProbe> Probe;
  vtkMTimeType ProbeTime = 0;
  vtkDataObject* ProbeData = nullptr;

private:
  // RequestData's phases; each reports its own error.
  bool CheckInputs(vtkDataObject* input, vtkPolyData* terrain);
  bool GroundHeightAt(vtkPolyData* terrain, const double pos[3], double& ground);
  bool PlaceBlocks(vtkCompositeDataSet* input, vtkCompositeDataSet* output,
    vtkTransform* transform, vtkMiniBayFrame* frame);

  vtkMiniBayModelPlacement(const vtkMiniBayModelPlacement&) = delete;
  void operator=(const vtkMiniBayModelPlacement&) = delete;
};

#endif
