// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBaySceneBlock.h"

#include <vtkDataObjectTypes.h>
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

int vtkMiniBaySceneBlock::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* data = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  output->Initialize();
  auto* input = vtkMultiBlockDataSet::SafeDownCast(data);
  if (!input)
  {
    // A reader of one object: that object is the block.
    if (data && data->IsA(output->GetClassName()))
    {
      output->ShallowCopy(data);
    }
    this->StampRequestedTime(output, outputVector);
    return 1;
  }
  for (unsigned int i = 0; input && i < input->GetNumberOfBlocks(); ++i)
  {
    vtkInformation* meta = input->HasMetaData(i) ? input->GetMetaData(i) : nullptr;
    const char* name = meta ? meta->Get(vtkCompositeDataSet::NAME()) : nullptr;
    vtkDataObject* block = input->GetBlock(i);
    if (name && this->BlockName == name && block && block->IsA(output->GetClassName()))
    {
      output->ShallowCopy(block);
      break;
    }
  }
  this->StampRequestedTime(output, outputVector);
  return 1;
}

void vtkMiniBaySceneBlock::StampRequestedTime(vtkDataObject* output, vtkInformationVector* outputVector)
{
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
