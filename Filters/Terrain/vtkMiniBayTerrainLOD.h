// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayTerrainLOD
 * @brief   a coarse terrain of about TargetTriangleCount triangles, for moving views
 *
 * Input: a terrain (vtkMiniBayTerrainSource's output, or the same painted by
 * vtkMiniBayGroundMap). The surface is clustered on a regular grid of bins
 * over its extent in plan (vtkQuadricClustering, one vertex per bin, linear
 * time), sized so that the grid gives about TargetTriangleCount triangles;
 * each output vertex takes the point data of the nearest input vertex
 * (colors, water, elevation) and the normals are recomputed (no splitting).
 * A target at or above the input's triangle count passes the input through,
 * so the memory the bins take is bounded by the input, not by the parameter.
 * An interactive view draws it in place of the full mesh while the camera
 * moves.
 *
 * @sa vtkMiniBayTerrainSource, vtkQuadricClustering
 */
#ifndef vtkMiniBayTerrainLOD_h
#define vtkMiniBayTerrainLOD_h

#include "MiniBayTerrainModule.h"     // For export macro
#include "MiniBayTerrainParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

class MINIBAYTERRAIN_EXPORT vtkMiniBayTerrainLOD : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayTerrainLOD* New();
  vtkTypeMacro(vtkMiniBayTerrainLOD, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Triangles of the coarse terrain (about). Default 150000, at least 2.
  vtkSetClampMacro(TargetTriangleCount, vtkIdType,
    static_cast<vtkIdType>(minibay::TerrainLODParameters::TargetTriangleCount.Min),
    static_cast<vtkIdType>(minibay::TerrainLODParameters::TargetTriangleCount.Max));
  vtkGetMacro(TargetTriangleCount, vtkIdType);
  ///@}

protected:
  vtkMiniBayTerrainLOD() = default;
  ~vtkMiniBayTerrainLOD() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType TargetTriangleCount = minibay::TerrainLODParameters::TargetTriangleCount.IntDefault();

private:
  vtkMiniBayTerrainLOD(const vtkMiniBayTerrainLOD&) = delete;
  void operator=(const vtkMiniBayTerrainLOD&) = delete;
};

#endif
