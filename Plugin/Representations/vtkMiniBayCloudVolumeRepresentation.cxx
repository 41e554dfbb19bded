// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayCloudVolumeRepresentation.h"

#include "vtkMiniBayCloudMapper.h"

#include <vtkDataObject.h>
#include <vtkExtentTranslator.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationIntegerRequestKey.h>
#include <vtkInformationVector.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkMiniBayAtmosphere.h>
#include <vtkMiniBayCloudShadowMap.h>
#include <vtkPVLODVolume.h>
#include <vtkPVRenderView.h>
#include <vtkRenderer.h>
#include <vtkPVRenderView.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUniformGrid.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMiniBayCloudVolumeRepresentation);

vtkMiniBayCloudVolumeRepresentation::vtkMiniBayCloudVolumeRepresentation()
{
  auto mapper = vtkSmartPointer<vtkMiniBayCloudMapper>::New();
  this->CloudMapper = mapper;
  this->VolumeMapper = mapper;
}

vtkMiniBayCloudVolumeRepresentation::~vtkMiniBayCloudVolumeRepresentation() = default;

void vtkMiniBayCloudVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();

  // The density is the coloring array, else the array named "density".
  const char* name = nullptr;
  vtkInformation* info = this->GetInputArrayInformation(0);
  if (info && info->Has(vtkDataObject::FIELD_NAME()))
  {
    name = info->Get(vtkDataObject::FIELD_NAME());
  }
  this->CloudMapper->SetDensityArrayName(name && *name ? name : "density");
  this->CloudMapper->SetWholeExtent(this->WholeExtent);
  this->CloudMapper->SetPieceExtent(this->PieceExtent);
  // IceT blends 8-bit premultiplied colors: keep them at most their opacity,
  // on one rank as well, so that 1 and N ranks give the same image.
  this->CloudMapper->SetClampColorToOpacity(true);
  // The superclass hides the volume when no coloring array is chosen; the
  // cloud mapper has its default array, so only the user's visibility counts.
  this->Actor->SetVisibility(this->GetVisibility());
}

