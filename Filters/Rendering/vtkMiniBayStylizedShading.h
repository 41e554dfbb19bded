// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayStylizedShading
 * @brief   The stylized-shading settings and GLSL, shared by every mapper that draws a style.
 *
 * vtkMiniBayStylizedShading holds one object's style (Blinn-Phong, cel, edge,
 * outline or pixel) and its parameters, and does all the shader work for an
 * OpenGL polydata mapper: it injects the style's GLSL (Shaders/MiniBayStylized*.glsl)
 * into VTK's fragment shader through the shader-replacement tags, keeping the
 * tags so VTK's own replacements (scalar colors, textures, lights, clipping,
 * picking, depth peeling) still apply; it sets the style's uniforms every
 * frame; and for the screen-space styles (edge, pixel) it draws the object
 * into its own color + depth image and composites the styled image back with
 * the object's depth.
 *
 * A mapper (a vtkOpenGLPolyDataMapper subclass) uses it from six overrides,
 * keeping one ProgramState of its own. vtkMiniBayStylizedHooks writes them
 * once, over any such mapper base; vtkMiniBayStylizedMapper and the helper
 * of vtkMiniBayStylizedCompositeMapper (a vtkCompositeMapperHelper2, what
 * ParaView's surface representations draw with) are built on it:
 *  - UpdateShaders(): PrepareProgram(state, ren, needRebuild, build), then the superclass;
 *  - GetNeedToRebuildShaders(): the superclass's, or NeedToRebuild(state, ShaderSourceTime);
 *  - ReplaceShaderValues(): unless state.Fallback, ReplaceShaderValues(shaders,
 *    complexity, count) *before* the superclass, with the cellBO's light
 *    complexity and count (PrimitiveInfo[LastBoundBO]);
 *  - SetMapperShaderParameters(): unless state.Fallback, SetShaderParameters(program)
 *    after the superclass;
 *  - RenderPiece(): when NeedsScreenPass(ren, actor), RenderScreenPass(ren,
 *    actor, draw) with `draw` calling the superclass's RenderPiece;
 *  - ReleaseGraphicsResources(): forward.
 *
 * Changing the style (or CustomFragmentCode) changes GetShaderMTime(), so the
 * shader is rebuilt; every other parameter is a uniform and does not rebuild it.
 *
 * Parameters are clamped to their documented ranges. Ordered pairs (cel
 * thresholds, outline edges) that are out of order are rejected: an error is
 * reported and the previous values are kept.
 *
 * @warning The styles re-light with the fragment normal; with lighting off
 * (or no lights) a style falls back to VTK's unlit color. Translucent actors
 * and hardware selection draw the per-fragment part only (no screen pass).
 *
 * @sa vtkMiniBayStylizedMapper
 */
#ifndef vtkMiniBayStylizedShading_h
#define vtkMiniBayStylizedShading_h

#include "MiniBayRenderingModule.h" // for export macro
#include "MiniBayStylizedParameters.h" // for the parameters' defaults and ranges

#include <vtkObject.h>
#include <vtkShader.h>       // for vtkShader::Type
#include <vtkSmartPointer.h> // for Assign

#include <functional> // for std::function
#include <map>        // for std::map
#include <memory>     // for std::unique_ptr
#include <string>     // for std::string

class vtkActor;
class vtkRenderer;
class vtkShaderProgram;
class vtkWindow;

class MINIBAYRENDERING_EXPORT vtkMiniBayStylizedShading : public vtkObject
{
public:
  static vtkMiniBayStylizedShading* New();
  vtkTypeMacro(vtkMiniBayStylizedShading, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The styles.
  enum Styles
  {
    BLINN_PHONG = 0, ///< ambient + diffuse + specular (half-vector specular)
    CEL = 1,         ///< N.L quantized into four bands
    EDGE = 2,        ///< ambient + diffuse, then Roberts-cross edges of the object's image
    OUTLINE = 3,     ///< N.V through smoothstep mixes in the outline color at silhouettes
    PIXEL = 4,       ///< Blinn-Phong drawn in N x N pixel blocks
    STOCK = 5        ///< VTK's own lighting, untouched (only the atmosphere is added)
  };

  ///@{
  /**
   * The style, one of Styles. Default BLINN_PHONG. Changing it rebuilds the shader.
   */
  virtual void SetStyle(int style);
  vtkGetMacro(Style, int);
  void SetStyleToBlinnPhong() { this->SetStyle(BLINN_PHONG); }
  void SetStyleToCel() { this->SetStyle(CEL); }
  void SetStyleToEdge() { this->SetStyle(EDGE); }
  void SetStyleToOutline() { this->SetStyle(OUTLINE); }
  void SetStyleToPixel() { this->SetStyle(PIXEL); }
  void SetStyleToStock() { this->SetStyle(STOCK); }
  ///@}

  /// The style's scene-file name ("blinn-phong", "cel", "edge", "outline", "pixel", "stock").
  static const char* GetStyleName(int style);
  /// The style for a name, or -1 when the name is unknown.
  static int GetStyleFromName(const std::string& name);

  ///@{
  /**
   * Cel: the three diffuse-intensity (N.L, unitless) limits between the four
   * bands, brightest first; each in [0, 1] and strictly decreasing (t0 > t1 > t2),
   * otherwise rejected. Default (0.8, 0.5, 0.2).
   */
  void SetCelThresholds(double t0, double t1, double t2);
  void SetCelThresholds(const double t[3]) { this->SetCelThresholds(t[0], t[1], t[2]); }
  vtkGetVector3Macro(CelThresholds, double);
  ///@}

  ///@{
  /**
   * Cel: the factors that modulate the base color (the property's ambient +
   * diffuse color, no specular) in each band, brightest first, each clamped
   * to [0, 2]. Default (1.0, 0.75, 0.5, 0.3).
   */
  void SetCelFactors(double f0, double f1, double f2, double f3);
  void SetCelFactors(const double f[4]) { this->SetCelFactors(f[0], f[1], f[2], f[3]); }
  vtkGetVector4Macro(CelFactors, double);
  ///@}

  ///@{
  /**
   * Edge: the Roberts-cross gradient magnitude (of RGBA in [0, 1]) at which a
   * pixel is fully edge-colored; edges fade in from half of it. Clamped to
   * [0.001, 2]. Default 0.2.
   */
  vtkSetClampMacro(EdgeThreshold, double, minibay::StylizedShadingParameters::EdgeThreshold.Min,
    minibay::StylizedShadingParameters::EdgeThreshold.Max);
  vtkGetMacro(EdgeThreshold, double);
  ///@}

  ///@{
  /**
   * Edge: the distance, in pixels, of the diagonal neighbours the gradient
   * compares; wider lines for larger values. Clamped to [1, 16]. Default 1.
   */
  vtkSetClampMacro(EdgeWidth, int, minibay::StylizedShadingParameters::EdgeWidth.IntMin(),
    minibay::StylizedShadingParameters::EdgeWidth.IntMax());
  vtkGetMacro(EdgeWidth, int);
  ///@}

  ///@{
  /**
   * Edge: the edge color, RGB in [0, 1]. Default black.
   */
  vtkSetVector3Macro(EdgeColor, double);
  vtkGetVector3Macro(EdgeColor, double);
  ///@}

  ///@{
  /**
   * Outline: the smoothstep edges on |N.V| (unitless, in [0, 1], edge0 < edge1,
   * otherwise rejected): below edge0 the fragment is the outline color, above
   * edge1 it is Blinn-Phong. Default (0.2, 0.4).
   */
  void SetOutlineRange(double edge0, double edge1);
  vtkGetVector2Macro(OutlineRange, double);
  ///@}

  ///@{
  /**
   * Outline: the outline color, RGB in [0, 1]. Default black.
   */
  vtkSetVector3Macro(OutlineColor, double);
  vtkGetVector3Macro(OutlineColor, double);
  ///@}

  ///@{
  /**
   * Pixel: the block size N, in pixels. Clamped to [1, 256]. Default 10.
   */
  vtkSetClampMacro(PixelSize, int, minibay::StylizedShadingParameters::PixelSize.IntMin(),
    minibay::StylizedShadingParameters::PixelSize.IntMax());
  vtkGetMacro(PixelSize, int);
  ///@}

  ///@{
  /**
   * Extra GLSL statements run in the fragment shader after the style, which
   * may read and change `gl_FragData[0]` (e.g. a tint). Empty by default.
   * Changing it rebuilds the shader. If the stylized shader fails to compile,
   * the GLSL log is reported once and the mapper falls back to stock shading.
   */
  virtual void SetCustomFragmentCode(const std::string& code);
  const std::string& GetCustomFragmentCode() const { return this->CustomFragmentCode; }
  ///@}

  /// Copy the style and every parameter from another shading.
  void DeepCopy(vtkMiniBayStylizedShading* other);

  // ---- For mappers -----------------------------------------------------
#ifndef __VTK_WRAP__

  /**
   * A mapper's SetShading(): `held` becomes `shading`, or a new default
   * (Blinn-Phong) shading for nullptr, so that it is never null. Returns
   * true when `held` changed (the mapper then calls Modified()).
   */
  static bool Assign(
    vtkSmartPointer<vtkMiniBayStylizedShading>& held, vtkMiniBayStylizedShading* shading);

  /// Time of the last change that needs a new shader (the style, the custom code).
  vtkMTimeType GetShaderMTime() const;

  /// True for the styles that work on the object's screen image (edge, pixel).
  bool IsScreenSpace() const { return this->Style == EDGE || this->Style == PIXEL; }

  /// Per-mapper bookkeeping of the stylized program (one per mapper, never shared).
  struct ProgramState
  {
    bool Fallback = false;            ///< the stylized program failed: draw stock shading
    vtkMTimeType FailedShaderMTime = 0; ///< GetShaderMTime() when it failed
    vtkTimeStamp FallbackChanged;     ///< when Fallback last changed
    int BuildCount = 0;               ///< stylized programs built so far
    int Features = 0;                 ///< vtkMiniBayAtmosphere features built in
    int SeenFeatures = 0;             ///< the features NeedToRebuild last saw
    vtkTimeStamp FeaturesChanged;     ///< when SeenFeatures last changed
    int LightComplexity = 0;          ///< the light complexity built for
  };

  /**
   * Inject the style, and the renderer's atmosphere (vtkMiniBayAtmosphere:
   * cloud shadows, haze), into VTK's shader templates. Call before
   * vtkOpenGLPolyDataMapper::ReplaceShaderValues; lightComplexity and
   * lightCount are the cellBO's (vtkOpenGLPolyDataMapper::PrimitiveInfo).
   * Does nothing for complexity 0 (no lighting), nor for the stock style
   * without an atmosphere.
   */
  void ReplaceShaderValues(ProgramState& state, std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren, int lightComplexity, int lightCount);

  /**
   * Call after vtkOpenGLPolyDataMapper::ReplaceShaderValues: for the stock
   * style with cloud shadows, shadows the sun's light in VTK's lighting code.
   */
  void FinishShaderValues(
    const ProgramState& state, std::map<vtkShader::Type, vtkShader*> shaders);

  /// Set the style's and the atmosphere's uniforms on a program built from ReplaceShaderValues's output.
  void SetShaderParameters(const ProgramState& state, vtkShaderProgram* program, vtkRenderer* ren);

  /**
   * For GetNeedToRebuildShaders: true when the style or the fallback changed
   * after `built`, or the renderer's atmosphere features changed.
   */
  bool NeedToRebuild(ProgramState& state, vtkMTimeType built, vtkRenderer* ren) const;

  /**
   * For UpdateShaders, before the superclass's. Leaves the fallback when the
   * style (or the custom code) changed since the failure; then, if
   * `needRebuild()` says so, builds the stylized sources with `build` (the
   * mapper's BuildShaders) and compiles them through the window's shader
   * cache, which keeps the program for the superclass to find. If that fails
   * the GLSL log has been reported (once), an error line follows and `state`
   * falls back to stock shading: VTK 9.2's UpdateShaders does not survive a
   * program that fails to compile, hence this check first.
   */
  void PrepareProgram(ProgramState& state, vtkRenderer* ren,
    const std::function<bool()>& needRebuild,
    const std::function<void(std::map<vtkShader::Type, vtkShader*>&)>& build);

  /// True when the actor should be drawn through RenderScreenPass in this render.
  bool NeedsScreenPass(vtkRenderer* ren, vtkActor* actor) const;

  /**
   * Draw the object into the shading's own color + depth image by calling
   * `draw` (which renders the object with the stylized shader, e.g.
   * Superclass::RenderPiece), then composite the edge or pixel image into
   * the current framebuffer with the object's depth. If the pass cannot be
   * built, reports once and calls `draw` directly.
   */
  void RenderScreenPass(vtkRenderer* ren, vtkActor* actor, const std::function<void()>& draw);

  /// Free the screen pass's framebuffer, textures and program.
  void ReleaseGraphicsResources(vtkWindow* window);
#endif

protected:
  vtkMiniBayStylizedShading();
  ~vtkMiniBayStylizedShading() override;

  int Style = BLINN_PHONG;
  double CelThresholds[3] = { 0.8, 0.5, 0.2 };
  double CelFactors[4] = { 1.0, 0.75, 0.5, 0.3 };
  double EdgeThreshold = minibay::StylizedShadingParameters::EdgeThreshold.Default;
  int EdgeWidth = minibay::StylizedShadingParameters::EdgeWidth.IntDefault();
  double EdgeColor[3] = { 0.0, 0.0, 0.0 };
  double OutlineRange[2] = { 0.2, 0.4 };
  double OutlineColor[3] = { 0.0, 0.0, 0.0 };
  int PixelSize = minibay::StylizedShadingParameters::PixelSize.IntDefault();
  std::string CustomFragmentCode;
  vtkTimeStamp ShaderTime;

private:
  vtkMiniBayStylizedShading(const vtkMiniBayStylizedShading&) = delete;
  void operator=(const vtkMiniBayStylizedShading&) = delete;

  struct ScreenPass;
  std::unique_ptr<ScreenPass> Pass;
};

#endif
