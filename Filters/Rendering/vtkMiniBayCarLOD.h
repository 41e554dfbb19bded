// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayCarLOD
 * @brief   train cars sorted into levels of detail by their size on screen
 *
 * The input is a set of train cars, one point each, as vtkMiniBayGTFSReader's
 * Cars output makes them (`Orientation` quaternion, `TrainId`, `CarIndex`,
 * `RouteColor`; the cars of a train in order from its head). Update(renderer)
 * measures each car on screen (its CarLength in metres times the pixels per
 * metre at its depth in the renderer's camera) and writes it into one of two
 * level outputs:
 *
 * - **MODEL** (0): cars at least ModelPixels long on screen: the full model;
 * - **BOX** (1): smaller cars, down to LinePixels: one simple mesh each;
 * - **LINE** (2): cars shorter than LinePixels (default 0: none), down to
 *   CullPixels: one line segment each, from its rear to its front at
 *   LineHeight (metres, times the car's scale) above its point: a car
 *   narrower than a pixel drawn as its pixel-wide trace, with lines as cells
 *   (not glyphs), so that thousands cost little;
 * - cars below CullPixels are drawn in neither, unless their train is
 *   highlighted (a nonzero HighlightArrayName value: drawn as BOX).
 *
 * MinPixels is a screen-size floor (0, the default, is off): a train whose
 * head car is shorter than MinPixels on screen is drawn larger than life,
 * uniformly scaled by the factor that brings its head car to MinPixels, and
 * lengthened along its track from its head: car k sits at s times its
 * distance from the head car along the polyline through the cars' centres
 * (beyond the tail, straight on along the last car), so the cars keep their
 * order and their spacing grows with them (they never overlap). Close up
 * (a car over MinPixels) the train is true size. The factor is the `Scale`
 * point array of both outputs (a glyph mapper's scale array), with
 * `Orientation`, `RouteColor`, `TrainId` and `CarIndex` copied; `Lift`
 * metres are added to every car's Z.
 *
 * A renderer without a size (in no window: a scene built for another
 * renderer, as ParaView's scene reader does) puts every car in MODEL at
 * scale 1. The work per Update is proportional to the cars of the input; nothing is
 * copied but the drawn cars.
 *
 * @sa vtkMiniBayGTFSReader, vtkGlyph3DMapper
 */
#ifndef vtkMiniBayCarLOD_h
#define vtkMiniBayCarLOD_h

#include "MiniBayRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string

class vtkPolyData;
class vtkRenderer;

class MINIBAYRENDERING_EXPORT vtkMiniBayCarLOD : public vtkObject
{
public:
  static vtkMiniBayCarLOD* New();
  vtkTypeMacro(vtkMiniBayCarLOD, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Levels
  {
    MODEL = 0,
    BOX = 1,
    LINE = 2,
    NUMBER_OF_LEVELS = 3
  };

  ///@{
  /// The cars (points with Orientation, TrainId, CarIndex, RouteColor). Not copied.
  void SetInputData(vtkPolyData* cars);
  vtkPolyData* GetInput() const;
  ///@}

  ///@{
  /// A car's length as drawn at scale 1 (metres; default 21.3, range [0.1, 1000]).
  vtkSetClampMacro(CarLength, double, 0.1, 1000.0);
  vtkGetMacro(CarLength, double);
  ///@}

  ///@{
  /// The screen-size floor of a train's head car length (pixels; default 0: off; range [0, 100]).
  vtkSetClampMacro(MinPixels, double, 0.0, 100.0);
  vtkGetMacro(MinPixels, double);
  ///@}

  ///@{
  /// Cars at least this long on screen are drawn with the model (pixels; default 20; 0: every drawn car).
  vtkSetClampMacro(ModelPixels, double, 0.0, 10000.0);
  vtkGetMacro(ModelPixels, double);
  ///@}

  ///@{
  /// Cars shorter on screen are drawn as lines (pixels; default 0: none; range [0, 10000]).
  vtkSetClampMacro(LinePixels, double, 0.0, 10000.0);
  vtkGetMacro(LinePixels, double);
  ///@}

  ///@{
  /// The lines' height above the cars' points at scale 1 (metres; default 1.8, range [0, 100]).
  vtkSetClampMacro(LineHeight, double, 0.0, 100.0);
  vtkGetMacro(LineHeight, double);
  ///@}

  ///@{
  /// Cars shorter on screen are not drawn unless highlighted (pixels; default 1; 0: every car; range [0, 100]).
  vtkSetClampMacro(CullPixels, double, 0.0, 100.0);
  vtkGetMacro(CullPixels, double);
  ///@}

  ///@{
  /// The largest scale the floor applies (default 1000, range [1, 1e5]).
  vtkSetClampMacro(MaxScale, double, 1.0, 1e5);
  vtkGetMacro(MaxScale, double);
  ///@}

  ///@{
  /// Metres added to every car's Z (cars riding on lifted lines; default 0).
  vtkSetMacro(Lift, double);
  vtkGetMacro(Lift, double);
  ///@}

  ///@{
  /// A numeric point array: cars with a nonzero value are never culled. Default `Highlight`.
  vtkSetStdStringFromCharMacro(HighlightArrayName);
  vtkGetCharFromStdStringMacro(HighlightArrayName);
  ///@}

  /// Sort the input's cars into the levels for `renderer`'s camera and size.
  void Update(vtkRenderer* renderer);

  /// Level `level`'s cars (MODEL, BOX or LINE; null otherwise); empty before the first Update.
  vtkPolyData* GetLevel(int level) const;

  /// The level a car `pixels` long on screen is drawn at: MODEL, BOX, LINE, or -1 (not drawn).
  int ChooseLevel(double pixels, bool highlighted) const;

  /// Pixels per metre at world point `p` in `renderer` (0 behind the camera or without one).
  static double PixelsPerMeter(vtkRenderer* renderer, const double p[3]);

  /// Whether the last Update's inputs (input, camera, size, settings) are unchanged since.
  bool IsUpToDate(vtkRenderer* renderer);

protected:
  vtkMiniBayCarLOD();
  ~vtkMiniBayCarLOD() override;

  double CarLength = 21.3;
  double MinPixels = 0.0;
  double ModelPixels = 20.0;
  double CullPixels = 1.0;
  double LinePixels = 0.0;
  double LineHeight = 1.8;
  double MaxScale = 1000.0;
  double Lift = 0.0;
  std::string HighlightArrayName = "Highlight";
  vtkSmartPointer<vtkPolyData> Input;
  vtkSmartPointer<vtkPolyData> Output[NUMBER_OF_LEVELS];
  vtkMTimeType Stamp[4] = { 0, 0, 0, 0 }; ///< input, camera, this, renderer size
  int Size[2] = { 0, 0 };

private:
  vtkMiniBayCarLOD(const vtkMiniBayCarLOD&) = delete;
  void operator=(const vtkMiniBayCarLOD&) = delete;
};

#endif