int vtkMiniBayCloudVolumeRepresentation::LightGhostLevels(
  const int whole[6], const double spacing[3]) const
{
  // The light reach in units of L (the reference length, by default the whole
  // grid's bounding-sphere radius), plus one voxel for the trilinear kernel.
  vtkMiniBayCloudMapper* m = this->CloudMapper;
  const double reach = m->GetLightingMode() == vtkMiniBayCloudMapper::PhysicallyBased
    ? m->GetLightMarchLength()
    : m->GetLightOffset();
  double diagonal = 0.0;
  double voxel = VTK_DOUBLE_MAX;
  int span = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double side = (whole[2 * k + 1] - whole[2 * k]) * std::abs(spacing[k]);
    diagonal += side * side;
    if (std::abs(spacing[k]) > 0.0)
    {
      voxel = std::min(voxel, std::abs(spacing[k]));
    }
    span = std::max(span, whole[2 * k + 1] - whole[2 * k]);
  }
  const double length =
    m->GetReferenceLength() > 0.0 ? m->GetReferenceLength() : 0.5 * std::sqrt(diagonal);
  if (!(voxel < VTK_DOUBLE_MAX) || !std::isfinite(length))
  {
    return span;
  }
  const double levels = std::ceil(reach * length / voxel) + 1.0;
  return static_cast<int>(std::min(levels, static_cast<double>(span)));
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  for (int cc = 0; cc < inputVector[0]->GetNumberOfInformationObjects(); ++cc)
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(cc);
    using SDDP = vtkStreamingDemandDrivenPipeline;
    if (inInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) <= 1 || !inInfo->Has(SDDP::WHOLE_EXTENT()))
    {
      continue;
    }
    int whole[6];
    inInfo->Get(SDDP::WHOLE_EXTENT(), whole);
    double spacing[3] = { 1.0, 1.0, 1.0 };
    if (inInfo->Has(vtkDataObject::SPACING()))
    {
      inInfo->Get(vtkDataObject::SPACING(), spacing);
    }
    const int levels = this->LightGhostLevels(whole, spacing);
    if (levels > inInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()))
    {
      inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), levels);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int ok = this->Superclass::RequestData(request, inputVector, outputVector);
  this->PieceExtent[0] = this->PieceExtent[2] = this->PieceExtent[4] = 0;
  this->PieceExtent[1] = this->PieceExtent[3] = this->PieceExtent[5] = -1;
  vtkMath::UninitializeBounds(this->PieceBounds);
  this->NumberOfPieces = 1;
  vtkImageData* image = vtkImageData::SafeDownCast(this->Cache);
  if (!ok || !image || inputVector[0]->GetNumberOfInformationObjects() != 1)
  {
    return ok;
  }
  // The superclass crops the ghost layers away (its DataBounds, which order
  // the ranks, are then the rank's own piece); the lighting needs them: draw
  // from the uncropped input.
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  if (input && input->HasAnyGhostCells() && !vtkUniformGrid::SafeDownCast(input))
  {
    vtkNew<vtkImageData> uncropped;
    uncropped->ShallowCopy(input);
    this->Cache = uncropped;
    image = uncropped;
  }

  // This rank's own piece: the extent the pipeline splits the whole extent
  // into for this piece without ghost levels, within what arrived.
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  const int* ext = image->GetExtent();
  int piece[6];
  std::copy(ext, ext + 6, piece);
  const int numPieces = inInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES());
  this->NumberOfPieces = numPieces;
  const int* whole = this->WholeExtent;
  if (numPieces > 1 && whole[0] <= whole[1] && whole[2] <= whole[3] && whole[4] <= whole[5])
  {
    // As vtkStreamingDemandDrivenPipeline splits CAN_PRODUCE_SUB_EXTENT sources.
    int splitMode = vtkExtentTranslator::BLOCK_MODE;
    vtkInformationIntegerRequestKey* modeKey = vtkExtentTranslator::UPDATE_SPLIT_MODE();
    if (inInfo->Has(modeKey))
    {
      splitMode = inInfo->Get(modeKey);
    }
    vtkNew<vtkExtentTranslator> translator;
    int own[6];
    translator->PieceToExtentThreadSafe(inInfo->Get(SDDP::UPDATE_PIECE_NUMBER()), numPieces, 0,
      const_cast<int*>(whole), own, splitMode, 0);
    for (int k = 0; k < 3; ++k)
    {
      piece[2 * k] = std::max(own[2 * k], ext[2 * k]);
      piece[2 * k + 1] = std::min(own[2 * k + 1], ext[2 * k + 1]);
    }
    if (piece[0] > piece[1] || piece[2] > piece[3] || piece[4] > piece[5])
    {
      std::copy(ext, ext + 6, piece);
    }
  }
  std::copy(piece, piece + 6, this->PieceExtent);
  for (int c = 0; c < 8; ++c)
  {
    const double ijk[3] = { static_cast<double>((c & 1) ? piece[1] : piece[0]),
      static_cast<double>((c & 2) ? piece[3] : piece[2]),
      static_cast<double>((c & 4) ? piece[5] : piece[4]) };
    double xyz[3];
    image->TransformContinuousIndexToPhysicalPoint(ijk, xyz);
    for (int k = 0; k < 3; ++k)
    {
      this->PieceBounds[2 * k] = c == 0 ? xyz[k] : std::min(this->PieceBounds[2 * k], xyz[k]);
      this->PieceBounds[2 * k + 1] =
        c == 0 ? xyz[k] : std::max(this->PieceBounds[2 * k + 1], xyz[k]);
    }
  }
  return ok;
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE() && vtkMath::AreBoundsInitialized(this->PieceBounds))
  {
    // Order the ranks by their own pieces, not by the ghost layers around them.
    vtkPVRenderView::SetOrderedCompositingConfiguration(
      inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION, this->PieceBounds);
  }
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // LOD: a cheaper cloud rather than the superclass's outline.
    const bool lod = inInfo->Has(vtkPVRenderView::USE_LOD()) && inInfo->Get(vtkPVRenderView::USE_LOD());
    const int reduction = lod ? this->InteractiveReduction : 1;
    if (lod && this->InteractiveReduction > 1)
    {
      this->Actor->SetEnableLOD(0);
    }
    this->CloudMapper->SetReductionFactor(reduction);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudVolumeRepresentation::AddToView(vtkView* view)
{
  if (auto* rv = vtkPVRenderView::SafeDownCast(view))
  {
    this->ViewRenderer = rv->GetRenderer();
    vtkMiniBayAtmosphere::GetOrCreate(this->ViewRenderer);
    this->UpdateShadows();
  }
  return this->Superclass::AddToView(view);
}

bool vtkMiniBayCloudVolumeRepresentation::RemoveFromView(vtkView* view)
{
  if (auto* air = vtkMiniBayAtmosphere::GetFromRenderer(this->ViewRenderer))
  {
    air->GetShadowMap()->RemoveVolume(this->Actor);
  }
  this->ViewRenderer = nullptr;
  return this->Superclass::RemoveFromView(view);
}

void vtkMiniBayCloudVolumeRepresentation::UpdateShadows()
{
  auto* air = vtkMiniBayAtmosphere::GetFromRenderer(this->ViewRenderer);
  if (!air)
  {
    return;
  }
  if (this->CastShadows)
  {
    air->GetShadowMap()->AddVolume(this->Actor);
  }
  else
  {
    air->GetShadowMap()->RemoveVolume(this->Actor);
  }
  air->SetShadowStrength(this->ShadowStrength);
  air->GetShadowMap()->SetResolution(this->ShadowResolution);
}

void vtkMiniBayCloudVolumeRepresentation::SetCastShadows(bool cast)
{
  this->CastShadows = cast;
  this->UpdateShadows();
}

void vtkMiniBayCloudVolumeRepresentation::SetShadowStrength(double strength)
{
  const minibay::Parameter& p = minibay::CloudShadowParameters::ShadowStrength;
  this->ShadowStrength = std::min(std::max(strength, p.Min), p.Max);
  this->UpdateShadows();
}

