// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBaySceneBlock.h"

#include <vtkDataObjectTypes.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>

vtkStandardNewMacro(vtkMiniBaySceneBlock);

vtkMiniBaySceneBlock::vtkMiniBaySceneBlock()
  : OutputType(VTK_POLY_DATA)
{
}

int vtkMiniBaySceneBlock::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

int vtkMiniBaySceneBlock::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (!output || output->GetDataObjectType() != this->OutputType)
  {
    vtkSmartPointer<vtkDataObject> made;
    made.TakeReference(vtkDataObjectTypes::NewDataObject(this->OutputType));
    if (!made)
    {
      vtkErrorMacro("OutputType " << this->OutputType << " is not a data type.");
      return 0;
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

int vtkMiniBaySceneBlock::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(SDDP::UPDATE_TIME_STEP()) && inInfo->Has(SDDP::TIME_RANGE()) &&
    inInfo->Length(SDDP::TIME_RANGE()) == 2)
  {
    const double* range = inInfo->Get(SDDP::TIME_RANGE());
    const double time = outInfo->Get(SDDP::UPDATE_TIME_STEP());
    inInfo->Set(SDDP::UPDATE_TIME_STEP(), std::max(range[0], std::min(time, range[1])));
  }
  return 1;
}

vtkDataObject* vtkMiniBaySceneBlock::FindBlock(vtkDataObject* data) const
{
  const char* type = vtkDataObjectTypes::GetClassNameFromTypeId(this->OutputType);
  auto* input = vtkMultiBlockDataSet::SafeDownCast(data);
  if (!input)
  {
    // A reader of one object: that object is the block.
    return data && type && data->IsA(type) ? data : nullptr;
  }
  for (unsigned int i = 0; i < input->GetNumberOfBlocks(); ++i)
  {
    vtkInformation* meta = input->HasMetaData(i) ? input->GetMetaData(i) : nullptr;
    const char* name = meta ? meta->Get(vtkCompositeDataSet::NAME()) : nullptr;
    vtkDataObject* block = input->GetBlock(i);
    if (name && this->BlockName == name && block && type && block->IsA(type))
    {
      return block;
    }
  }
  return nullptr;
}

int vtkMiniBaySceneBlock::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  auto* image = vtkImageData::SafeDownCast(this->FindBlock(vtkDataObject::GetData(inputVector[0], 0)));
  if (image)
  {
    SetImageInformation(image, outputVector->GetInformationObject(0));
  }
  return 1;
}

int vtkMiniBaySceneBlock::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  output->Initialize();
  if (vtkDataObject* block = this->FindBlock(vtkDataObject::GetData(inputVector[0], 0)))
  {
    output->ShallowCopy(block);
  }
  this->DescribeOutput(output, outputVector);
  return 1;
}

void vtkMiniBaySceneBlock::SetImageInformation(vtkImageData* image, vtkInformation* info)
{
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), image->GetExtent(), 6);
  info->Set(vtkDataObject::ORIGIN(), image->GetOrigin(), 3);
  info->Set(vtkDataObject::SPACING(), image->GetSpacing(), 3);
}

void vtkMiniBaySceneBlock::DescribeOutput(vtkDataObject* output, vtkInformationVector* outputVector)
{
  // A multiblock has no extent to hand on at information time: an image
  // block's extent is its whole extent, known once it is here (image
  // representations read it at their execution, which follows).
  if (auto* image = vtkImageData::SafeDownCast(output))
  {
    SetImageInformation(image, outputVector->GetInformationObject(0));
  }
  // The data are for the time asked for (clamped upstream): say so, or the
  // pipeline would re-execute at every update.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }
}

void vtkMiniBaySceneBlock::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BlockName: " << this->BlockName << "\n";
  os << indent << "OutputType: " << this->OutputType << "\n";
}