void vtkMiniBayCloudVolumeRepresentation::SetShadowResolution(int texels)
{
  const minibay::Parameter& p = minibay::CloudShadowParameters::ShadowResolution;
  this->ShadowResolution = std::min(std::max(texels, p.IntMin()), p.IntMax());
  this->UpdateShadows();
}

void vtkMiniBayCloudVolumeRepresentation::SetSteps(int steps)
{
  this->CloudMapper->SetSteps(steps);
}

void vtkMiniBayCloudVolumeRepresentation::SetStepFraction(double fraction)
{
  this->CloudMapper->SetStepFraction(fraction);
}

void vtkMiniBayCloudVolumeRepresentation::SetReferenceLength(double length)
{
  this->CloudMapper->SetReferenceLength(length);
}

void vtkMiniBayCloudVolumeRepresentation::SetMaximumNumberOfSteps(int steps)
{
  this->CloudMapper->SetMaximumNumberOfSteps(steps);
}

void vtkMiniBayCloudVolumeRepresentation::SetOpacityThreshold(double threshold)
{
  this->CloudMapper->SetOpacityThreshold(threshold);
}

void vtkMiniBayCloudVolumeRepresentation::SetBoundsShape(int shape)
{
  this->CloudMapper->SetBoundsShape(shape);
}

void vtkMiniBayCloudVolumeRepresentation::SetExtinction(double extinction)
{
  this->CloudMapper->SetExtinction(extinction);
}

void vtkMiniBayCloudVolumeRepresentation::SetUseOpacityPerVoxel(bool use)
{
  this->CloudMapper->SetUseOpacityPerVoxel(use);
}

void vtkMiniBayCloudVolumeRepresentation::SetOpacityPerVoxel(double opacity)
{
  this->CloudMapper->SetOpacityPerVoxel(opacity);
}

void vtkMiniBayCloudVolumeRepresentation::SetCloudColor(double r, double g, double b)
{
  this->CloudMapper->SetCloudColor(r, g, b);
}

void vtkMiniBayCloudVolumeRepresentation::SetSkyColor(double r, double g, double b)
{
  this->CloudMapper->SetSkyColor(r, g, b);
}

void vtkMiniBayCloudVolumeRepresentation::SetCloudAmbient(double ambient)
{
  this->CloudMapper->SetAmbient(ambient);
}

void vtkMiniBayCloudVolumeRepresentation::SetLightingMode(int mode)
{
  if (mode != this->CloudMapper->GetLightingMode())
  {
    this->CloudMapper->SetLightingMode(mode);
    // The light reaches further in one mode than in the other: in parallel,
    // ask upstream again for ghost layers as deep.
    if (this->NumberOfPieces > 1)
    {
      this->MarkModified();
    }
  }
}

void vtkMiniBayCloudVolumeRepresentation::SetLightSteps(int steps)
{
  this->CloudMapper->SetLightSteps(steps);
}

void vtkMiniBayCloudVolumeRepresentation::SetLightOffset(double offset)
{
  const double before = this->CloudMapper->GetLightOffset();
  this->CloudMapper->SetLightOffset(offset);
  // The density-drop light's reach: in parallel, ghost layers as deep.
  if (this->NumberOfPieces > 1 && this->CloudMapper->GetLightOffset() != before)
  {
    this->MarkModified();
  }
}

void vtkMiniBayCloudVolumeRepresentation::SetShadowDensityRange(double range)
{
  this->CloudMapper->SetShadowDensityRange(range);
}

void vtkMiniBayCloudVolumeRepresentation::SetLightMarchLength(double length)
{
  const double before = this->CloudMapper->GetLightMarchLength();
  this->CloudMapper->SetLightMarchLength(length);
  // The physically based light's reach: in parallel, ghost layers as deep.
  if (this->NumberOfPieces > 1 && this->CloudMapper->GetLightMarchLength() != before)
  {
    this->MarkModified();
  }
}

void vtkMiniBayCloudVolumeRepresentation::SetForwardG(double g)
{
  this->CloudMapper->SetForwardG(g);
}

void vtkMiniBayCloudVolumeRepresentation::SetBackwardG(double g)
{
  this->CloudMapper->SetBackwardG(g);
}

void vtkMiniBayCloudVolumeRepresentation::SetForwardWeight(double weight)
{
  this->CloudMapper->SetForwardWeight(weight);
}

void vtkMiniBayCloudVolumeRepresentation::SetScatterOctaves(int octaves)
{
  this->CloudMapper->SetScatterOctaves(octaves);
}

void vtkMiniBayCloudVolumeRepresentation::SetDithering(bool dithering)
{
  this->CloudMapper->SetDithering(dithering);
}

void vtkMiniBayCloudVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InteractiveReduction: " << this->InteractiveReduction << "\n";
  os << indent << "PieceExtent: " << this->PieceExtent[0] << " " << this->PieceExtent[1] << " "
     << this->PieceExtent[2] << " " << this->PieceExtent[3] << " " << this->PieceExtent[4] << " "
     << this->PieceExtent[5] << "\n";
  os << indent << "CloudMapper:\n";
  this->CloudMapper->PrintSelf(os, indent.GetNextIndent());
}
